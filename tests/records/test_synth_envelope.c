/* The envelopes' shapes, and that a synthetic record follows its envelope:
 * the ensemble RMS over 100 seeds against sigma x e(t). */
#include <math.h>

#include "rec_test.h"

static void saragoni_hart_shape(void **state) {
  (void)state;
  tsr_synth_opts o = tsr_synth_defaults(); /* duration 20, eps 0.2, eta 0.05 */
  assert_true(tsr_envelope_value(&o, 0.0) == 0.0);
  assert_near(tsr_envelope_value(&o, 4.0), 1.0, 1e-12);   /* peak at eps T */
  assert_near(tsr_envelope_value(&o, 20.0), 0.05, 1e-12); /* eta at T */
  double prev = 0.0;
  for (int i = 1; i < 40; i++) { /* rises to the peak ... */
    const double e = tsr_envelope_value(&o, 0.1 * i);
    assert_true(e > prev && e < 1.0);
    prev = e;
  }
  prev = 1.0;
  for (int i = 41; i <= 200; i++) { /* ... and decays after it */
    const double e = tsr_envelope_value(&o, 0.1 * i);
    assert_true(e < prev);
    prev = e;
  }
}

static void jennings_shape(void **state) {
  (void)state;
  tsr_synth_opts o = tsr_synth_defaults();
  o.envelope = TSR_ENV_JENNINGS; /* t1 = 2 s, t2 = 8 s */
  assert_near(tsr_envelope_value(&o, 1.0), 0.25, 1e-15);
  assert_near(tsr_envelope_value(&o, 2.0), 1.0, 1e-15);
  assert_near(tsr_envelope_value(&o, 5.0), 1.0, 0.0);
  assert_near(tsr_envelope_value(&o, 8.0), 1.0, 1e-15);
  assert_near(tsr_envelope_value(&o, 14.0), sqrt(0.05), 1e-12); /* half way in log */
  assert_near(tsr_envelope_value(&o, 20.0), 0.05, 1e-12);
  o.envelope = TSR_ENV_NONE;
  assert_true(tsr_envelope_value(&o, 0.0) == 1.0 && tsr_envelope_value(&o, 13.0) == 1.0);
}

/* Ensemble mean square in 2 s windows over 100 seeds (intensity mode, so no
 * per-record normalisation) against sigma^2 times the window mean of e^2,
 * sigma^2 the stationary Kanai-Tajimi variance. */
static void records_follow_envelope(void **state) {
  (void)state;
  enum { SEEDS = 100, WIN = 10 };
  tsr_synth_opts o = tsr_synth_defaults();
  o.pga_mps2 = 0.0;
  o.dt_s = 0.01;
  const double sigma2 =
      RT_PI * o.s0_m2ps3 * o.omega_g_radps * (1 + 4 * o.zeta_g * o.zeta_g) / (2 * o.zeta_g);
  double ms[WIN] = {0}, e2[WIN] = {0};
  size_t count[WIN] = {0};
  for (uint64_t seed = 1; seed <= SEEDS; seed++) {
    o.seed = seed;
    tsr_record *rec = NULL;
    assert_int_equal(tsr_synth_kanai_tajimi(&o, TSK_AXIS_X, &rec, NULL), TSR_OK);
    for (size_t k = 0; k + 1 < rec->n; k++) {
      const double t = (double)k * rec->dt_s, e = tsr_envelope_value(&o, t);
      const int w = (int)(t / 2.0);
      ms[w] += rec->chan[TSK_AXIS_X][k] * rec->chan[TSK_AXIS_X][k];
      e2[w] += sigma2 * e * e;
      count[w]++;
    }
    tsr_record_free(rec);
  }
  for (int w = 0; w < WIN; w++) {
    const double ratio = ms[w] / e2[w];
    print_message("window %2d-%2d s: mean square / (sigma e)^2 = %.3f (tolerance 0.12)\n", 2 * w,
                  2 * w + 2, ratio);
    assert_near(ratio, 1.0, 0.12);
  }
  /* the shape itself: strong around eps T = 4 s, weak at the start and end */
  assert_true(ms[2] > 3.0 * ms[0] && ms[2] > 20.0 * ms[WIN - 1]);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(saragoni_hart_shape),
      cmocka_unit_test(jennings_shape),
      cmocka_unit_test(records_follow_envelope),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
