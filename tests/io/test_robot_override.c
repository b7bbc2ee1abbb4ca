/* A robot file overrides exactly the fields it names; the rest keep
 * tsk_robot_default(). */
#include "io_test_util.h"

static tsk_robot parse_ok(const char *text) {
  tsk_robot r;
  memset(&r, 0, sizeof r);
  tsk_diag diag = {{0}};
  int rc = tsio_robot_parse(text, strlen(text), &r, &diag);
  if (rc) print_error("%s\n", diag.msg);
  assert_int_equal(rc, TSK_OK);
  return r;
}

static void test_empty_object_is_default(void **state) {
  (void)state;
  tsk_robot r = parse_ok("{}");
  tsk_robot def = tsk_robot_default();
  tsio_test_assert_robot_eq(&r, &def);
}

static void test_one_top_level_field(void **state) {
  (void)state;
  tsk_robot r = parse_ok("{\"link_length_m\": 0.17}");
  tsk_robot want = tsk_robot_default();
  want.link_length_m = 0.17;
  tsio_test_assert_robot_eq(&r, &want);
}

static void test_one_limit(void **state) {
  (void)state;
  /* an integer is a number too */
  tsk_robot r = parse_ok("{\"limits\": {\"force_peak_N\": 300}}");
  tsk_robot want = tsk_robot_default();
  want.limits.force_peak_N = 300.0;
  tsio_test_assert_robot_eq(&r, &want);
}

static void test_gravity_array(void **state) {
  (void)state;
  tsk_robot r = parse_ok("{\"gravity_mps2\": [0.5, -1.25], \"slider_damping_Nspm\": 2}");
  tsk_robot want = tsk_robot_default();
  want.gravity_mps2[0] = 0.5;
  want.gravity_mps2[1] = -1.25;
  want.slider_damping_Nspm = 2.0;
  tsio_test_assert_robot_eq(&r, &want);
}

/* A failed parse leaves the caller's robot alone. */
static void test_failure_leaves_out_untouched(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  r.link_mass_kg = 9.0;
  const tsk_robot before = r;
  const char *text = "{\"link_length_m\": 0.17, \"link_mass_kg\": -1}";
  tsk_diag diag;
  assert_int_equal(tsio_robot_parse(text, strlen(text), &r, &diag), TSK_EINVAL);
  assert_memory_equal(&r, &before, sizeof r);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_empty_object_is_default),
      cmocka_unit_test(test_one_top_level_field),
      cmocka_unit_test(test_one_limit),
      cmocka_unit_test(test_gravity_array),
      cmocka_unit_test(test_failure_leaves_out_untouched),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
