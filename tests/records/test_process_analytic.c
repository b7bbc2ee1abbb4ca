/* Processing against analytic answers: a Gaussian-windowed sine burst
 * d(t) = A exp(-(u/s)^2) sin(w u), u = t - tc, has zero net velocity and
 * displacement; processing its exact acceleration d'' must give d back. */
#include <math.h>

#include "rec_test.h"

typedef struct burst {
  double amp_m, f_hz, sigma_s, tc_s;
} burst;

static double burst_disp(const burst *b, double t) {
  const double u = t - b->tc_s, g = exp(-u * u / (b->sigma_s * b->sigma_s));
  return b->amp_m * g * sin(2.0 * RT_PI * b->f_hz * u);
}

static double burst_acc(const burst *b, double t) {
  const double u = t - b->tc_s, s2 = b->sigma_s * b->sigma_s, w = 2.0 * RT_PI * b->f_hz;
  const double g = exp(-u * u / s2), g1 = -2.0 * u / s2 * g;
  const double g2 = (4.0 * u * u / (s2 * s2) - 2.0 / s2) * g;
  return b->amp_m * (g2 * sin(w * u) + 2.0 * g1 * w * cos(w * u) - g * w * w * sin(w * u));
}

/* The acceleration of b plus c0 + c1 t + low * sin(2 pi f_low t), processed
 * with `opts`; returns max |d - gain * d_exact| / max |d_exact| over the
 * record less `edge_s` at each end. */
static double process_error(const burst *b, double duration_s, double dt_s, double c0, double c1,
                            double low_mps2, double f_low_hz, const tsr_process_opts *opts,
                            double gain, double edge_s) {
  const size_t n = (size_t)lround(duration_s / dt_s) + 1;
  tsr_record *acc = NULL, *disp = NULL;
  assert_int_equal(tsr_record_create(n, dt_s, TSR_ACCELERATION, 1u << TSK_AXIS_X, &acc, NULL),
                   TSR_OK);
  for (size_t k = 0; k < n; k++) {
    const double t = (double)k * dt_s;
    acc->chan[TSK_AXIS_X][k] =
        burst_acc(b, t) + c0 + c1 * t + low_mps2 * sin(2.0 * RT_PI * f_low_hz * t);
  }
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_process(acc, opts, &disp, &diag), TSR_OK);
  assert_int_equal(disp->kind, TSR_DISPLACEMENT);
  assert_int_equal(disp->n, n);
  const double *d = disp->chan[TSK_AXIS_X];
  assert_true(d[0] == 0.0 && d[n - 1] == 0.0); /* the rest taper */
  double err = 0.0, peak = 0.0;
  for (size_t k = 0; k < n; k++) {
    const double t = (double)k * dt_s, exact = burst_disp(b, t);
    if (t >= edge_s && t <= duration_s - edge_s) err = fmax(err, fabs(d[k] - gain * exact));
    peak = fmax(peak, fabs(exact));
  }
  tsr_record_free(disp);
  tsr_record_free(acc);
  return err / peak;
}

/* 1 Hz burst, sigma 2 s, in 30 s at 100 Hz: far above the 0.1 Hz corner. */
static const burst b1 = {.amp_m = 0.05, .f_hz = 1.0, .sigma_s = 2.0, .tc_s = 15.0};

static void burst_recovered(void **state) {
  (void)state;
  const double e = process_error(&b1, 30.0, 0.01, 0.0, 0.0, 0.0, 0.0, NULL, 1.0, 0.0);
  print_message("burst: max error %.3g of peak displacement (tolerance 1e-6)\n", e);
  assert_true(e < 1e-6);
}

/* A baseline offset and trend (0.02 m/s^2 + 0.001 m/s^3 t), which alone would
 * drift by metres, is removed by the mean and trend removal. */
static void baseline_removed(void **state) {
  (void)state;
  const double e = process_error(&b1, 30.0, 0.01, 0.02, 0.001, 0.0, 0.0, NULL, 1.0, 0.0);
  print_message("burst + baseline: max error %.3g of peak (tolerance 1e-6)\n", e);
  assert_true(e < 1e-6);
}

/* A 0.02 Hz component (5x below the corner, 0.01 m/s^2: 0.63 m of
 * displacement; 5 whole cycles in 250 s) is filtered out: the filter passes
 * (0.02/0.1)^8 = 2.6e-6 of it. The linear-trend removal leaves a ramp whose
 * ends excite the filter: transients near the record's ends. */
static void long_period_filtered(void **state) {
  (void)state;
  const burst b = {.amp_m = 0.05, .f_hz = 1.0, .sigma_s = 2.0, .tc_s = 125.0};
  const double e = process_error(&b, 250.0, 0.01, 0.0, 0.0, 0.01, 0.02, NULL, 1.0, 25.0);
  const double e_ends = process_error(&b, 250.0, 0.01, 0.0, 0.0, 0.01, 0.02, NULL, 1.0, 0.0);
  print_message(
      "burst + 0.02 Hz: max error %.3g of peak in [25, 225] s (tolerance 1e-3), "
      "%.3g with the ends (baseline-removal transients, tolerance 3e-2)\n",
      e, e_ends);
  assert_true(e < 1e-3);
  assert_true(e_ends < 3e-2);
}

/* Gain and phase of the processing for a steady sine of acceleration at f_hz
 * (200 cycles): least-squares amplitude of the displacement against the
 * exact -a / omega^2 over the middle third. */
static void sine_response(double f_hz, const tsr_process_opts *opts, double *gain,
                          double *phase_rad) {
  const double dt_s = 0.02, duration_s = 200.0 / f_hz, w = 2.0 * RT_PI * f_hz;
  const size_t n = (size_t)lround(duration_s / dt_s) + 1;
  tsr_record *acc = NULL, *disp = NULL;
  assert_int_equal(tsr_record_create(n, dt_s, TSR_ACCELERATION, 1u << TSK_AXIS_Y, &acc, NULL),
                   TSR_OK);
  for (size_t k = 0; k < n; k++) acc->chan[TSK_AXIS_Y][k] = -w * w * sin(w * (double)k * dt_s);
  assert_int_equal(tsr_process(acc, opts, &disp, NULL), TSR_OK);
  double ss = 0.0, sc = 0.0, s2 = 0.0, c2 = 0.0;
  for (size_t k = n / 3; k < 2 * n / 3; k++) {
    const double t = (double)k * dt_s, d = disp->chan[TSK_AXIS_Y][k];
    ss += d * sin(w * t), sc += d * cos(w * t);
    s2 += sin(w * t) * sin(w * t), c2 += cos(w * t) * cos(w * t);
  }
  const double a_sin = ss / s2, a_cos = sc / c2; /* exact: 1 x sin */
  *gain = hypot(a_sin, a_cos);
  *phase_rad = atan2(a_cos, a_sin);
  tsr_record_free(disp);
  tsr_record_free(acc);
}

/* Zero phase, and the forward-backward Butterworth gain 1 / (1 + (fc/f)^8):
 * 0.5 at the corner, 0.99611 an octave above, 0.00389 an octave below. */
static void corner_gain_and_zero_phase(void **state) {
  (void)state;
  const double f_hz[3] = {0.1, 0.2, 0.05};
  for (int i = 0; i < 3; i++) {
    double gain, phase;
    sine_response(f_hz[i], NULL, &gain, &phase);
    const double expect = 1.0 / (1.0 + pow(0.1 / f_hz[i], 8.0));
    print_message("%.2f Hz: gain %.5f (expected %.5f +- 5e-4), phase %.2g rad (+- 0.01)\n", f_hz[i],
                  gain, expect, phase);
    assert_near(gain, expect, 5e-4);
    if (expect > 0.1) assert_near(phase, 0.0, 0.01);
  }
  tsr_process_opts o = tsr_process_defaults();
  o.corner_hz = 0.05;
  o.order = 2;
  double gain, phase;
  sine_response(0.05, &o, &gain, &phase);
  assert_near(gain, 0.5, 5e-4);
}

static void bad_options(void **state) {
  (void)state;
  tsr_record *acc = NULL, *disp = (tsr_record *)&acc;
  assert_int_equal(tsr_record_create(100, 0.01, TSR_ACCELERATION, 1u << TSK_AXIS_X, &acc, NULL),
                   TSR_OK);
  tsk_diag diag = {{0}};
  tsr_process_opts o = tsr_process_defaults();
  o.corner_hz = 30.0; /* above Nyquist / 2 = 25 Hz */
  assert_int_equal(tsr_process(acc, &o, &disp, &diag), TSR_EINVAL);
  assert_null(disp);
  assert_contains(diag.msg, "corner_hz");
  o = tsr_process_defaults();
  o.order = 0;
  assert_int_equal(tsr_process(acc, &o, &disp, &diag), TSR_EINVAL);
  o = tsr_process_defaults();
  o.pad_s = NAN;
  assert_int_equal(tsr_process(acc, &o, &disp, &diag), TSR_EINVAL);
  acc->kind = TSR_DISPLACEMENT;
  assert_int_equal(tsr_process(acc, NULL, &disp, &diag), TSR_EINVAL);
  assert_contains(diag.msg, "not an acceleration record");
  tsr_record_free(acc);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(burst_recovered),      cmocka_unit_test(baseline_removed),
      cmocka_unit_test(long_period_filtered), cmocka_unit_test(corner_gain_and_zero_phase),
      cmocka_unit_test(bad_options),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
