/* Invalid robot descriptions are refused with a message naming the field. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>

#include "trishake/model.h"

static void expect(const tsk_robot *r, int err, const char *needle) {
  tsk_diag d = {{0}};
  tsk_model m;
  assert_int_equal(tsk_model_init(&m, r, &d), err);
  if (!strstr(d.msg, needle)) fail_msg("message \"%s\" lacks \"%s\"", d.msg, needle);
}

static void default_is_valid(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  assert_int_equal(tsk_robot_validate(&r, NULL), TSK_OK);
}

static void bad_fields(void **state) {
  (void)state;
  tsk_robot r;
#define CASE(field, value, err, needle)                                                       \
  r = tsk_robot_default();                                                                    \
  r.field = (value);                                                                          \
  expect(&r, err, needle)
  CASE(base_side_m, 0.0, TSK_EINVAL, "base_side_m");
  CASE(platform_side_m, -0.1, TSK_EINVAL, "platform_side_m");
  CASE(link_length_m, NAN, TSK_EINVAL, "link_length_m");
  CASE(link_com_m, 0.2, TSK_EINVAL, "link_com_m");
  CASE(slider_mass_kg, 0.0, TSK_EINVAL, "slider_mass_kg");
  CASE(link_mass_kg, -1.0, TSK_EINVAL, "link_mass_kg");
  CASE(link_inertia_kgm2, INFINITY, TSK_EINVAL, "link_inertia_kgm2");
  CASE(platform_mass_kg, 0.0, TSK_EINVAL, "platform_mass_kg");
  CASE(platform_inertia_kgm2, -2.0, TSK_EINVAL, "platform_inertia_kgm2");
  CASE(gravity_mps2[1], NAN, TSK_EINVAL, "gravity_mps2[1]");
  CASE(slider_damping_Nspm, -1.0, TSK_EINVAL, "slider_damping_Nspm");
  CASE(limits.stroke_half_m, 0.0, TSK_EINVAL, "limits.stroke_half_m");
  CASE(limits.force_peak_N, -262.0, TSK_EINVAL, "limits.force_peak_N");
  CASE(limits.speed_max_mps, -1.0, TSK_EINVAL, "limits.speed_max_mps");
  CASE(limits.cos_phi_a_min, 1.0, TSK_EINVAL, "limits.cos_phi_a_min");
  CASE(limits.cond_h_max, 0.5, TSK_EINVAL, "limits.cond_h_max");
  CASE(platform_side_m, 0.5, TSK_EINVAL, "platform_side_m");
  /* geometry with no reachable reference posture: the links are too short */
  r = tsk_robot_default();
  r.link_length_m = 0.05;
  r.link_com_m = 0.025;
  expect(&r, TSK_EWORKSPACE, "link_length_m");
  /* reachable, but the reference posture breaks the serial margin */
  CASE(limits.cos_phi_a_min, 0.9, TSK_EWORKSPACE, "limits.cos_phi_a_min");
  CASE(limits.cond_h_max, 2.0, TSK_EWORKSPACE, "limits.cond_h_max");
#undef CASE
  assert_int_equal(tsk_robot_validate(NULL, NULL), TSK_EINVAL);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(default_is_valid),
      cmocka_unit_test(bad_fields),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
