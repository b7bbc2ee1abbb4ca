/* The amplitude fit: the processed El Centro record on the default robot,
 * fitted with a 10% margin, touches its bounding limit (peak / limit =
 * 0.9 within the bisection tolerance) and breaks none; tightening the speed
 * or force limit moves the bound there. */
#include <math.h>

#include "rec_test.h"

typedef rt_played fixture;

static int setup(void **state) {
  static fixture f;
  tsr_record *acc = NULL, *disp = NULL;
  assert_int_equal(tsr_read_at2(ELC_PATH, TSK_AXIS_X, &acc, NULL), TSR_OK);
  assert_int_equal(tsr_process(acc, NULL, &disp, NULL), TSR_OK);
  tsr_record_free(acc);
  rt_play(&f, disp);
  *state = &f;
  return 0;
}

static int teardown(void **state) {
  rt_played_free(*state);
  return 0;
}

/* Predicts the record at `gain` over [0, T] at rate_hz into sum; returns
 * the model's error. */
static int predict(const tsk_model *m, const fixture *f, double gain, double rate_hz,
                   tsk_summary *sum) {
  tsr_evaluator_set_gain(f->ev, gain);
  const tsk_profile pr = {.duration_s = tsr_spline_duration_s(f->spline),
                          .source = tsr_evaluator_source(f->ev)};
  uint64_t n = 0;
  assert_int_equal(tsk_sample_count(rate_hz, pr.duration_s, &n, NULL), TSK_OK);
  n += 1;
  tsk_sample *buf = malloc(4096 * sizeof *buf);
  assert_non_null(buf);
  tsk_summary_init(sum);
  int err = TSK_OK;
  for (uint64_t k0 = 0; k0 < n && !err; k0 += 4096)
    err = tsk_predict_block(m, &pr, rate_hz, k0, n - k0 < 4096 ? (size_t)(n - k0) : 4096, buf, sum,
                            NULL);
  free(buf);
  return err;
}

/* Fits with `opts` on `robot`, expects `bound`, and checks the result: the
 * bounding ratio within [0.9 (1 - 2 tol), 0.9], nothing broken at the gain,
 * and the bound broken at gain x (1 + 2 tol). */
static void fit_and_check(void **state, const tsk_robot *robot, const tsr_fit_opts *opts,
                          tsr_bound bound) {
  fixture *f = *state;
  tsk_model m;
  assert_int_equal(tsk_model_init(&m, robot, NULL), TSK_OK);
  tsr_fit_result res;
  tsk_diag diag = {{0}};
  const int err = tsr_fit(&m, NULL, f->ev, opts, &res, &diag);
  if (err) fail_msg("tsr_fit: %s", diag.msg);
  const double allowed = 1.0 - opts->margin, tol = opts->rel_tol;
  print_message(
      "bound %s (actuator %d): gain %.6g, ratio %.6f (expected %.4f - %.2g .. %.4f), "
      "stroke %.4f speed %.4f force %.4f, %d predictions of %llu samples\n",
      tsr_bound_name(res.bound), res.actuator + 1, res.gain, res.ratio, allowed, 2 * tol * allowed,
      allowed, res.ratio_stroke, res.ratio_speed, res.ratio_force, res.iterations,
      (unsigned long long)res.n_samples);
  assert_int_equal(res.bound, bound);
  assert_true(res.actuator >= 0 && res.actuator <= 2);
  assert_true(res.ratio <= allowed && res.ratio >= allowed * (1.0 - 2.0 * tol));
  assert_true(tsr_evaluator_gain(f->ev) == res.gain);
  assert_int_equal(res.summary.n_violated, 0);
  /* independently: at the gain nothing is broken and every ratio is within the margin */
  tsk_summary sum;
  double r[3];
  assert_int_equal(predict(&m, f, res.gain, opts->rate_hz, &sum), TSK_OK);
  tsr_summary_ratios(&sum, &m.robot.limits, r, NULL);
  assert_int_equal(sum.n_violated, 0);
  for (int q = 0; q < 3; q++) assert_true(r[q] <= allowed);
  assert_near(r[bound - TSR_BOUND_STROKE], res.ratio, 1e-12);
  /* a little more and the bounding quantity passes its allowance */
  assert_int_equal(predict(&m, f, res.gain * (1.0 + 2.0 * tol), opts->rate_hz, &sum), TSK_OK);
  tsr_summary_ratios(&sum, &m.robot.limits, r, NULL);
  assert_true(r[bound - TSR_BOUND_STROKE] > allowed);
  tsr_evaluator_set_gain(f->ev, 1.0);
}

/* The default robot with a speed and force limit when > 0. */
static void fit_with_limits(void **state, double speed_max_mps, double force_peak_N, double margin,
                            double rate_hz, tsr_bound bound) {
  tsk_robot robot = tsk_robot_default();
  if (speed_max_mps > 0.0) robot.limits.speed_max_mps = speed_max_mps;
  if (force_peak_N > 0.0) robot.limits.force_peak_N = force_peak_N;
  tsr_fit_opts o = tsr_fit_defaults();
  o.margin = margin;
  o.rate_hz = rate_hz;
  fit_and_check(state, &robot, &o, bound);
}

/* The default robot (+-12.45 mm, 262 N, no speed limit) at 10 kHz: the
 * stroke bounds an earthquake displacement of ~8 cm. */
static void stroke_bounds(void **state) {
  fit_with_limits(state, 0.0, 0.0, 0.10, 10000.0, TSR_BOUND_STROKE);
}

/* 5 mm/s with a 20% margin; 0.5 N (at 2 kHz to keep the test short). */
static void speed_bounds(void **state) {
  fit_with_limits(state, 0.005, 0.0, 0.20, 2000.0, TSR_BOUND_SPEED);
}

static void force_bounds(void **state) {
  fit_with_limits(state, 0.0, 0.5, 0.10, 2000.0, TSR_BOUND_FORCE);
}

/* With stroke, speed and force out of the way, the geometry bounds it. */
static void geometry_bounds(void **state) {
  fixture *f = *state;
  tsk_robot robot = tsk_robot_default();
  robot.limits.stroke_half_m = 10.0;
  robot.limits.force_peak_N = 1e12;
  tsk_model m;
  assert_int_equal(tsk_model_init(&m, &robot, NULL), TSK_OK);
  tsr_fit_opts o = tsr_fit_defaults();
  o.rate_hz = 1000.0;
  tsr_fit_result res;
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_fit(&m, NULL, f->ev, &o, &res, &diag), TSR_OK);
  print_message("geometry: bound %s at gain %.4g (%d predictions)\n", tsr_bound_name(res.bound),
                res.gain, res.iterations);
  assert_true(res.bound == TSR_BOUND_WORKSPACE || res.bound == TSR_BOUND_SINGULARITY);
  assert_int_equal(res.summary.n_violated, 0);
  tsk_summary sum;
  assert_int_equal(predict(&m, f, res.gain, o.rate_hz, &sum), TSK_OK);
  assert_int_equal(sum.n_violated, 0);
  const int err = predict(&m, f, res.gain * (1.0 + 2.0 * o.rel_tol), o.rate_hz, &sum);
  assert_true(err != TSK_OK || sum.n_violated > 0);
  tsr_evaluator_set_gain(f->ev, 1.0);
}

/* An offset already beyond the stroke: no gain helps. */
static void no_fit(void **state) {
  fixture *f = *state;
  const tsk_robot robot = tsk_robot_default();
  tsk_model m;
  assert_int_equal(tsk_model_init(&m, &robot, NULL), TSK_OK);
  tsk_profile pr = {.duration_s = tsr_spline_duration_s(f->spline)};
  pr.axis[TSK_AXIS_X].offset = 0.02;
  tsr_fit_opts o = tsr_fit_defaults();
  o.rate_hz = 200.0;
  tsr_fit_result res;
  tsk_diag diag = {{0}};
  tsr_evaluator_set_gain(f->ev, 3.0);
  assert_int_equal(tsr_fit(&m, &pr, f->ev, &o, &res, &diag), TSR_ENOFIT);
  assert_int_equal(res.bound, TSR_BOUND_STROKE);
  assert_contains(diag.msg, "stroke");
  assert_true(tsr_evaluator_gain(f->ev) == 3.0); /* left as it was */
  o.margin = 1.0;
  assert_int_equal(tsr_fit(&m, NULL, f->ev, &o, &res, &diag), TSR_EINVAL);
  tsr_evaluator_set_gain(f->ev, 1.0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(stroke_bounds), cmocka_unit_test(speed_bounds),
      cmocka_unit_test(force_bounds),  cmocka_unit_test(geometry_bounds),
      cmocka_unit_test(no_fit),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
