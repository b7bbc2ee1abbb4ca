/* tsio_robot_to_json writes a robot file that reads back to the same
 * doubles, snprintf-style. */
#include "io_test_util.h"

#include <math.h>

static void roundtrip(const tsk_robot *r) {
  char text[4096];
  int len = tsio_robot_to_json(r, text, sizeof text);
  assert_true(len > 0 && (size_t)len < sizeof text);
  assert_int_equal(strlen(text), (size_t)len);
  tsk_robot back;
  tsk_diag diag = {{0}};
  int rc = tsio_robot_parse(text, (size_t)len, &back, &diag);
  if (rc) print_error("%s\n%s", diag.msg, text);
  assert_int_equal(rc, TSK_OK);
  tsio_test_assert_robot_eq(&back, r);
}

static void test_default(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  roundtrip(&r);
}

/* Values that need all 17 digits, tiny exponents, negative gravity. */
static void test_awkward_values(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  r.link_mass_kg = 1.0 / 3.0;
  r.link_inertia_kgm2 = 1e-20;
  r.platform_mass_kg = 0.1 + 0.2;
  r.gravity_mps2[0] = -9.80665 * sin(0.01);
  r.gravity_mps2[1] = nextafter(1.0, 2.0);
  r.limits.speed_max_mps = 1.5;
  roundtrip(&r);
}

static void test_short_buffer(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  char full[4096];
  int len = tsio_robot_to_json(&r, full, sizeof full);
  assert_true(len > 10);
  assert_int_equal(tsio_robot_to_json(&r, NULL, 0), len);
  char small[8];
  assert_int_equal(tsio_robot_to_json(&r, small, sizeof small), len);
  assert_int_equal(strlen(small), sizeof small - 1);
  assert_memory_equal(small, full, sizeof small - 1);
}

static void test_non_finite_refused(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  r.limits.cond_h_max = INFINITY;
  char text[4096] = "untouched";
  assert_int_equal(tsio_robot_to_json(&r, text, sizeof text), TSK_EINVAL);
  assert_string_equal(text, "untouched");
  r = tsk_robot_default();
  r.gravity_mps2[1] = NAN;
  assert_int_equal(tsio_robot_to_json(&r, text, sizeof text), TSK_EINVAL);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_default),
      cmocka_unit_test(test_awkward_values),
      cmocka_unit_test(test_short_buffer),
      cmocka_unit_test(test_non_finite_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
