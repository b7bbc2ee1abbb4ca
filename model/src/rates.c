/* Velocity and acceleration kinematics: actuator rates, limb rates, every
 * body's twist and twist rate, and the twist-shaping matrices T_i (the NOC)
 * with their time derivatives.
 *
 * Everything follows from one constraint per limb, |M_j - A_j| = l:
 *   velocity:      f_j . (Mdot_j - Adot_j) = 0
 *   acceleration:  f_j . (Mddot_j - Addot_j) + l omega_j^2 = 0
 * with Mdot_j = cdot + thetadot E r_j, Adot_j = rhodot_j e_j, and omega_j the
 * link's angular rate (Mdot_j - Adot_j = l omega_j E f_j). Row j of the first
 * is h_j . pdot = cos(phi_Aj) rhodot_j, i.e. H pdot = D u. */
#include "internal.h"

void tsk_rates_solve(const tsk_model *m, const tsk_posture *pos, const double pdot[3],
                     tsk_rates *out) {
  const double l = m->robot.link_length_m, lc = m->robot.link_com_m;
  const double wd = pdot[0];
  for (int i = 0; i < 3; i++) out->pdot[i] = pdot[i];
  for (int j = 0; j < 3; j++) {
    const double *e = m->e[j], *f = pos->f[j], *rv = pos->r_vec_m[j];
    double er[2], ef[2];
    tsk__perp2(rv, er);
    tsk__perp2(f, ef);
    const double mdot[2] = {pdot[1] + wd * er[0], pdot[2] + wd * er[1]};
    const double u = tsk__dot2(f, mdot) / pos->cos_phi_a[j];
    const double rel[2] = {mdot[0] - u * e[0], mdot[1] - u * e[1]};
    const double w = tsk__dot2(ef, rel) / l;
    out->u[j] = u;
    out->omega_link[j] = w;
    out->eta[j][0] = u;
    out->eta[j][1] = w;      /* phidot_A: the link turns with phi_A (phi_j is fixed) */
    out->eta[j][2] = wd - w; /* psidot_M = thetadot - phidot_A */
    out->twist[j][0] = 0.0;
    out->twist[j][1] = u * e[0];
    out->twist[j][2] = u * e[1];
    out->twist[3 + j][0] = w;
    out->twist[3 + j][1] = u * e[0] + lc * w * ef[0];
    out->twist[3 + j][2] = u * e[1] + lc * w * ef[1];
    /* d/dt of row j of H and D: fdot = omega E f, d/dt (f . E r) = (omega - thetadot) f . r */
    const double fr = tsk__dot2(f, rv);
    out->Hdot[j][0] = (w - wd) * fr;
    out->Hdot[j][1] = w * ef[0];
    out->Hdot[j][2] = w * ef[1];
    out->Ddot[j] = -pos->sin_phi_a[j] * w; /* cos(phi_A)' = -sin(phi_A) phidot_A */
    out->bias[j] = -wd * wd * fr + l * w * w;
  }
  for (int i = 0; i < 3; i++) out->twist[6][i] = pdot[i];
}

void tsk_accels_solve(const tsk_model *m, const tsk_posture *pos, const tsk_rates *rt,
                      const double pddot[3], tsk_accels *out) {
  const double l = m->robot.link_length_m, lc = m->robot.link_com_m;
  const double wd = rt->pdot[0], wdd = pddot[0];
  for (int i = 0; i < 3; i++) out->pddot[i] = pddot[i];
  for (int j = 0; j < 3; j++) {
    const double *e = m->e[j], *f = pos->f[j], *rv = pos->r_vec_m[j];
    double er[2], ef[2];
    tsk__perp2(rv, er);
    tsk__perp2(f, ef);
    const double w = rt->omega_link[j];
    /* Mddot_j = cddot + thetaddot E r - thetadot^2 r */
    const double mdd[2] = {pddot[1] + wdd * er[0] - wd * wd * rv[0],
                           pddot[2] + wdd * er[1] - wd * wd * rv[1]};
    const double ud = (tsk__dot2(f, mdd) + l * w * w) / pos->cos_phi_a[j];
    const double rel[2] = {mdd[0] - ud * e[0], mdd[1] - ud * e[1]};
    const double alpha = tsk__dot2(ef, rel) / l;
    out->udot[j] = ud;
    out->twist_rate[j][0] = 0.0;
    out->twist_rate[j][1] = ud * e[0];
    out->twist_rate[j][2] = ud * e[1];
    /* link c.o.m. = A_j + lc f_j: its acceleration adds lc (alpha E f - omega^2 f) */
    out->twist_rate[3 + j][0] = alpha;
    out->twist_rate[3 + j][1] = ud * e[0] + lc * (alpha * ef[0] - w * w * f[0]);
    out->twist_rate[3 + j][2] = ud * e[1] + lc * (alpha * ef[1] - w * w * f[1]);
  }
  for (int i = 0; i < 3; i++) out->twist_rate[6][i] = pddot[i];
}

void tsk_platform_rates(const tsk_posture *pos, const double u[3], double pdot_out[3]) {
  const double du[3] = {pos->cos_phi_a[0] * u[0], pos->cos_phi_a[1] * u[1],
                        pos->cos_phi_a[2] * u[2]};
  tsk__mulv3(pos->Hinv, du, pdot_out);
}

/* The link rows of T_{j+3} (and their rates) follow from those of the
 * platform, T_6 = H^-1 D: column k is the motion under u = e_k. */
static void tsk__link_rows(const tsk_model *m, const tsk_posture *pos, int j,
                           const double T6[3][3], double Tl[3][3]) {
  const double l = m->robot.link_length_m, lc = m->robot.link_com_m;
  const double *e = m->e[j], *f = pos->f[j];
  double er[2], ef[2];
  tsk__perp2(pos->r_vec_m[j], er);
  tsk__perp2(f, ef);
  for (int k = 0; k < 3; k++) {
    const double slider = (k == j ? 1.0 : 0.0);
    const double mdot[2] = {T6[1][k] + er[0] * T6[0][k], T6[2][k] + er[1] * T6[0][k]};
    const double rel[2] = {mdot[0] - slider * e[0], mdot[1] - slider * e[1]};
    const double w = tsk__dot2(ef, rel) / l;
    Tl[0][k] = w;
    Tl[1][k] = slider * e[0] + lc * w * ef[0];
    Tl[2][k] = slider * e[1] + lc * w * ef[1];
  }
}

void tsk_twist_shaping(const tsk_model *m, const tsk_posture *pos, double T[TSK_NBODIES][3][3]) {
  for (int j = 0; j < 3; j++) {
    for (int a = 0; a < 3; a++)
      for (int k = 0; k < 3; k++) T[j][a][k] = 0.0;
    T[j][1][j] = m->e[j][0];
    T[j][2][j] = m->e[j][1];
  }
  for (int a = 0; a < 3; a++)
    for (int k = 0; k < 3; k++) T[6][a][k] = pos->Hinv[a][k] * pos->cos_phi_a[k];
  for (int j = 0; j < 3; j++) tsk__link_rows(m, pos, j, T[6], T[3 + j]);
}

void tsk_twist_shaping_rate(const tsk_model *m, const tsk_posture *pos, const tsk_rates *rt,
                            double Td[TSK_NBODIES][3][3]) {
  const double l = m->robot.link_length_m, lc = m->robot.link_com_m;
  const double wd = rt->pdot[0];
  double T[TSK_NBODIES][3][3];
  tsk_twist_shaping(m, pos, T);
  /* Sliders: constant. Platform: d/dt (H T6 = D) gives T6dot = H^-1 (Ddot - Hdot T6). */
  for (int j = 0; j < 3; j++)
    for (int a = 0; a < 3; a++)
      for (int k = 0; k < 3; k++) Td[j][a][k] = 0.0;
  double rhs[3][3];
  tsk__mul3(rt->Hdot, T[6], rhs);
  for (int a = 0; a < 3; a++)
    for (int k = 0; k < 3; k++) rhs[a][k] = (a == k ? rt->Ddot[k] : 0.0) - rhs[a][k];
  tsk__mul3(pos->Hinv, rhs, Td[6]);
  /* Links: differentiate omega_row = (E f) . (Mdot_col - e delta) / l. With
   * (E f)' = -omega f, and f . (Mdot_col - e delta) = 0 by the velocity
   * constraint, only the Mdot_col' term is left; Mdot_col = V6 + E r w6 has
   * (E r)' = -thetadot r. */
  for (int j = 0; j < 3; j++) {
    const double *f = pos->f[j], *rv = pos->r_vec_m[j];
    double er[2], ef[2];
    tsk__perp2(rv, er);
    tsk__perp2(f, ef);
    const double w = rt->omega_link[j];
    for (int k = 0; k < 3; k++) {
      const double mdd[2] = {Td[6][1][k] - wd * rv[0] * T[6][0][k] + er[0] * Td[6][0][k],
                             Td[6][2][k] - wd * rv[1] * T[6][0][k] + er[1] * Td[6][0][k]};
      const double wrow = T[3 + j][0][k];
      const double wrow_dot = tsk__dot2(ef, mdd) / l;
      Td[3 + j][0][k] = wrow_dot;
      Td[3 + j][1][k] = lc * (-w * f[0] * wrow + ef[0] * wrow_dot);
      Td[3 + j][2][k] = lc * (-w * f[1] * wrow + ef[1] * wrow_dot);
    }
  }
}
