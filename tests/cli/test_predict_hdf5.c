/* trishake predict --format hdf5, read back with the HDF5 library: the
 * datasets hold the CSV's values bit for bit (paper-1, paper-2), carry
 * their units, and the file carries the robot, limits, request, summary and
 * version; --format and .h5 choose the format; bad --format and
 * destinations are refused with no file left. */
#include "tsc_test.h"
#include "cli_run.h"

#include <hdf5.h>

#include "h5_attr.h"

enum { NCOLS = 16 };

static const char header[] =
    "t_s,x_m,y_m,theta_rad,rho1_m,rho2_m,rho3_m,rhodot1_mps,rhodot2_mps,rhodot3_mps,"
    "rhoddot1_mps2,rhoddot2_mps2,rhoddot3_mps2,tau1_N,tau2_N,tau3_N\n";

static const struct {
  const char *name, *units;
  int width, first_col;
} datasets[] = {
    {"t_s", "s", 1, 0},        {"x_m", "m", 1, 1},          {"y_m", "m", 1, 2},
    {"theta_rad", "rad", 1, 3}, {"rho_m", "m", 3, 4},        {"rhodot_mps", "m/s", 3, 7},
    {"rhoddot_mps2", "m/s^2", 3, 10}, {"tau_N", "N", 3, 13},
};

static void run_ok(const char *const args[]) {
  cli_result r;
  cli_run(args, &r);
  if (r.status != 0) print_error("stderr: %s\n", r.err);
  assert_int_equal(r.status, 0);
  cli_result_free(&r);
}

static double double_attr(hid_t obj, const char *name) {
  double v = -1;
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  assert_true(a >= 0);
  assert_true(H5Aread(a, H5T_NATIVE_DOUBLE, &v) >= 0);
  H5Aclose(a);
  return v;
}

/* Reads every dataset into row-major [n][16], as the CSV's columns. */
static size_t read_h5(const char *path, double **values) {
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  assert_true(f >= 0);
  size_t n = 0;
  double *v = NULL;
  for (size_t d = 0; d < sizeof datasets / sizeof datasets[0]; d++) {
    hid_t ds = H5Dopen2(f, datasets[d].name, H5P_DEFAULT);
    assert_true(ds >= 0);
    hid_t sp = H5Dget_space(ds);
    hsize_t dims[2] = {0, 0};
    assert_int_equal(H5Sget_simple_extent_ndims(sp), datasets[d].width == 1 ? 1 : 2);
    H5Sget_simple_extent_dims(sp, dims, NULL);
    if (d == 0) {
      n = dims[0];
      v = malloc(n * NCOLS * sizeof *v);
      assert_non_null(v);
    }
    assert_int_equal(dims[0], n);
    const size_t w = (size_t)datasets[d].width;
    double *col = malloc(n * w * sizeof *col);
    assert_non_null(col);
    assert_true(H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, col) >= 0);
    for (size_t i = 0; i < n; i++)
      for (size_t j = 0; j < w; j++) v[i * NCOLS + (size_t)datasets[d].first_col + j] = col[i * w + j];
    free(col);
    char *units = text_attr(ds, "units");
    assert_string_equal(units, datasets[d].units);
    free(units);
    H5Sclose(sp);
    H5Dclose(ds);
  }
  H5Fclose(f);
  *values = v;
  return n;
}

/* predict PROFILE-ARGS to CSV and to HDF5; every value the same bits. */
static void check_same(const char *dir, const char *const profile[], size_t want_rows) {
  char *csv = cli_path(dir, "p.csv"), *h5 = cli_path(dir, "p.h5");
  const char *args[16] = {"predict"};
  size_t k = 1;
  for (; profile[k - 1]; k++) args[k] = profile[k - 1];
  args[k] = "--out";
  args[k + 1] = csv;
  args[k + 2] = NULL;
  run_ok(args);
  args[k + 1] = h5;
  run_ok(args);
  char *text = cli_read_file(csv, NULL);
  double *from_csv, *from_h5;
  size_t rows = cli_parse_csv(text, header, NCOLS, &from_csv);
  assert_int_equal(rows, want_rows);
  assert_int_equal(read_h5(h5, &from_h5), rows);
  assert_memory_equal(from_csv, from_h5, rows * NCOLS * sizeof(double));
  free(from_csv);
  free(from_h5);
  free(text);
  remove(csv);
  remove(h5);
  free(csv);
  free(h5);
}

static void test_paper_profiles_equal_the_csv(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  const char *const p1[] = {"--profile", "paper-1", NULL};
  check_same(dir, p1, 600);
  const char *const p2[] = {"--profile", "paper-2", "--rate", "2000", "--duration", "0.5", NULL};
  check_same(dir, p2, 1000);
  rmdir(dir);
  free(dir);
}

static void test_units_and_metadata(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  char *h5 = cli_path(dir, "m.h5");
  const char *const args[] = {"predict", "--profile", "paper-1", "--out", h5, NULL};
  run_ok(args);
  hid_t f = H5Fopen(h5, H5F_ACC_RDONLY, H5P_DEFAULT);
  assert_true(f >= 0);
  char *s = text_attr(f, "program");
  assert_string_equal(s, "trishake predict");
  free(s);
  s = text_attr(f, "version");
  assert_string_equal(s, TSC_TEST_VERSION);
  free(s);
  s = text_attr(f, "robot");
  assert_non_null(strstr(s, "\"base_side_m\": 0.4"));
  free(s);
  s = text_attr(f, "request");
  assert_non_null(strstr(s, "trishake predict --profile paper-1 --out "));
  free(s);
  assert_true(double_attr(f, "limit_force_peak_N") == 262.0);
  assert_true(double_attr(f, "limit_stroke_half_m") == 12.45e-3);
  assert_true(double_attr(f, "rate_hz") == 1000.0);
  assert_true(double_attr(f, "complete") == 1.0);
  assert_true(double_attr(f, "n_samples") == 600.0);
  assert_true(double_attr(f, "summary_n_violated") == 0.0);
  hid_t a = H5Aopen(f, "summary_peak_tau_N", H5P_DEFAULT);
  double peaks[3] = {0};
  assert_true(H5Aread(a, H5T_NATIVE_DOUBLE, peaks) >= 0);
  H5Aclose(a);
  for (int j = 0; j < 3; j++) assert_true(peaks[j] > 10.0 && peaks[j] < 262.0);
  H5Fclose(f);
  remove(h5);
  free(h5);
  rmdir(dir);
  free(dir);
}

static void test_format_choice(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  char *dat = cli_path(dir, "x.dat"), *h5 = cli_path(dir, "x.h5");
  const char *const as_h5[] = {"predict", "--profile", "paper-1", "--format", "hdf5", "--out", dat, NULL};
  run_ok(as_h5);
  assert_true(H5Fis_hdf5(dat) > 0);
  const char *const as_csv[] = {"predict", "--profile", "paper-1", "--format", "csv", "--out", h5, NULL};
  run_ok(as_csv);
  char *text = cli_read_file(h5, NULL);
  assert_int_equal(strncmp(text, "t_s,x_m,", 8), 0);
  free(text);
  remove(dat);
  remove(h5);

  cli_result r;
  const char *const unknown[] = {"predict", "--profile", "paper-1", "--format", "xml", "--out", h5, NULL};
  cli_run(unknown, &r);
  assert_int_equal(r.status, 2);
  cli_assert_one_line(r.err, "trishake predict: ", "--format: must be csv or hdf5, got 'xml'");
  cli_result_free(&r);
  const char *const to_stdout[] = {"predict", "--profile", "paper-1", "--format", "hdf5", NULL};
  cli_run(to_stdout, &r);
  assert_int_equal(r.status, 2);
  cli_assert_one_line(r.err, "trishake predict: ", "needs a regular file");
  assert_int_equal(r.out_len, 0);
  cli_result_free(&r);
  const char *const unwritable[] = {"predict", "--profile", "paper-1", "--out", "/nonexistent-dir/x.h5", NULL};
  cli_run(unwritable, &r);
  assert_int_equal(r.status, 1);
  cli_assert_one_line(r.err, "trishake predict: ", "/nonexistent-dir/x.h5.tmp: cannot create the HDF5 file");
  cli_result_free(&r);
  assert_false(cli_exists(h5));
  assert_false(cli_exists(dat));
  free(dat);
  free(h5);
  rmdir(dir);
  free(dir);
}

static void test_compress(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  char *plain = cli_path(dir, "plain.h5"), *packed = cli_path(dir, "packed.h5");
  const char *const a1[] = {"predict", "--profile", "paper-2", "--duration", "10", "--out", plain, NULL};
  const char *const a2[] = {"predict", "--profile", "paper-2", "--duration", "10", "--compress",
                            "--out", packed, NULL};
  run_ok(a1);
  run_ok(a2);
  double *v1, *v2;
  size_t n = read_h5(plain, &v1);
  assert_int_equal(read_h5(packed, &v2), n);
  assert_memory_equal(v1, v2, n * NCOLS * sizeof(double));
  size_t l1 = 0, l2 = 0;
  free(cli_read_file(plain, &l1));
  free(cli_read_file(packed, &l2));
  assert_true(l2 < l1 * 3 / 4);
  free(v1);
  free(v2);
  remove(plain);
  remove(packed);
  free(plain);
  free(packed);
  rmdir(dir);
  free(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_paper_profiles_equal_the_csv),
      cmocka_unit_test(test_units_and_metadata),
      cmocka_unit_test(test_format_choice),
      cmocka_unit_test(test_compress),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
