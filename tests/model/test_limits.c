/* Limit checks over a profile: peaks, margins, first violation, messages. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "paper_profiles.h"

static void predict(const tsk_model *m, const tsk_profile *pr, double rate_hz, tsk_summary *s) {
  uint64_t n;
  assert_int_equal(tsk_sample_count(rate_hz, pr->duration_s, &n, NULL), TSK_OK);
  tsk_sample buf[256];
  tsk_summary_init(s);
  for (uint64_t k = 0; k < n; k += 256) {
    size_t c = (size_t)(n - k < 256 ? n - k : 256);
    tsk_diag d;
    int err = tsk_predict_block(m, pr, rate_hz, k, c, buf, s, &d);
    if (err) fail_msg("%s", d.msg);
  }
  assert_int_equal(s->n_samples, n);
}

static void paper1_stays_within_limits(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  tsk_model m;
  assert_int_equal(tsk_model_init(&m, &r, NULL), TSK_OK);
  paper_profile pp;
  paper_profile_make(&pp, 1, 0.6, 0.0);
  tsk_summary s;
  predict(&m, &pp.profile, 1000.0, &s);
  assert_int_equal(s.n_violated, 0);
  assert_int_equal(s.first_q, -1);
  /* the paper shows motor displacements of a few mm and forces of tens of N */
  for (int j = 0; j < 3; j++) {
    assert_true(s.peak_rho_m[j] > 1e-3 && s.peak_rho_m[j] < 12.45e-3);
    assert_true(s.peak_tau_N[j] > 10.0 && s.peak_tau_N[j] < 262.0);
  }
  assert_true(s.min_cos_phi_a > 0.7 && s.min_cos_phi_a < 0.86);
  assert_true(s.max_cond_h >= 3.0 && s.max_cond_h < 5.0);
}

static void force_violation_is_found_and_described(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  tsk_model m;
  assert_int_equal(tsk_model_init(&m, &r, NULL), TSK_OK);
  /* 40 Hz, 3 mm in x: accelerations near 190 m/s^2 need hundreds of N */
  const tsk_harmonic hx = {3e-3, 40.0, 0.0};
  tsk_profile pr = {.duration_s = 0.2};
  pr.axis[TSK_AXIS_X] = (tsk_axis){0.0, &hx, 1};
  tsk_summary s;
  predict(&m, &pr, 2000.0, &s);
  assert_true(s.n_violated >= 1);
  assert_int_equal(s.first_q, TSK_Q_FORCE);
  const tsk_violation *v = &s.viol[TSK_Q_FORCE][s.first_j];
  assert_true(v->present && fabs(v->value) > 262.0 && v->limit == 262.0);
  /* the first violation is the first sample over the limit, not later */
  assert_true(v->t_s <= s.peak_tau_t_s[s.first_j]);
  char msg[200];
  tsk_violation_describe(&s, TSK_Q_FORCE, s.first_j, msg, sizeof msg);
  char want[64];
  snprintf(want, sizeof want, "tau%d reaches ", s.first_j + 1);
  assert_non_null(strstr(msg, want));
  assert_non_null(strstr(msg, "limit 262 N"));
}

static void stroke_speed_and_margins(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  r.limits.speed_max_mps = 0.2;
  tsk_model m;
  assert_int_equal(tsk_model_init(&m, &r, NULL), TSK_OK);
  /* 15 mm at 1 Hz in y: beyond the 12.45 mm stroke, slow enough for force */
  const tsk_harmonic hy = {15e-3, 1.0, 0.0};
  tsk_profile pr = {.duration_s = 1.0};
  pr.axis[TSK_AXIS_Y] = (tsk_axis){0.0, &hy, 1};
  tsk_summary s;
  predict(&m, &pr, 1000.0, &s);
  int stroke = 0;
  for (int j = 0; j < 3; j++) stroke += s.viol[TSK_Q_STROKE][j].present;
  assert_true(stroke >= 1);
  for (int j = 0; j < 3; j++) assert_false(s.viol[TSK_Q_FORCE][j].present);
  char msg[200];
  for (int j = 0; j < 3; j++)
    if (s.viol[TSK_Q_STROKE][j].present) {
      tsk_violation_describe(&s, TSK_Q_STROKE, j, msg, sizeof msg);
      assert_non_null(strstr(msg, "mm at t = "));
    }
  /* paper-1 is faster than 0.2 m/s on some actuator */
  paper_profile pp;
  paper_profile_make(&pp, 1, 0.6, 0.0);
  predict(&m, &pp.profile, 1000.0, &s);
  int speed = 0;
  for (int j = 0; j < 3; j++) speed += s.viol[TSK_Q_SPEED][j].present;
  assert_true(speed >= 1);
  /* tight singularity margins flag the same profile */
  r = tsk_robot_default();
  r.limits.cos_phi_a_min = 0.84; /* reference 0.850, paper-1 dips to ~0.8 */
  assert_int_equal(tsk_model_init(&m, &r, NULL), TSK_OK);
  predict(&m, &pp.profile, 1000.0, &s);
  int cosv = 0;
  for (int j = 0; j < 3; j++) cosv += s.viol[TSK_Q_COS_PHI_A][j].present;
  assert_true(cosv >= 1);
  r = tsk_robot_default();
  r.limits.cond_h_max = 3.07;
  assert_int_equal(tsk_model_init(&m, &r, NULL), TSK_OK);
  predict(&m, &pp.profile, 1000.0, &s);
  assert_true(s.viol[TSK_Q_COND_H][0].present);
  tsk_violation_describe(&s, TSK_Q_COND_H, 0, msg, sizeof msg);
  assert_non_null(strstr(msg, "cond_h reaches"));
}

static void workspace_error_names_the_time(void **state) {
  (void)state;
  tsk_robot r = tsk_robot_default();
  tsk_model m;
  assert_int_equal(tsk_model_init(&m, &r, NULL), TSK_OK);
  /* 0.12 m in y leaves the workspace near t = 0.25 s */
  const tsk_harmonic hy = {0.12, 1.0, 0.0};
  tsk_profile pr = {.duration_s = 1.0};
  pr.axis[TSK_AXIS_Y] = (tsk_axis){0.0, &hy, 1};
  tsk_sample buf[1000];
  tsk_summary s;
  tsk_summary_init(&s);
  tsk_diag d = {{0}};
  assert_int_equal(tsk_predict_block(&m, &pr, 1000.0, 0, 1000, buf, &s, &d), TSK_EWORKSPACE);
  assert_non_null(strstr(d.msg, "t = "));
  assert_non_null(strstr(d.msg, "limb"));
  assert_true(s.n_samples > 10 && s.n_samples < 500);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(paper1_stays_within_limits),
      cmocka_unit_test(force_violation_is_found_and_described),
      cmocka_unit_test(stroke_speed_and_margins),
      cmocka_unit_test(workspace_error_names_the_time),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
