#include "ramp_down.h"

int tsd_ramp_down_block(const tsk_model *model, const tsk_profile *profile, double rate_hz,
                        const tsd_ramp_down *rd, uint64_t k0, size_t count, tsk_sample *out,
                        tsk_summary *summary, tsk_diag *diag) {
  const double T = (double)rd->n_down / rate_hz;
  for (size_t i = 0; i < count; i++) {
    uint64_t k = k0 + i;
    double t = (double)k / rate_hz;
    /* The model's quintic, mirrored half: over [T, 2T] of a 2T-long
     * profile with ramp T it falls from 1 to 0 with w' = w'' = 0 at both
     * ends. */
    double w[3];
    double tau = (double)(k - rd->k_a) / rate_hz;
    if (k >= rd->k_a + rd->n_down) {
      w[0] = w[1] = w[2] = 0;
    } else {
      tsk_ramp_weight(T + tau, T, 2 * T, w);
    }
    tsk_traj_point tp, out_tp;
    tsk_profile_eval(profile, t, &tp);
    /* Product rule on the displacement from the reference posture (p = 0). */
    for (int a = 0; a < 3; a++) {
      out_tp.p[a] = tp.p[a] * w[0];
      out_tp.pdot[a] = tp.pdot[a] * w[0] + tp.p[a] * w[1];
      out_tp.pddot[a] = tp.pddot[a] * w[0] + 2 * tp.pdot[a] * w[1] + tp.p[a] * w[2];
    }
    int rc = tsk_inverse_dynamics(model, &out_tp, &out[i], diag);
    if (rc < 0)
      return rc;
    out[i].t_s = t;
    if (summary)
      tsk_summary_add(summary, &model->robot.limits, &out[i]);
  }
  return TSK_OK;
}
