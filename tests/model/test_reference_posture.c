/* The reference posture against values computed by hand from the notes:
 * R = b / sqrt 3, r = a / sqrt 3, d_j = (R - r) / 2, phi_Aj = asin(d_j / l). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "trishake/model.h"

static void reference_posture_matches_hand_values(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  tsk_model m;
  assert_int_equal(tsk_model_init(&m, &r, NULL), TSK_OK);
  tsk_posture pos;
  const double p0[3] = {0, 0, 0};
  assert_int_equal(tsk_posture_solve(&m, p0, &pos, NULL), TSK_OK);
  double phi_a[3], phi_m[3];
  tsk_posture_angles(&pos, phi_a, phi_m);
  /* by hand: R = 230.940 mm, r = 63.509 mm, d = 83.716 mm, phi_A = 31.7368 deg */
  const double d_hand_m = 0.0837157, phi_hand_deg = 31.7368;
  for (int j = 0; j < 3; j++) {
    const double n[2] = {-m.e[j][1], m.e[j][0]};
    const double d = n[0] * (pos.m_m[j][0] - m.b[j][0]) + n[1] * (pos.m_m[j][1] - m.b[j][1]);
    assert_true(fabs(d - d_hand_m) < 1e-6);
    assert_true(fabs(phi_a[j] * 180.0 / 3.14159265358979323846 - phi_hand_deg) < 1e-3);
    assert_true(fabs(pos.rho_m[j]) < 1e-15); /* mid-stroke by definition */
    /* A_j lies on rail j, and |A_j M_j| = l */
    const double da = n[0] * (pos.a_m[j][0] - m.b[j][0]) + n[1] * (pos.a_m[j][1] - m.b[j][1]);
    assert_true(fabs(da) < 1e-15);
    const double lx = pos.m_m[j][0] - pos.a_m[j][0], ly = pos.m_m[j][1] - pos.a_m[j][1];
    assert_true(fabs(sqrt(lx * lx + ly * ly) - r.link_length_m) < 1e-15);
    /* notes: h_j1 = r sin(phi_Mj - pi/6), phi_Mj = pi + theta - phi_Aj */
    assert_true(fabs(pos.H[j][0] - m.r_m * sin(phi_m[j] - 3.14159265358979323846 / 6)) <
                1e-15);
  }
  /* symmetric robot: the three limbs are the same at the reference posture */
  assert_true(fabs(phi_a[1] - phi_a[0]) < 1e-14);
  assert_true(fabs(m.R_m - 0.4 / sqrt(3.0)) < 1e-15);
}

static void vertex_one_sits_lower_right(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  tsk_model m;
  assert_int_equal(tsk_model_init(&m, &r, NULL), TSK_OK);
  tsk_posture pos;
  const double p0[3] = {0, 0, 0};
  assert_int_equal(tsk_posture_solve(&m, p0, &pos, NULL), TSK_OK);
  /* M_1 = r [cos(-30 deg), sin(-30 deg)], rail 1 is the bottom side y = -R/2 */
  assert_true(fabs(pos.m_m[0][0] - 0.055) < 1e-12);
  assert_true(fabs(pos.m_m[0][1] + m.r_m / 2) < 1e-12);
  assert_true(fabs(pos.a_m[0][1] + m.R_m / 2) < 1e-12);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(reference_posture_matches_hand_values),
      cmocka_unit_test(vertex_one_sits_lower_right),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
