/* The measured output as HDF5 (trishake/measured.h, tsc_measured_open_file):
 * the same commands and feedback blocks (a gap, a repeat, blocks whose
 * commands never came, over three chunks) written as CSV and as HDF5; every
 * HDF5 value equals the CSV's bit for bit, each dataset has its units, the
 * file its run and the writer's stats; an unfinished writer, or one whose
 * writes fail part way, leaves no file; HDF5 to stdout is refused. */
#include "tsc_test.h"
#include "trishake/measured.h"

#include <hdf5.h>
#include <math.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include "h5_attr.h"

enum { BLOCK = 1000, NCOL = 27, N_CMD = 8000, RATE = 1000 };

/* The CSV's column of each dataset's first value (TSC_MEASURED_CSV_HEADER). */
static const struct {
  const char *name, *units;
  int width, col;
} datasets[] = {
    {"t_s", "s", 1, 0},          {"sample", "1", 1, 19},           {"rho_cmd_m", "m", 3, 1},
    {"rho_m", "m", 3, 4},        {"err_m", "m", 3, 7},             {"force_N", "N", 3, 10},
    {"tau_ff_N", "N", 3, 13},    {"rhodot_mps", "m/s", 3, 20},     {"xddot_mps2", "m/s^2", 1, 16},
    {"yddot_mps2", "m/s^2", 1, 17}, {"thetaddot_radps2", "rad/s^2", 1, 18}, {"x_m", "m", 1, 23},
    {"y_m", "m", 1, 24},         {"theta_rad", "rad", 1, 25},      {"late_us", "us", 1, 26},
};
enum { NDS = sizeof datasets / sizeof datasets[0] };

/* Values with every bit of the mantissa in use, so a rounding shows. */
static double value(uint64_t k, int what, int j) {
  return sin(0.001 * (double)k + 0.7 * what + 0.3 * j) * pow(10.0, what % 5 - 3);
}

typedef struct fb {
  double a[7][3 * BLOCK], late[BLOCK];
} fb;

static tsc_feedback_view block(fb *b, uint32_t seq, uint64_t first, bool last) {
  for (int i = 0; i < BLOCK; i++) {
    for (int w = 0; w < 7; w++)
      for (int j = 0; j < 3; j++) b->a[w][3 * i + j] = value(first + (uint64_t)i, w, j);
    b->late[i] = value(first + (uint64_t)i, 7, 0) * 1e3;
  }
  return (tsc_feedback_view){.block_seq = seq, .last = last, .first_sample = first,
                             .count = BLOCK, .rho_m = b->a[0], .rhodot_mps = b->a[1],
                             .force_N = b->a[2], .tau_ff_N = b->a[3], .error_m = b->a[4],
                             .pose = b->a[5], .accel = b->a[6], .late_us = b->late,
                             .n_rho = 3 * BLOCK, .n_rhodot = 3 * BLOCK, .n_force = 3 * BLOCK,
                             .n_tau_ff = 3 * BLOCK, .n_error = 3 * BLOCK, .n_pose = 3 * BLOCK,
                             .n_accel = 3 * BLOCK, .n_late = BLOCK};
}

static void commands(tsc_measured *m, uint64_t from, uint64_t to) {
  static tsk_sample s[BLOCK];
  char err[256];
  for (uint64_t k = from; k < to; k += BLOCK) {
    const uint64_t n = to - k < BLOCK ? to - k : BLOCK;
    for (uint64_t i = 0; i < n; i++)
      for (int j = 0; j < 3; j++) s[i].rho_m[j] = value(k + i, 9, j);
    assert_int_equal(tsc_measured_commands(m, s, (size_t)n, err, sizeof err), 0);
  }
}

/* The run fed to a writer: blocks 0, 1, 3 (2 never came), 3 again (left
 * out), 4..9, the last; commands for samples 0..N_CMD - 1 only, some of
 * them after their feedback. */
static void feed(tsc_measured *m, tsc_measured_stats *st) {
  static fb b;
  char note[512], err[256];
  commands(m, 0, 1500);
  tsc_feedback_view v = block(&b, 0, 0, false);
  assert_int_equal(tsc_measured_feedback(m, &v, note, sizeof note), 0);
  v = block(&b, 1, 1000, false);
  assert_int_equal(tsc_measured_feedback(m, &v, note, sizeof note), 0);
  v = block(&b, 3, 3000, false);
  assert_int_equal(tsc_measured_feedback(m, &v, note, sizeof note), 1);
  v = block(&b, 3, 3000, false);
  assert_int_equal(tsc_measured_feedback(m, &v, note, sizeof note), 1);
  commands(m, 1500, 5000);
  for (uint32_t seq = 4; seq < 10; seq++) {
    v = block(&b, seq, 1000 * (uint64_t)seq, seq == 9);
    assert_int_equal(tsc_measured_feedback(m, &v, note, sizeof note), 0);
  }
  commands(m, 5000, N_CMD);
  assert_int_equal(tsc_measured_finish(m, st, err, sizeof err), 0);
}

/* The CSV's rows as doubles, [rows][NCOL]. */
static size_t parse_csv(const char *text, double **out) {
  const char *p = strchr(text, '\n');
  assert_non_null(p);
  assert_memory_equal(text, TSC_MEASURED_CSV_HEADER, strlen(TSC_MEASURED_CSV_HEADER));
  size_t n = 0, cap = 16384;
  double *v = malloc(cap * NCOL * sizeof *v);
  assert_non_null(v);
  for (p++; *p; n++) {
    assert_true(n < cap);
    for (int c = 0; c < NCOL; c++) {
      char *end;
      v[n * NCOL + c] = strtod(p, &end);
      assert_true(end > p);
      assert_int_equal(*end, c + 1 < NCOL ? ',' : '\n');
      p = end + 1;
    }
  }
  *out = v;
  return n;
}

static void number_attr(hid_t obj, const char *name, hid_t type, void *v) {
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  assert_true(a >= 0);
  assert_true(H5Aread(a, type, v) >= 0);
  H5Aclose(a);
}

static uint64_t u64_attr(hid_t obj, const char *name) {
  uint64_t v = UINT64_MAX;
  number_attr(obj, name, H5T_NATIVE_UINT64, &v);
  return v;
}

/* Every dataset against the CSV's columns, bit for bit. */
static void check_datasets(hid_t f, const double *csv, size_t n) {
  for (int d = 0; d < NDS; d++) {
    hid_t ds = H5Dopen2(f, datasets[d].name, H5P_DEFAULT), sp = H5Dget_space(ds);
    assert_true(ds >= 0);
    hsize_t dims[2] = {0, 0};
    assert_int_equal(H5Sget_simple_extent_ndims(sp), datasets[d].width == 1 ? 1 : 2);
    assert_true(H5Sget_simple_extent_dims(sp, dims, NULL) >= 0);
    assert_int_equal(dims[0], n);
    if (datasets[d].width == 3) assert_int_equal(dims[1], 3);
    char *units = text_attr(ds, "units");
    assert_string_equal(units, datasets[d].units);
    free(units);
    const size_t w = (size_t)datasets[d].width;
    if (strcmp(datasets[d].name, "sample") == 0) {
      hid_t t = H5Dget_type(ds);
      assert_true(H5Tequal(t, H5T_STD_U64LE) > 0);
      H5Tclose(t);
      uint64_t *k = malloc(n * sizeof *k);
      assert_true(H5Dread(ds, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, k) >= 0);
      for (size_t i = 0; i < n; i++) assert_true((double)k[i] == csv[i * NCOL + 19]);
      free(k);
    } else {
      double *v = malloc(n * w * sizeof *v);
      assert_true(H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0);
      for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < w; j++)
          if (memcmp(&v[i * w + j], &csv[i * NCOL + datasets[d].col + (int)j], sizeof *v) != 0)
            fail_msg("%s[%zu][%zu]: %.17g in the HDF5, %.17g in the CSV", datasets[d].name, i, j,
                     v[i * w + j], csv[i * NCOL + datasets[d].col + (int)j]);
      free(v);
    }
    H5Sclose(sp);
    H5Dclose(ds);
  }
}

static void check_stats(hid_t f, const tsc_measured_stats *st, size_t n) {
  assert_int_equal(u64_attr(f, "n_samples"), n);
  uint8_t complete = 9;
  number_attr(f, "complete", H5T_NATIVE_UINT8, &complete);
  assert_int_equal(complete, 0); /* block 2 never came */
  assert_int_equal(u64_attr(f, "gap_blocks"), st->gap_blocks);
  assert_int_equal(u64_attr(f, "gap_samples"), st->gap_samples);
  assert_int_equal(u64_attr(f, "from_error"), st->from_error);
  assert_int_equal(u64_attr(f, "ignored_blocks"), st->ignored_blocks);
  assert_int_equal(u64_attr(f, "last_seen"), st->last_seen ? 1 : 0);
  double v[3];
  number_attr(f, "err_rms_m", H5T_NATIVE_DOUBLE, v);
  assert_memory_equal(v, st->err_rms_m, sizeof v);
  number_attr(f, "err_peak_m", H5T_NATIVE_DOUBLE, v);
  assert_memory_equal(v, st->err_peak_m, sizeof v);
  number_attr(f, "accel_peak_mps2", H5T_NATIVE_DOUBLE, v);
  assert_memory_equal(v, &st->accel_peak_mps2, sizeof v[0]);
  char *format = text_attr(f, "format"), *program = text_attr(f, "program");
  assert_non_null(strstr(format, "trishake measured"));
  assert_string_equal(program, "trishake submit");
  free(format);
  free(program);
  double rate = 0;
  number_attr(f, "rate_hz", H5T_NATIVE_DOUBLE, &rate);
  assert_true(rate == RATE);
}

static void test_same_as_csv(void **state) {
  (void)state;
  char *text = NULL, err[512];
  size_t size = 0;
  FILE *f = open_memstream(&text, &size);
  assert_non_null(f);
  tsc_measured *csv = tsc_measured_open(f, RATE, err, sizeof err);
  assert_non_null(csv);
  tsc_measured_stats st_csv, st;
  feed(csv, &st_csv);
  tsc_measured_free(csv);
  assert_int_equal(fclose(f), 0);

  char path[] = "/tmp/meash5-test-XXXXXX";
  assert_non_null(mkdtemp(path));
  char file[64];
  snprintf(file, sizeof file, "%s/m.h5", path);
  const tsc_file_meta meta = {.program = "trishake submit", .version = "test",
                              .rate_hz = RATE, .n_samples = 10 * BLOCK};
  tsc_measured *h5 = NULL;
  assert_int_equal(tsc_measured_open_file(&h5, file, TSC_FORMAT_HDF5, true, &meta, RATE, err,
                                          sizeof err),
                   TSC_EXIT_OK);
  feed(h5, &st);
  assert_int_equal(access(file, F_OK), -1); /* only PATH.tmp until the commit */
  assert_int_equal(tsc_measured_commit(h5, err, sizeof err), TSC_EXIT_OK);
  tsc_measured_free(h5);
  assert_memory_equal(&st, &st_csv, sizeof st);
  assert_int_equal((int)st.gap_blocks, 1);
  assert_int_equal((int)st.ignored_blocks, 1);
  assert_int_equal((int)st.from_error, 10 * BLOCK - N_CMD);

  double *rows;
  const size_t n = parse_csv(text, &rows);
  assert_int_equal(n, st.rows);
  assert_int_equal(n, 9 * BLOCK);
  hid_t hf = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
  assert_true(hf >= 0);
  check_datasets(hf, rows, n);
  check_stats(hf, &st, n);
  H5Fclose(hf);
  free(rows);
  free(text);
  assert_int_equal(unlink(file), 0);
  assert_int_equal(rmdir(path), 0);
}

/* Freed before its commit (a failed run): nothing is left, not even .tmp. */
static void test_uncommitted_leaves_nothing(void **state) {
  (void)state;
  char path[] = "/tmp/meash5-test-XXXXXX", file[64], err[256];
  assert_non_null(mkdtemp(path));
  snprintf(file, sizeof file, "%s/m.h5", path);
  tsc_measured *m = NULL;
  assert_int_equal(
      tsc_measured_open_file(&m, file, TSC_FORMAT_HDF5, false, NULL, RATE, err, sizeof err),
      TSC_EXIT_OK);
  commands(m, 0, 10);
  tsc_measured_free(m);
  assert_int_equal(rmdir(path), 0); /* fails when anything is left */
}

/* A write that fails part way (the file size limit: EFBIG, as on a full
 * disk): a call says so (-1 or TSC_EXIT_ERROR, with err), and once the
 * writer is freed neither FILE nor FILE.tmp is left. */
static void test_write_error_leaves_nothing(void **state) {
  (void)state;
  char path[] = "/tmp/meash5-test-XXXXXX", file[64], err[512] = "", note[256];
  assert_non_null(mkdtemp(path));
  snprintf(file, sizeof file, "%s/m.h5", path);
  struct rlimit old, small = {.rlim_cur = 256 << 10};
  assert_int_equal(getrlimit(RLIMIT_FSIZE, &old), 0);
  small.rlim_max = old.rlim_max;
  void (*was)(int) = signal(SIGXFSZ, SIG_IGN);
  assert_true(was != SIG_ERR);
  tsc_measured *m = NULL;
  assert_int_equal(
      tsc_measured_open_file(&m, file, TSC_FORMAT_HDF5, false, NULL, RATE, err, sizeof err),
      TSC_EXIT_OK);
  assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
  static fb b;
  static tsk_sample s[BLOCK];
  int failed = 0;
  enum { BLOCKS = 40 }; /* ~8 MB of measured samples */
  for (uint32_t seq = 0; seq < BLOCKS && !failed; seq++) {
    const uint64_t k = (uint64_t)seq * BLOCK;
    for (int i = 0; i < BLOCK; i++)
      for (int j = 0; j < 3; j++) s[i].rho_m[j] = value(k + (uint64_t)i, 9, j);
    failed = tsc_measured_commands(m, s, BLOCK, err, sizeof err) < 0;
    if (!failed) {
      tsc_feedback_view v = block(&b, seq, k, seq + 1 == BLOCKS);
      failed = tsc_measured_feedback(m, &v, note, sizeof note) < 0;
      if (failed) snprintf(err, sizeof err, "%s", note);
    }
  }
  tsc_measured_stats st;
  if (!failed) failed = tsc_measured_finish(m, &st, err, sizeof err) < 0;
  if (!failed) failed = tsc_measured_commit(m, err, sizeof err) != TSC_EXIT_OK;
  assert_int_equal(setrlimit(RLIMIT_FSIZE, &old), 0);
  (void)signal(SIGXFSZ, was);
  print_message("the file size limit: %s\n", err);
  assert_true(failed);
  assert_true(err[0] != 0);
  tsc_measured_free(m);
  assert_int_equal(rmdir(path), 0); /* fails when anything is left */
}

static void test_bad_destinations(void **state) {
  (void)state;
  char err[256];
  tsc_measured *m = (tsc_measured *)&m;
  assert_int_equal(
      tsc_measured_open_file(&m, "-", TSC_FORMAT_HDF5, false, NULL, RATE, err, sizeof err),
      TSC_EXIT_USAGE);
  assert_null(m);
  assert_int_equal(tsc_measured_open_file(&m, "/nonexistent-meash5/m.h5", TSC_FORMAT_HDF5, false,
                                          NULL, RATE, err, sizeof err),
                   TSC_EXIT_ERROR);
  assert_null(m);
  assert_non_null(strstr(err, "/nonexistent-meash5/m.h5"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_same_as_csv),
      cmocka_unit_test(test_uncommitted_leaves_nothing),
      cmocka_unit_test(test_write_error_leaves_nothing),
      cmocka_unit_test(test_bad_destinations),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
