/* Dynamics by the natural orthogonal complement:
 *   tau = I(q) udot + C(q, u) u + tau_passive,  I = sum T_i^T M_i T_i,
 *   C = sum T_i^T M_i Tdot_i                     (paper eq. 20-23)
 * and the same forces by projecting each body's Newton-Euler wrench,
 *   tau = sum T_i^T (M_i tdot_i - w_gravity_i) + c u,
 * which the per-sample path evaluates without forming any T_i. */
#include "internal.h"

void tsk_inertia_matrix(const tsk_model *m, const tsk_posture *pos, double I[3][3]) {
  double T[TSK_NBODIES][3][3];
  tsk_twist_shaping(m, pos, T);
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) I[a][b] = 0.0;
  for (int i = 0; i < TSK_NBODIES; i++) {
    double md[3];
    tsk__body_dyad(&m->robot, i, md);
    tsk__add_at_m_b(T[i], md, T[i], I);
  }
}

void tsk_coriolis_matrix(const tsk_model *m, const tsk_posture *pos, const tsk_rates *rt,
                         double C[3][3]) {
  double T[TSK_NBODIES][3][3], Td[TSK_NBODIES][3][3];
  tsk_twist_shaping(m, pos, T);
  tsk_twist_shaping_rate(m, pos, rt, Td);
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) C[a][b] = 0.0;
  for (int i = 0; i < TSK_NBODIES; i++) {
    double md[3];
    tsk__body_dyad(&m->robot, i, md);
    tsk__add_at_m_b(T[i], md, Td[i], C);
  }
}

void tsk_passive_forces(const tsk_model *m, const tsk_posture *pos, const tsk_rates *rt,
                        double tau_N[3]) {
  double T[TSK_NBODIES][3][3];
  tsk_twist_shaping(m, pos, T);
  const double *g = m->robot.gravity_mps2;
  for (int k = 0; k < 3; k++) tau_N[k] = m->robot.slider_damping_Nspm * rt->u[k];
  for (int i = 0; i < TSK_NBODIES; i++) {
    double md[3];
    tsk__body_dyad(&m->robot, i, md);
    /* the weight [0; m g] does work T_i^T w on the actuators: they must oppose it */
    for (int k = 0; k < 3; k++) tau_N[k] -= md[1] * (T[i][1][k] * g[0] + T[i][2][k] * g[1]);
  }
}

void tsk_actuator_forces(const tsk_model *m, const tsk_posture *pos, const tsk_rates *rt,
                         const tsk_accels *acc, double tau_N[3]) {
  const tsk_robot *r = &m->robot;
  const double l = r->link_length_m, lc = r->link_com_m;
  const double *g = r->gravity_mps2;
  /* W: the platform wrench [moment about C, force] that carries everything
   * acting through the platform to the actuators via T_6^T = D H^-T. */
  double W[3] = {r->platform_inertia_kgm2 * acc->twist_rate[6][0],
                 r->platform_mass_kg * (acc->twist_rate[6][1] - g[0]),
                 r->platform_mass_kg * (acc->twist_rate[6][2] - g[1])};
  double direct[3];
  for (int j = 0; j < 3; j++) {
    const double *e = m->e[j], *f = pos->f[j], *rv = pos->r_vec_m[j];
    double ef[2];
    tsk__perp2(f, ef);
    const double *ls = acc->twist_rate[3 + j];
    const double fs[2] = {r->slider_mass_kg * (acc->twist_rate[j][1] - g[0]),
                          r->slider_mass_kg * (acc->twist_rate[j][2] - g[1])};
    const double fl[2] = {r->link_mass_kg * (ls[1] - g[0]), r->link_mass_kg * (ls[2] - g[1])};
    const double nl = r->link_inertia_kgm2 * ls[0];
    /* The link's power n omega + F . v_com = q omega l + F . e rhodot with
     * q = (n + lc F . E f) / l and omega l = E f . (Mdot - e rhodot): a force
     * q E f at M_j on the platform, plus a direct term on slider j. */
    const double q = (nl + lc * tsk__dot2(fl, ef)) / l;
    W[0] += q * tsk__dot2(rv, f); /* moment of q E f at M_j about C: r x E f = r . f */
    W[1] += q * ef[0];
    W[2] += q * ef[1];
    direct[j] = tsk__dot2(fs, e) + tsk__dot2(fl, e) - q * tsk__dot2(ef, e) +
                r->slider_damping_Nspm * rt->u[j];
  }
  for (int k = 0; k < 3; k++)
    tau_N[k] = direct[k] + pos->cos_phi_a[k] * (pos->Hinv[0][k] * W[0] + pos->Hinv[1][k] * W[1] +
                                                 pos->Hinv[2][k] * W[2]);
}

double tsk_kinetic_energy(const tsk_model *m, const tsk_rates *rt) {
  double ke = 0.0;
  for (int i = 0; i < TSK_NBODIES; i++) {
    double md[3];
    tsk__body_dyad(&m->robot, i, md);
    const double *t = rt->twist[i];
    ke += md[0] * t[0] * t[0] + md[1] * (t[1] * t[1] + t[2] * t[2]);
  }
  return 0.5 * ke;
}
