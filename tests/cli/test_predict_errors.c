/* Bad input to trishake predict: one line "trishake predict: <what>" on
 * stderr, nothing on stdout, and the documented exit status. */
#include "tsc_test.h"
#include "cli_run.h"
#include "trishake/client.h"

typedef struct bad_run {
  const char *args[12];
  int status;
  const char *contains;
} bad_run;

static const bad_run cases[] = {
    {{"predict", "--profile", "paper-1", "--bogus", NULL},
     TSC_EXIT_USAGE,
     "unknown option '--bogus'"},
    {{"predict", "--profile", "paper-1", "-z", NULL}, TSC_EXIT_USAGE, "unknown option '-z'"},
    {{"predict", "--profile", "paper-1", "--x", NULL},
     TSC_EXIT_USAGE,
     "option '--x' needs an argument"},
    {{"predict", "--profile", "paper-1", "-o", NULL},
     TSC_EXIT_USAGE,
     "option '-o' needs an argument"},
    {{"predict", "--profile", "paper-1", "extra", NULL},
     TSC_EXIT_USAGE,
     "unexpected argument 'extra'"},
    {{"predict", "--x", "2:abc", NULL},
     TSC_EXIT_USAGE,
     "--x '2:abc': FREQ_HZ: not a number: 'abc'"},
    {{"predict", "--y", "2:10:0:1:9", NULL}, TSC_EXIT_USAGE, "--y '2:10:0:1:9': too many fields"},
    {{"predict", "--theta", "nan:10", NULL},
     TSC_EXIT_USAGE,
     "--theta 'nan:10': AMP: must be finite"},
    {{"predict", "--x", "2::", NULL}, TSC_EXIT_USAGE, "--x '2::': FREQ_HZ: empty"},
    {{"predict", "--profile", "paper-1", "--rate", "0", NULL},
     TSC_EXIT_USAGE,
     "--rate: must be finite and > 0"},
    {{"predict", "--profile", "paper-1", "--rate", "-100", NULL},
     TSC_EXIT_USAGE,
     "--rate: must be finite and > 0"},
    {{"predict", "--profile", "paper-1", "--rate", "nan", NULL},
     TSC_EXIT_USAGE,
     "--rate: must be finite and > 0"},
    {{"predict", "--profile", "paper-1", "--duration", "1e6", NULL},
     TSC_EXIT_USAGE,
     "makes 1e+09 samples, at most 1e+08"},
    {{"predict", "--profile", "paper-1", "--duration", "0.0001", NULL},
     TSC_EXIT_USAGE,
     "--duration 0.0001 s at --rate 1000 Hz makes no sample"},
    {{"predict", "--profile", "paper-1", "--ramp", "0.5", NULL},
     TSC_EXIT_USAGE,
     "--ramp 0.5 s: a ramp in and a ramp out do not fit in --duration 0.6 s"},
    {{"predict", "--profile", "paper-3", NULL}, TSC_EXIT_USAGE, "unknown profile 'paper-3'"},
    {{"predict", NULL}, TSC_EXIT_USAGE, "no motion"},
    {{"predict", "--rate", "2000", NULL}, TSC_EXIT_USAGE, "no motion"},
    {{"predict", "--profile", "paper-1", "--robot", "/nonexistent/robot.json", NULL},
     TSC_EXIT_ERROR,
     "/nonexistent/robot.json: No such file or directory"},
    {{"predict", "--profile", "paper-1", "--out", "/nonexistent/out.csv", NULL},
     TSC_EXIT_ERROR,
     "/nonexistent/out.csv.tmp: No such file or directory"},
};

static void test_each_bad_input(void **state) {
  (void)state;
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    cli_result r;
    cli_run(cases[i].args, &r);
    print_message("%s", r.err);
    assert_int_equal(r.status, cases[i].status);
    cli_assert_one_line(r.err, "trishake predict: ", cases[i].contains);
    assert_int_equal(r.out_len, 0);
    cli_result_free(&r);
  }
}

/* A bad robot file: its message names the file and the key; status 2. */
static void test_bad_robot_file(void **state) {
  (void)state;
  static const struct {
    const char *text, *after_path;
  } bad[] = {
      {"{\"link_lenght_m\": 0.16}\n", ": link_lenght_m: unknown key"},
      {"{\n\"link_length_m\": nan\n}\n", ":2:"},
      {"{\"limits\": {\"force_peak_N\": -1}}", ": limits.force_peak_N: must be"},
  };
  char *dir = cli_tmpdir();
  char *robot = cli_path(dir, "robot.json");
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    cli_write_file(robot, bad[i].text);
    const char *const args[] = {"predict", "--profile", "paper-1", "--robot", robot, NULL};
    cli_result r;
    cli_run(args, &r);
    print_message("%s", r.err);
    assert_int_equal(r.status, TSC_EXIT_USAGE);
    char prefix[600];
    snprintf(prefix, sizeof prefix, "trishake predict: %s%s", robot, bad[i].after_path);
    cli_assert_one_line(r.err, prefix, "");
    assert_int_equal(r.out_len, 0);
    cli_result_free(&r);
  }
  assert_int_equal(remove(robot), 0);
  assert_int_equal(rmdir(dir), 0);
  free(robot);
  free(dir);
}

/* A good robot file is used: a weaker actuator breaks its force limit. */
static void test_robot_file_used(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  char *robot = cli_path(dir, "weak.json");
  cli_write_file(robot, "{\"limits\": {\"force_peak_N\": 20}}\n");
  const char *const args[] = {"predict", "--profile", "paper-1", "--robot", robot, NULL};
  cli_result r;
  cli_run(args, &r);
  assert_int_equal(r.status, TSC_EXIT_LIMIT);
  assert_non_null(strstr(r.err, "limit 20 N"));
  cli_result_free(&r);
  assert_int_equal(remove(robot), 0);
  assert_int_equal(rmdir(dir), 0);
  free(robot);
  free(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_each_bad_input),
      cmocka_unit_test(test_bad_robot_file),
      cmocka_unit_test(test_robot_file_used),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
