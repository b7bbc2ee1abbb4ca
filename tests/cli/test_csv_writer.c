/* The two-thread CSV writer (csv_writer.c): the same bytes as the one-thread
 * tsc_csv_write_samples for every write size and sequence of sizes, the
 * worker really formatting, a write error reported and the worker idle
 * after it, and the worker joined when a sample file is committed, kept
 * partial or discarded. */
#include "tsc_test.h"
#include "trishake/client.h"
#include "csv_writer.h"

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>

enum { PAPER1_N = 600000 };

static tsk_sample *paper1; /* PAPER1_N samples of paper-1 at 10 kHz */

static int setup_paper1(void **state) {
  (void)state;
  tsc_profile_args pa;
  tsc_profile_args_init(&pa);
  char err[256];
  tsc_profile_view v;
  tsk_model m;
  const tsk_robot r = tsk_robot_default();
  tsk_summary sum;
  tsk_summary_init(&sum);
  paper1 = malloc(PAPER1_N * sizeof *paper1);
  pa.rate_hz = 10000;
  pa.duration_s = PAPER1_N / 10000.0;
  pa.duration_given = true;
  const bool ok = paper1 && tsc_profile_add_named(&pa, "paper-1", err, sizeof err) == TSC_EXIT_OK &&
                  tsc_profile_args_view(&pa, &v, err, sizeof err) == TSC_EXIT_OK &&
                  tsk_model_init(&m, &r, NULL) == TSK_OK &&
                  tsk_predict_block(&m, &v.profile, v.rate_hz, 0, PAPER1_N, paper1, &sum, NULL) ==
                      TSK_OK;
  tsc_profile_args_free(&pa);
  return ok ? 0 : -1;
}

static int teardown_paper1(void **state) {
  (void)state;
  free(paper1);
  return 0;
}

/* Asserts that two streams hold the same bytes; closes both. */
static void assert_streams_equal(FILE *a, FILE *b) {
  size_t la, lb;
  char *ta = tsc_test_slurp(a, &la), *tb = tsc_test_slurp(b, &lb);
  assert_int_equal(la, lb);
  assert_memory_equal(ta, tb, la);
  free(ta);
  free(tb);
}

/* Asserts that `path` holds the header and the first n rows of paper1 as
 * the one-thread writer writes them; removes it. */
static void assert_file_is_paper1(const char *path, size_t n) {
  FILE *f = fopen(path, "rb"), *ref = tmpfile();
  assert_non_null(f);
  assert_non_null(ref);
  assert_int_equal(fseek(f, 0, SEEK_END), 0);
  assert_int_equal(tsc_csv_write_header(ref), 0);
  assert_int_equal(tsc_csv_write_samples(ref, paper1, n), 0);
  assert_streams_equal(f, ref);
  assert_int_equal(remove(path), 0);
}

/* Asserts that the two-thread writer writes, for the writes of sizes[]
 * taken in turn from paper1, the bytes tsc_csv_write_samples writes. */
static void assert_same_as_one_thread(const size_t *sizes, size_t n_sizes, bool two_threads) {
  FILE *a = tmpfile(), *b = tmpfile();
  assert_non_null(a);
  assert_non_null(b);
  tsc__csv_writer *w = tsc__csv_writer_new(a, two_threads);
  assert_non_null(w);
  assert_int_equal(tsc__csv_writer_threads(w), two_threads ? 2 : 1);
  size_t at = 0;
  for (size_t i = 0; i < n_sizes; i++) {
    assert_true(at + sizes[i] <= PAPER1_N);
    assert_int_equal(tsc__csv_writer_write(w, paper1 + at, sizes[i]), 0);
    assert_int_equal(tsc_csv_write_samples(b, paper1 + at, sizes[i]), 0);
    at += sizes[i];
  }
  tsc__csv_writer_free(w);
  assert_streams_equal(a, b);
}

static void test_sizes_one_write_each(void **state) {
  (void)state;
  const size_t min = TSC__CSV_TWO_THREADS_MIN, block = TSC__CSV_BLOCK_ROWS;
  const size_t sizes[] = {0,       1,       2,
                          3,       min - 1, min,
                          min + 1, block * TSC__CSV_SLOTS, block * 9 + 7,
                          block * TSC__CSV_SLOTS * 5 + 1};
  for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
    assert_same_as_one_thread(&sizes[i], 1, true);
    assert_same_as_one_thread(&sizes[i], 1, false);
  }
}

static void test_sizes_in_sequence(void **state) {
  (void)state;
  size_t sizes[150], total = 0, n = 0;
  uint64_t x = 88172645463325252u; /* xorshift: sizes 0 .. 4 * min, reproducible */
  while (n < 150) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    const size_t k = (size_t)(x % (4 * TSC__CSV_TWO_THREADS_MIN + 1));
    if (total + k > PAPER1_N) break;
    sizes[n++] = k;
    total += k;
  }
  assert_int_equal(n, 150);
  assert_same_as_one_thread(sizes, n, true);
}

static char dir[] = "/tmp/tsc-csv-writer-XXXXXX";

static bool exists(const char *name) {
  char p[256];
  struct stat st;
  (void)snprintf(p, sizeof p, "%s/%s", dir, name);
  return stat(p, &st) == 0;
}

/* Threads of this process (/proc/self/task). */
static int threads_now(void) {
  DIR *d = opendir("/proc/self/task");
  assert_non_null(d);
  int n = 0;
  for (const struct dirent *e; (e = readdir(d));)
    if (e->d_name[0] != '.') n++;
  closedir(d);
  return n;
}

static void open_csv(tsc_sample_file *sf, const char *name) {
  char p[256], err[256];
  (void)snprintf(p, sizeof p, "%s/%s", dir, name);
  assert_int_equal(tsc_sample_file_open(sf, p, TSC_FORMAT_CSV, false, NULL, err, sizeof err),
                   TSC_EXIT_OK);
}

/* The whole of paper-1 through the sample file as predict writes it: the
 * same file as the one-thread writer's, and the worker did part of it. */
static void test_paper1_through_sample_file(void **state) {
  (void)state;
  const int before = threads_now();
  tsc_sample_file sf;
  open_csv(&sf, "p1.csv");
  assert_int_equal(threads_now(), before + 1);
  for (size_t i = 0; i < PAPER1_N; i += 4096) {
    const size_t k = PAPER1_N - i < 4096 ? PAPER1_N - i : 4096;
    assert_int_equal(tsc_sample_file_write(&sf, paper1 + i, k), 0);
  }
  assert_true(tsc__csv_writer_worker_blocks(sf.csv) > 0);
  char err[256];
  assert_int_equal(tsc_sample_file_commit(&sf, NULL, err, sizeof err), TSC_EXIT_OK);
  assert_int_equal(threads_now(), before);

  char p[256];
  (void)snprintf(p, sizeof p, "%s/p1.csv", dir);
  assert_file_is_paper1(p, PAPER1_N);
}

/* Discard and keep_partial join the worker, idle since open or after
 * writes; keep_partial keeps every row written. */
static void test_worker_joined(void **state) {
  (void)state;
  const int before = threads_now();
  tsc_sample_file sf;
  open_csv(&sf, "idle.csv");
  assert_int_equal(threads_now(), before + 1);
  tsc_sample_file_discard(&sf);
  assert_int_equal(threads_now(), before);
  assert_false(exists("idle.csv.tmp"));

  open_csv(&sf, "some.csv");
  assert_int_equal(tsc_sample_file_write(&sf, paper1, 5000), 0);
  tsc_sample_file_discard(&sf);
  assert_int_equal(threads_now(), before);
  assert_false(exists("some.csv") || exists("some.csv.tmp"));

  open_csv(&sf, "part.csv");
  assert_int_equal(tsc_sample_file_write(&sf, paper1, 5000), 0);
  char kept[512], err[256];
  assert_int_equal(tsc_sample_file_keep_partial(&sf, NULL, kept, sizeof kept, err, sizeof err),
                   TSC_EXIT_OK);
  assert_int_equal(threads_now(), before);
  assert_file_is_paper1(kept, 5000);
}

/* A write that fails in the middle (the file size limit: EFBIG from the
 * caller's fwrite, on a regular file): -1 with errno, the writer usable
 * and joinable, and after discard neither FILE nor FILE.tmp. */
static void test_write_error_in_the_middle(void **state) {
  (void)state;
  struct rlimit old, small = {.rlim_cur = 1 << 20};
  assert_int_equal(getrlimit(RLIMIT_FSIZE, &old), 0);
  small.rlim_max = old.rlim_max;
  void (*was)(int) = signal(SIGXFSZ, SIG_IGN);
  assert_true(was != SIG_ERR);
  const int before = threads_now();
  tsc_sample_file sf;
  open_csv(&sf, "big.csv");
  assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
  errno = 0;
  const int rc = tsc_sample_file_write(&sf, paper1, 100000); /* ~31 MB */
  const int e = errno;
  assert_int_equal(setrlimit(RLIMIT_FSIZE, &old), 0);
  assert_int_equal(rc, -1);
  assert_int_equal(e, EFBIG);
  assert_true(tsc__csv_writer_threads(sf.csv) == 2);
  tsc_sample_file_discard(&sf);
  assert_int_equal(threads_now(), before);
  assert_false(exists("big.csv") || exists("big.csv.tmp"));
  (void)signal(SIGXFSZ, was);
}

int main(void) {
  if (!mkdtemp(dir)) return 1;
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_sizes_one_write_each),
      cmocka_unit_test(test_sizes_in_sequence),
      cmocka_unit_test(test_paper1_through_sample_file),
      cmocka_unit_test(test_worker_joined),
      cmocka_unit_test(test_write_error_in_the_middle),
  };
  const int failed = cmocka_run_group_tests(tests, setup_paper1, teardown_paper1);
  (void)rmdir(dir);
  return failed;
}
