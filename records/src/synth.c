/* Kanai-Tajimi filtered white noise with an envelope. */
#include "internal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <string.h>

static int tsr__synth_check(const tsr_synth_opts *o, tsk_diag *diag) {
  if (!isfinite(o->dt_s) || !(o->dt_s > 0.0))
    return tsk_diag_fail(diag, TSR_EINVAL, "synth: dt_s must be finite and > 0, got %g", o->dt_s);
  if (!isfinite(o->duration_s) || !(o->duration_s >= o->dt_s))
    return tsk_diag_fail(diag, TSR_EINVAL, "synth: duration_s must be finite and >= dt_s, got %g",
                     o->duration_s);
  if (!(o->omega_g_radps > 0.0) || !(o->omega_g_radps * o->dt_s < 0.5 * TSR__PI))
    return tsk_diag_fail(diag, TSR_EINVAL,
                     "synth: omega_g_radps must be > 0 and below half Nyquist (%g), got %g",
                     0.5 * TSR__PI / o->dt_s, o->omega_g_radps);
  if (!(o->zeta_g > 0.0 && o->zeta_g <= 10.0))
    return tsk_diag_fail(diag, TSR_EINVAL, "synth: zeta_g must be in (0, 10], got %g", o->zeta_g);
  if (!isfinite(o->pga_mps2) || o->pga_mps2 < 0.0 ||
      (o->pga_mps2 == 0.0 && !(o->s0_m2ps3 > 0.0 && isfinite(o->s0_m2ps3))))
    return tsk_diag_fail(diag, TSR_EINVAL,
                     "synth: need pga_mps2 > 0, or pga_mps2 = 0 and finite s0_m2ps3 > 0");
  if (o->envelope < TSR_ENV_SARAGONI_HART || o->envelope > TSR_ENV_NONE)
    return tsk_diag_fail(diag, TSR_EINVAL, "synth: unknown envelope %d", (int)o->envelope);
  if (!(o->eta > 0.0 && o->eta < 1.0) || !(o->eps > 0.0 && o->eps < 1.0))
    return tsk_diag_fail(diag, TSR_EINVAL, "synth: eps and eta must be in (0, 1), got %g, %g", o->eps,
                     o->eta);
  if (!(o->rise_frac > 0.0 && o->rise_frac < o->strong_frac && o->strong_frac < 1.0))
    return tsk_diag_fail(diag, TSR_EINVAL, "synth: need 0 < rise_frac < strong_frac < 1, got %g, %g",
                     o->rise_frac, o->strong_frac);
  if (!(round(o->duration_s / o->dt_s) < (double)TSR_MAX_SAMPLES))
    return tsk_diag_fail(diag, TSR_ERANGE, "synth: %g s at %g s exceeds %u samples", o->duration_s,
                     o->dt_s, TSR_MAX_SAMPLES);
  return TSR_OK;
}

/* The exact step of x'' + 2 zeta w x' + w^2 x = -u with u held over dt:
 * [x v]' <- phi [x v]' + gam u, from exp([[A, B], [0, 0]] dt). */
static int tsr__kt_step(const tsr_synth_opts *o, double phi[2][2], double gam[2]) {
  const double w = o->omega_g_radps, z = o->zeta_g, dt = o->dt_s;
  double m[9] = {0.0, dt, 0.0, -w * w * dt, -2.0 * z * w * dt, -dt, 0.0, 0.0, 0.0}, e[9];
  gsl_matrix_view mv = gsl_matrix_view_array(m, 3, 3), ev = gsl_matrix_view_array(e, 3, 3);
  if (gsl_linalg_exponential_ss(&mv.matrix, &ev.matrix, GSL_PREC_DOUBLE) != GSL_SUCCESS)
    return TSR_EINVAL;
  phi[0][0] = e[0], phi[0][1] = e[1], gam[0] = e[2];
  phi[1][0] = e[3], phi[1][1] = e[4], gam[1] = e[5];
  return TSR_OK;
}

/* Fills a[0..n-1] with the stationary KT acceleration times the envelope. */
static void tsr__kt_run(const tsr_synth_opts *o, const double phi[2][2], const double gam[2],
                        gsl_rng *rng, double *a, size_t n) {
  const double w = o->omega_g_radps, z = o->zeta_g;
  const double sigma = sqrt(2.0 * TSR__PI * (o->pga_mps2 > 0.0 ? 1.0 : o->s0_m2ps3) / o->dt_s);
  const size_t burn = (size_t)ceil(10.0 / (z * w * o->dt_s));
  double x = 0.0, v = 0.0;
  for (size_t k = 0; k < burn + n; k++) {
    if (k >= burn) {
      const double t_s = (double)(k - burn) * o->dt_s;
      a[k - burn] = -(2.0 * z * w * v + w * w * x) * tsr_envelope_value(o, t_s);
    }
    const double u = gsl_ran_gaussian(rng, sigma);
    const double x1 = phi[0][0] * x + phi[0][1] * v + gam[0] * u;
    v = phi[1][0] * x + phi[1][1] * v + gam[1] * u;
    x = x1;
  }
}

int tsr_synth_kanai_tajimi(const tsr_synth_opts *opts, int axis, tsr_record **out, tsk_diag *diag) {
  if (!out) return tsk_diag_fail(diag, TSR_EINVAL, "synth: NULL output");
  *out = NULL;
  const tsr_synth_opts o = opts ? *opts : tsr_synth_defaults();
  if (!tsr__axis_ok(axis)) return tsk_diag_fail(diag, TSR_EINVAL, "synth: axis %d", axis);
  int err = tsr__synth_check(&o, diag);
  if (err) return err;
  double phi[2][2], gam[2];
  if (tsr__kt_step(&o, phi, gam) != TSR_OK)
    return tsk_diag_fail(diag, TSR_EINVAL, "synth: matrix exponential failed");
  const size_t n = (size_t)round(o.duration_s / o.dt_s) + 1;
  tsr_record *rec = NULL;
  err = tsr_record_create(n, o.dt_s, TSR_ACCELERATION, 1u << axis, &rec, diag);
  if (err) return err;
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  if (!rng) {
    tsr_record_free(rec);
    return tsk_diag_fail(diag, TSR_ENOMEM, "synth: out of memory");
  }
  gsl_rng_set(rng, (unsigned long)o.seed);
  tsr__kt_run(&o, phi, gam, rng, rec->chan[axis], n);
  gsl_rng_free(rng);
  const double peak = tsr_record_peak(rec, axis);
  if (o.pga_mps2 > 0.0 && peak > 0.0) tsr_record_scale(rec, o.pga_mps2 / peak, NULL);
  static const char *const env[] = {"saragoni-hart", "jennings", "none"};
  snprintf(rec->name, sizeof rec->name, "kanai-tajimi wg=%g zg=%g seed=%llu", o.omega_g_radps,
           o.zeta_g, (unsigned long long)o.seed);
  snprintf(rec->source, sizeof rec->source,
           "synth kanai-tajimi omega_g=%g rad/s zeta_g=%g pga=%g m/s2 s0=%g m2/s3 duration=%g s "
           "dt=%g s seed=%llu envelope=%s eps=%g eta=%g rise=%g strong=%g",
           o.omega_g_radps, o.zeta_g, o.pga_mps2, o.s0_m2ps3, o.duration_s, o.dt_s,
           (unsigned long long)o.seed, env[o.envelope], o.eps, o.eta, o.rise_frac, o.strong_frac);
  *out = rec;
  return TSR_OK;
}
