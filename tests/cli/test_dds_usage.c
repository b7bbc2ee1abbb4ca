/* Usage errors of the DDS subcommands, found before any DDS entity is
 * made (no daemon needed): exit 2 and one line that names the option. */
#include "tsc_test.h"
#include "cli_run.h"
#include "trishake/client.h"

static void expect_usage(const char *const *args, const char *want) {
  cli_result r;
  cli_run(args, &r);
  assert_int_equal(r.status, TSC_EXIT_USAGE);
  assert_non_null(strstr(r.err, want));
  size_t lines = 0;
  for (size_t i = 0; i < r.err_len; i++)
    lines += r.err[i] == '\n';
  assert_int_equal(lines, 1);
  assert_int_equal(r.out_len, 0);
  cli_result_free(&r);
}

/* '*' is a monitor's pattern: a request, an abort, a status or a replay
 * to it would reach no server and only time out. */
static void test_any_bench_refused(void **state) {
  (void)state;
  const char *const want = "--bench '*' (every bench) is for monitor only";
  const char *const submit[] = {"submit", "--profile", "paper-1", "--bench", "*", NULL};
  const char *const abort_[] = {"abort", "--bench", "*", NULL};
  const char *const status[] = {"status", "--bench", "*", NULL};
  const char *const replay[] = {"replay", "--bench", "*", "x.AT2", NULL};
  expect_usage(submit, want);
  expect_usage(abort_, want);
  expect_usage(status, want);
  expect_usage(replay, want);
}

static void test_bench_length(void **state) {
  (void)state;
  const char *const empty[] = {"submit", "--profile", "paper-1", "--bench", "", NULL};
  expect_usage(empty, "--bench: must be 1 to 127 bytes");
  const char *const mon[] = {"monitor", "--bench", "", NULL};
  expect_usage(mon, "--bench: must be 1 to 127 bytes");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_any_bench_refused),
      cmocka_unit_test(test_bench_length),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
