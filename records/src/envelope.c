/* Envelopes of synthetic records: Saragoni-Hart and Jennings. */
#include "internal.h"

#include <math.h>

tsr_synth_opts tsr_synth_defaults(void) {
  return (tsr_synth_opts){.omega_g_radps = 15.6,
                          .zeta_g = 0.6,
                          .pga_mps2 = 3.0,
                          .s0_m2ps3 = 0.01,
                          .duration_s = 20.0,
                          .dt_s = 0.005,
                          .seed = 1,
                          .envelope = TSR_ENV_SARAGONI_HART,
                          .eps = 0.2,
                          .eta = 0.05,
                          .rise_frac = 0.1,
                          .strong_frac = 0.4};
}

/* Boore (2003), eq. 40: w = a (t/t_eta)^b exp(-c t/t_eta), t_eta = duration,
 * peak 1 at t = eps t_eta and eta at t = t_eta. */
static double tsr__saragoni_hart(double eps, double eta, double s) {
  const double b = -eps * log(eta) / (1.0 + eps * (log(eps) - 1.0));
  const double c = b / eps;
  return exp(b * (1.0 - log(eps)) + b * log(s) - c * s); /* a s^b e^{-cs}, a = (e/eps)^b */
}

/* Jennings, Housner and Tsai (1968): quadratic rise to t1, flat to t2, then
 * exponential decay down to eta at the end. */
static double tsr__jennings(const tsr_synth_opts *o, double t_s) {
  const double t1 = o->rise_frac * o->duration_s, t2 = o->strong_frac * o->duration_s;
  if (t_s < t1) return (t_s / t1) * (t_s / t1);
  if (t_s <= t2) return 1.0;
  const double c = -log(o->eta) / (o->duration_s - t2);
  return exp(-c * (t_s - t2));
}

double tsr_envelope_value(const tsr_synth_opts *o, double t_s) {
  if (o->envelope == TSR_ENV_NONE) return 1.0;
  if (!(t_s > 0.0)) return 0.0;
  if (o->envelope == TSR_ENV_JENNINGS) return tsr__jennings(o, t_s);
  return tsr__saragoni_hart(o->eps, o->eta, t_s / o->duration_s);
}
