/* The Kanai-Tajimi record has the Kanai-Tajimi spectrum: its Welch PSD (GSL
 * FFT) peaks where S(w) = S0 (wg^4 + 4 z^2 wg^2 w^2) / ((wg^2 - w^2)^2 +
 * 4 z^2 wg^2 w^2) does, near wg, and its variance is the exact
 * pi S0 wg (1 + 4 z^2) / (2 z) (which checks the discretisation). */
#include <gsl/gsl_fft_real.h>
#include <math.h>

#include "rec_test.h"

static tsr_record *stationary(double omega_g, double zeta_g, double duration_s, uint64_t seed) {
  tsr_synth_opts o = tsr_synth_defaults();
  o.omega_g_radps = omega_g;
  o.zeta_g = zeta_g;
  o.envelope = TSR_ENV_NONE;
  o.pga_mps2 = 0.0;
  o.s0_m2ps3 = 0.01;
  o.duration_s = duration_s;
  o.seed = seed;
  tsr_record *rec = NULL;
  assert_int_equal(tsr_synth_kanai_tajimi(&o, TSK_AXIS_X, &rec, NULL), TSR_OK);
  return rec;
}

/* Welch average of Hann-windowed periodograms of 4096 points; returns the
 * frequency (Hz) of the largest of the 5-bin smoothed PSD. */
static double welch_peak_hz(const tsr_record *rec) {
  enum { SEG = 4096 };
  static double psd[SEG / 2 + 1], seg[SEG];
  memset(psd, 0, sizeof psd);
  const double *a = rec->chan[TSK_AXIS_X];
  for (size_t s0 = 0; s0 + SEG <= rec->n; s0 += SEG / 2) {
    for (int k = 0; k < SEG; k++) seg[k] = a[s0 + k] * (0.5 - 0.5 * cos(2 * RT_PI * k / SEG));
    assert_int_equal(gsl_fft_real_radix2_transform(seg, 1, SEG), 0);
    psd[0] += seg[0] * seg[0];
    for (int k = 1; k < SEG / 2; k++) psd[k] += seg[k] * seg[k] + seg[SEG - k] * seg[SEG - k];
  }
  const double df = 1.0 / (SEG * rec->dt_s);
  double best = 0.0, best_f = 0.0;
  for (int k = 3; k < SEG / 2 - 3; k++) {
    double s = 0.0;
    for (int j = -2; j <= 2; j++) s += psd[k + j];
    if (s > best) best = s, best_f = k * df;
  }
  return best_f;
}

static double kt_peak_radps(double wg, double z) {
  return wg * sqrt(sqrt(1.0 + 8.0 * z * z) - 1.0) / (2.0 * z);
}

static void spectrum_peaks_near_omega_g(void **state) {
  (void)state;
  const double wg[2] = {15.6, 31.4}, z = 0.2;
  for (int i = 0; i < 2; i++) {
    tsr_record *rec = stationary(wg[i], z, 600.0, 11 + (uint64_t)i);
    const double f_peak = welch_peak_hz(rec), w_peak = 2 * RT_PI * f_peak;
    const double w_expect = kt_peak_radps(wg[i], z);
    print_message(
        "omega_g %.1f: PSD peak at %.2f rad/s, Kanai-Tajimi peak %.2f (tolerance "
        "8%%), %.1f%% from omega_g\n",
        wg[i], w_peak, w_expect, 100.0 * fabs(w_peak - wg[i]) / wg[i]);
    assert_true(fabs(w_peak - w_expect) < 0.08 * w_expect);
    tsr_record_free(rec);
  }
}

static void variance_is_exact(void **state) {
  (void)state;
  const double wg = 15.6, z = 0.6, s0 = 0.01;
  tsr_record *rec = stationary(wg, z, 2000.0, 5);
  double sum2 = 0.0;
  for (size_t k = 0; k < rec->n; k++) sum2 += rec->chan[TSK_AXIS_X][k] * rec->chan[TSK_AXIS_X][k];
  const double var = sum2 / (double)rec->n, expect = RT_PI * s0 * wg * (1 + 4 * z * z) / (2 * z);
  print_message("variance %.4f m^2/s^4, exact %.4f (tolerance 6%%): %+.2f%%\n", var, expect,
                100.0 * (var / expect - 1.0));
  assert_near(var / expect, 1.0, 0.06);
  tsr_record_free(rec);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(spectrum_peaks_near_omega_g),
      cmocka_unit_test(variance_is_exact),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
