/* The shared El Centro record, processed with the defaults, starts and ends
 * at rest (displacement, velocity, acceleration of the spline the model
 * plays) and does not drift; its peaks are those of the 1940 record. */
#include <math.h>

#include "rec_test.h"

typedef struct elc_run {
  tsr_record *acc;
  rt_played play;
  tsr_record *disp;  /* play's */
  tsr_evaluator *ev; /* play's */
} elc_run;

static void elc_process(elc_run *r, double corner_hz) {
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_read_at2(ELC_PATH, TSK_AXIS_X, &r->acc, &diag), TSR_OK);
  tsr_process_opts o = tsr_process_defaults();
  o.corner_hz = corner_hz;
  tsr_record *disp = NULL;
  assert_int_equal(tsr_process(r->acc, &o, &disp, &diag), TSR_OK);
  rt_play(&r->play, disp);
  r->disp = disp;
  r->ev = r->play.ev;
}

static void elc_free(elc_run *r) {
  rt_played_free(&r->play);
  tsr_record_free(r->acc);
}

/* Largest |x| of the spline's (pos, vel, acc) over [t0, t1] in 1 ms steps. */
static void spline_peaks(tsr_evaluator *ev, double t0, double t1, double peak[3]) {
  peak[0] = peak[1] = peak[2] = 0.0;
  for (double t = t0; t <= t1; t += 1e-3) {
    double p[3], v[3], a[3];
    tsr_evaluator_eval(ev, t, p, v, a);
    peak[0] = fmax(peak[0], fabs(p[TSK_AXIS_X]));
    peak[1] = fmax(peak[1], fabs(v[TSK_AXIS_X]));
    peak[2] = fmax(peak[2], fabs(a[TSK_AXIS_X]));
  }
}

static void at_rest_at_both_ends(void **state) {
  (void)state;
  elc_run r = {0};
  elc_process(&r, 0.1);
  const double T = tsr_record_duration_s(r.disp);
  double whole[3];
  spline_peaks(r.ev, 0.0, T, whole);
  print_message("El Centro processed: PGD %.4g m, PGV %.4g m/s, PGA %.4g m/s^2\n", whole[0],
                whole[1], whole[2]);
  /* El Centro 1940 N-S: PGA 0.31 g; PGD of order 10 cm with a 0.1 Hz corner */
  assert_true(whole[2] > 0.28 * 9.81 && whole[2] < 0.35 * 9.81);
  assert_true(whole[1] > 0.2 && whole[1] < 0.5);
  assert_true(whole[0] > 0.04 && whole[0] < 0.25);
  const double ends[2] = {0.0, T};
  for (int e = 0; e < 2; e++) {
    double p[3], v[3], a[3];
    tsr_evaluator_eval(r.ev, ends[e], p, v, a);
    print_message(
        "t = %g s: d %.3g m, v %.3g m/s, a %.3g m/s^2 (tolerances 1e-12 m, 1e-9 "
        "m/s, 1e-6 m/s^2)\n",
        ends[e], p[TSK_AXIS_X], v[TSK_AXIS_X], a[TSK_AXIS_X]);
    assert_true(fabs(p[TSK_AXIS_X]) <= 1e-12);
    assert_true(fabs(v[TSK_AXIS_X]) <= 1e-9);
    assert_true(fabs(a[TSK_AXIS_X]) <= 1e-6);
  }
  /* and beyond the ends: held at rest */
  double p[3], v[3], a[3];
  tsr_evaluator_eval(r.ev, -5.0, p, v, a);
  assert_true(p[TSK_AXIS_X] == 0.0 && v[TSK_AXIS_X] == 0.0 && a[TSK_AXIS_X] == 0.0);
  tsr_evaluator_eval(r.ev, T + 5.0, p, v, a);
  assert_true(p[TSK_AXIS_X] == 0.0 && v[TSK_AXIS_X] == 0.0 && a[TSK_AXIS_X] == 0.0);
  elc_free(&r);
}

/* Drift: the least-squares line through the displacement, as its change
 * over the record, and its mean, both against the PGD. The record is not
 * quiet at 40 s (long-period motion goes on), so what must vanish is a
 * trend, not the motion. With a corner 20x lower (0.005 Hz) the same measure
 * is large: the check sees drift when there is some. */
static void drift_of(double corner_hz, double *trend, double *mean) {
  elc_run r = {0};
  elc_process(&r, corner_hz);
  const double *d = r.disp->chan[TSK_AXIS_X], dt = r.disp->dt_s;
  const size_t n = r.disp->n;
  const double tc = 0.5 * (double)(n - 1) * dt;
  double pgd = 0.0, sy = 0.0, sty = 0.0, stt = 0.0;
  for (size_t k = 0; k < n; k++) {
    const double t = (double)k * dt - tc;
    pgd = fmax(pgd, fabs(d[k]));
    sy += d[k], sty += t * d[k], stt += t * t;
  }
  *trend = fabs(sty / stt * (double)(n - 1) * dt) / pgd;
  *mean = fabs(sy / (double)n) / pgd;
  elc_free(&r);
}

static void no_drift(void **state) {
  (void)state;
  double trend, mean, trend_low, mean_low;
  drift_of(0.1, &trend, &mean);
  drift_of(0.005, &trend_low, &mean_low);
  print_message(
      "trend over the record / PGD: %.3g (tolerance 0.05), mean / PGD %.3g (0.05); "
      "at 0.005 Hz: %.3g, %.3g\n",
      trend, mean, trend_low, mean_low);
  assert_true(trend < 0.05);
  assert_true(mean < 0.05);
  assert_true(trend_low > 0.3);
}

/* The acceleration the table plays equals the filtered record away from the
 * ends: the spline's acceleration at the knots against the input, where the
 * high-pass changes little at 1 Hz and above. Checked as the ratio of PGAs. */
static void pga_preserved(void **state) {
  (void)state;
  elc_run r = {0};
  elc_process(&r, 0.1);
  const double pga_in = tsr_record_peak(r.acc, TSK_AXIS_X);
  double whole[3];
  spline_peaks(r.ev, 0.0, tsr_record_duration_s(r.disp), whole);
  print_message("PGA played / recorded = %.4f (tolerance +- 0.03)\n", whole[2] / pga_in);
  assert_near(whole[2] / pga_in, 1.0, 0.03);
  elc_free(&r);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(at_rest_at_both_ends),
      cmocka_unit_test(no_drift),
      cmocka_unit_test(pga_preserved),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
