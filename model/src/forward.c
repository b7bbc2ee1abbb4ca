/* Forward displacement (pose from measured rho) and forward dynamics (motion
 * from actuator forces: the role ADAMS plays in the paper). */
#include "internal.h"

#include <math.h>

#define TSK__FD_MAX_ITER 50
#define TSK__FD_MAX_HALVINGS 40
#define TSK__FD_TOL_M 1e-13

static double tsk__max_abs3(const double v[3]) {
  double a = fabs(v[0]);
  if (fabs(v[1]) > a) a = fabs(v[1]);
  if (fabs(v[2]) > a) a = fabs(v[2]);
  return a;
}

int tsk_forward_displacement(const tsk_model *m, const double rho_m[3], const double p_guess[3],
                             tsk_posture *out, tsk_diag *diag) {
  if (!isfinite(rho_m[0]) || !isfinite(rho_m[1]) || !isfinite(rho_m[2]))
    return tsk_diag_fail(diag, TSK_EINVAL, "rho: not finite (%g, %g, %g m)", rho_m[0], rho_m[1],
                     rho_m[2]);
  double p[3] = {0, 0, 0};
  if (p_guess)
    for (int i = 0; i < 3; i++) p[i] = p_guess[i];
  tsk_diag why;
  int err = tsk_posture_solve(m, p, out, &why);
  if (err) return tsk_diag_fail(diag, err, "forward displacement: starting pose: %s", why.msg);

  double res[3];
  for (int i = 0; i < 3; i++) res[i] = out->rho_m[i] - rho_m[i];
  for (int iter = 0; iter < TSK__FD_MAX_ITER; iter++) {
    double norm = tsk__max_abs3(res);
    if (norm <= TSK__FD_TOL_M) return TSK_OK;
    /* Newton on rho(p) = rho_m: d rho / dp = D^-1 H, so dp = -H^-1 D res.
     * Halve the step until it lands in the workspace and reduces the
     * residual; if no step does, the limbs cannot close on these rho. */
    double dp[3];
    tsk_platform_rates(out, res, dp);
    double step = 1.0;
    int h;
    for (h = 0; h < TSK__FD_MAX_HALVINGS; h++, step *= 0.5) {
      double trial[3] = {p[0] - step * dp[0], p[1] - step * dp[1], p[2] - step * dp[2]};
      tsk_posture cand;
      if (tsk_posture_solve(m, trial, &cand, NULL) != TSK_OK) continue;
      double r2[3];
      for (int i = 0; i < 3; i++) r2[i] = cand.rho_m[i] - rho_m[i];
      if (tsk__max_abs3(r2) < norm) {
        for (int i = 0; i < 3; i++) {
          p[i] = trial[i];
          res[i] = r2[i];
        }
        *out = cand;
        break;
      }
    }
    if (h == TSK__FD_MAX_HALVINGS)
      return tsk_diag_fail(diag, TSK_ENOASSEMBLY,
                       "forward displacement: no pose gives rho = (%.6g, %.6g, %.6g) m (stuck "
                       "%.3g m away at theta %.6g rad, x %.6g m, y %.6g m)",
                       rho_m[0], rho_m[1], rho_m[2], norm, p[0], p[1], p[2]);
  }
  if (tsk__max_abs3(res) <= TSK__FD_TOL_M) return TSK_OK;
  return tsk_diag_fail(diag, TSK_ENOCONVERGE,
                   "forward displacement: no convergence in %d iterations (residual %.3g m)",
                   TSK__FD_MAX_ITER, tsk__max_abs3(res));
}

/* d/dt [p, pdot] under actuator forces tau: udot = I^-1 (tau - C u - tau_passive),
 * then pddot = H^-1 (D udot - b). */
static int tsk__fd_deriv(const tsk_model *m, const double p[3], const double pd[3],
                         const double tau[3], double dp[3], double dpd[3], tsk_diag *diag) {
  tsk_posture pos;
  int err = tsk_posture_solve(m, p, &pos, diag);
  if (err) return err;
  tsk_rates rt;
  tsk_rates_solve(m, &pos, pd, &rt);
  double I[3][3], C[3][3], tp[3], cu[3], rhs[3], ud[3];
  tsk_inertia_matrix(m, &pos, I);
  tsk_coriolis_matrix(m, &pos, &rt, C);
  tsk_passive_forces(m, &pos, &rt, tp);
  tsk__mulv3(C, rt.u, cu);
  for (int k = 0; k < 3; k++) rhs[k] = tau[k] - cu[k] - tp[k];
  err = tsk__solve_spd3(I, rhs, ud);
  if (err) return tsk_diag_fail(diag, err, "forward dynamics: I(q) is not positive definite");
  double t[3];
  for (int k = 0; k < 3; k++) t[k] = pos.cos_phi_a[k] * ud[k] - rt.bias[k];
  tsk__mulv3(pos.Hinv, t, dpd);
  for (int k = 0; k < 3; k++) dp[k] = pd[k];
  return TSK_OK;
}

int tsk_forward_dynamics_step(const tsk_model *m, tsk_state *s, const double tau0_N[3],
                              const double tau_mid_N[3], const double tau1_N[3], double dt_s,
                              tsk_diag *diag) {
  if (!(dt_s > 0.0) || !isfinite(dt_s))
    return tsk_diag_fail(diag, TSK_EINVAL, "dt_s: must be finite and > 0, got %g", dt_s);
  for (int k = 0; k < 3; k++)
    if (!isfinite(tau0_N[k]) || !isfinite(tau_mid_N[k]) || !isfinite(tau1_N[k]))
      return tsk_diag_fail(diag, TSK_EINVAL, "tau%d: not finite", k + 1);
  for (int k = 0; k < 3; k++)
    if (!isfinite(s->p[k]) || !isfinite(s->pdot[k]))
      return tsk_diag_fail(diag, TSK_EINVAL, "state: not finite (p %g %g %g, pdot %g %g %g)",
                           s->p[0], s->p[1], s->p[2], s->pdot[0], s->pdot[1], s->pdot[2]);
  /* classical RK4 on y = [p, pdot] */
  double k1p[3], k1v[3], k2p[3], k2v[3], k3p[3], k3v[3], k4p[3], k4v[3], p[3], v[3];
  int err = tsk__fd_deriv(m, s->p, s->pdot, tau0_N, k1p, k1v, diag);
  for (int i = 0; i < 3 && !err; i++) {
    p[i] = s->p[i] + 0.5 * dt_s * k1p[i];
    v[i] = s->pdot[i] + 0.5 * dt_s * k1v[i];
  }
  if (!err) err = tsk__fd_deriv(m, p, v, tau_mid_N, k2p, k2v, diag);
  for (int i = 0; i < 3 && !err; i++) {
    p[i] = s->p[i] + 0.5 * dt_s * k2p[i];
    v[i] = s->pdot[i] + 0.5 * dt_s * k2v[i];
  }
  if (!err) err = tsk__fd_deriv(m, p, v, tau_mid_N, k3p, k3v, diag);
  for (int i = 0; i < 3 && !err; i++) {
    p[i] = s->p[i] + dt_s * k3p[i];
    v[i] = s->pdot[i] + dt_s * k3v[i];
  }
  if (!err) err = tsk__fd_deriv(m, p, v, tau1_N, k4p, k4v, diag);
  if (err) return err;
  /* Finite forces and steps can still overflow (tau near DBL_MAX): the
   * state is only replaced by a finite one. */
  tsk_state next;
  for (int i = 0; i < 3; i++) {
    next.p[i] = s->p[i] + dt_s / 6.0 * (k1p[i] + 2.0 * k2p[i] + 2.0 * k3p[i] + k4p[i]);
    next.pdot[i] = s->pdot[i] + dt_s / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
  }
  for (int i = 0; i < 3; i++)
    if (!isfinite(next.p[i]) || !isfinite(next.pdot[i]))
      return tsk_diag_fail(diag, TSK_ERANGE,
                           "forward dynamics: the step overflows (pdot %g %g %g): forces or dt "
                           "too large",
                           next.pdot[0], next.pdot[1], next.pdot[2]);
  *s = next;
  return TSK_OK;
}
