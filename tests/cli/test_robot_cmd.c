/* trishake robot prints a robot file: the default robot reads back exactly,
 * a --robot FILE comes back with its overrides and the defaults filled in. */
#include "tsc_test.h"
#include "cli_run.h"
#include "trishake/io.h"

static void test_default_round_trips(void **state) {
  (void)state;
  const char *const args[] = {"robot", NULL};
  cli_result r;
  cli_run(args, &r);
  assert_int_equal(r.status, 0);
  tsk_robot back;
  tsk_diag diag = {{0}};
  int rc = tsio_robot_parse(r.out, r.out_len, &back, &diag);
  if (rc) print_error("%s\n", diag.msg);
  assert_int_equal(rc, TSK_OK);
  const tsk_robot def = tsk_robot_default();
  assert_memory_equal(&back, &def, sizeof def);
  /* and it is the shipped file's content */
  tsk_robot shipped;
  assert_int_equal(tsio_robot_load(TSC_TEST_PAPER_ROBOT, &shipped, &diag), TSK_OK);
  assert_memory_equal(&shipped, &back, sizeof back);
  cli_result_free(&r);
}

static void test_file_with_overrides(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  char *path = cli_path(dir, "r.json");
  cli_write_file(path, "{\"slider_damping_Nspm\": 12.5, \"limits\": {\"speed_max_mps\": 0.8}}");
  const char *const args[] = {"robot", "--robot", path, NULL};
  cli_result r;
  cli_run(args, &r);
  assert_int_equal(r.status, 0);
  tsk_robot back, want = tsk_robot_default();
  want.slider_damping_Nspm = 12.5;
  want.limits.speed_max_mps = 0.8;
  tsk_diag diag;
  assert_int_equal(tsio_robot_parse(r.out, r.out_len, &back, &diag), TSK_OK);
  assert_memory_equal(&back, &want, sizeof want);
  cli_result_free(&r);

  cli_write_file(path, "{\"slider_damping_Nspm\": -1}");
  cli_run(args, &r);
  assert_int_equal(r.status, 2);
  cli_assert_one_line(r.err, "trishake robot: ", "slider_damping_Nspm: must be");
  assert_int_equal(r.out_len, 0);
  cli_result_free(&r);
  assert_int_equal(remove(path), 0);
  assert_int_equal(rmdir(dir), 0);
  free(path);
  free(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_default_round_trips),
      cmocka_unit_test(test_file_with_overrides),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
