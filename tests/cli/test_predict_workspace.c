/* A pose out of the workspace: exit 4, the message names the time, and the
 * output is never left looking complete. */
#include "tsc_test.h"
#include "cli_run.h"
#include "trishake/client.h"

/* 150 mm at 0.1 Hz on x: fine at t = 0, out of reach (a limb's distance to
 * its rail reaches the link length) after about 0.8 s. */
static const char *const far_x = "150:0.1";

static void test_mid_run_to_file(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  char *file = cli_path(dir, "far.csv"), *tmp = cli_path(dir, "far.csv.tmp");
  const char *const args[] = {"predict", "--x", far_x, "--duration", "2", "--out", file, NULL};
  cli_result r;
  cli_run(args, &r);
  print_message("%s", r.err);
  assert_int_equal(r.status, TSC_EXIT_WORKSPACE);
  cli_assert_one_line(r.err, "trishake predict: ", "t = 0.");
  assert_non_null(strstr(r.err, "no output file written"));
  assert_false(cli_exists(file));
  assert_false(cli_exists(tmp));
  cli_result_free(&r);
  assert_int_equal(rmdir(dir), 0);
  free(file);
  free(tmp);
  free(dir);
}

/* On stdout the rows before the failure are out already: the error says
 * the CSV is incomplete. */
static void test_mid_run_to_stdout(void **state) {
  (void)state;
  const char *const args[] = {"predict", "--x", far_x, "--duration", "2", "--rate", "10000", NULL};
  cli_result r;
  cli_run(args, &r);
  assert_int_equal(r.status, TSC_EXIT_WORKSPACE);
  cli_assert_one_line(r.err, "trishake predict: ", "the CSV on stdout is incomplete");
  assert_non_null(strstr(r.err, "t = 0."));
  assert_true(r.out_len > strlen(TSC_CSV_HEADER));
  assert_int_equal(strncmp(r.out, TSC_CSV_HEADER, strlen(TSC_CSV_HEADER)), 0);
  cli_result_free(&r);
}

/* Out of reach from t = 0: nothing at all on stdout. */
static void test_from_start(void **state) {
  (void)state;
  const char *const args[] = {"predict", "--y", "0:0:0:200", NULL};
  cli_result r;
  cli_run(args, &r);
  assert_int_equal(r.status, TSC_EXIT_WORKSPACE);
  cli_assert_one_line(r.err, "trishake predict: ", "t = 0 s");
  assert_non_null(strstr(r.err, "no CSV written"));
  assert_int_equal(r.out_len, 0);
  cli_result_free(&r);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_mid_run_to_file),
      cmocka_unit_test(test_mid_run_to_stdout),
      cmocka_unit_test(test_from_start),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
