/* The batch kernel behind tsk_predict_block: the inverse dynamics of W
 * samples at once, one sample to a vector lane (W = 4 with AVX2 + FMA, 2
 * with SSE2, 1 elsewhere; chosen at build time, TSK__KERNEL_*). The
 * arithmetic is the scalar reference's (posture.c, rates.c, dynamics.c,
 * sample.c) with its divisions by l, r and cos(phi_A) made multiplications
 * by hoisted reciprocals, the rates the per-sample path never reads left
 * out, fused multiply-adds where a product is summed (explicit: -std=c11
 * does not contract), and SLEEF's sincos (1 ulp) for the platform angle.
 *
 * Lanes never mix: a sample's doubles depend on its own trajectory point
 * and on the previous sample's rhodot (the step), never on which lane or
 * block it falls in, so any cut of a profile into blocks gives the same
 * bits. The trajectory comes from the kernel's walk (kernel_walk.c), a
 * span of TSK__SPAN samples at a time, struct of arrays; samples are
 * written straight into the caller's memory, row by row (tsk_sample) or
 * as the wire's columns (tsk_columns). */
#include "kernel_simd.h"

#include <string.h>

/* Everything about limb j that the accelerations do not change. */
typedef struct limb {
  V rv[2], f[2], ef[2], er[2];
  V c, rc; /* cos(phi_A) and its reciprocal */
  V w;     /* link angular rate */
  V fr;    /* r . f: the moment arm of a force along E f at M_j */
  V lw2;   /* l w^2 */
} limb;

/* Limb b's share of the platform's wrench, Wr += q [r . f, E f], where q
 * is the moment of the link's forces about A_j over l (its inertia,
 * alpha, and the link force fl along E f at lc); returns q e . E f, what
 * the same moment takes from its own actuator's force. Shared by the
 * forces and the step's change of them. */
static inline V limb_wrench(const tsk_robot *r, const limb *b, double e0, double e1, V alpha,
                            V fl0, V fl1, V Wr[3]) {
  const double l_inv = 1.0 / r->link_length_m, lc = r->link_com_m;
  const V q = vfma(vset(lc), vfma(fl0, b->ef[0], fl1 * b->ef[1]),
                   r->link_inertia_kgm2 * alpha) * l_inv;
  Wr[0] = vfma(q, b->fr, Wr[0]);
  Wr[1] = vfma(q, b->ef[0], Wr[1]);
  Wr[2] = vfma(q, b->ef[1], Wr[2]);
  const V efe = b->ef[0] * e0 + b->ef[1] * e1;
  return q * efe;
}

/* The actuators' forces, tau = D H^-T Wr + direct. */
static inline void actuate(const limb L[3], const V Hinv[3][3], const V Wr[3], const V direct[3],
                           V tau[3]) {
  TSK__UNROLL for (int k = 0; k < 3; k++)
    tau[k] = vfma(L[k].c, vfma(Hinv[0][k], Wr[0], vfma(Hinv[1][k], Wr[1], Hinv[2][k] * Wr[2])),
                  direct[k]);
}

/* Actuator forces at the limbs' posture and speeds for the platform twist
 * rate pdd (tsk_accels_solve then tsk_actuator_forces), and rhoddot. */
static void forces(const tsk_model *m, const limb L[3], const V Hinv[3][3], const V u[3],
                   V wd, const V pdd[3], V tau[3], V ud_out[3]) {
  const tsk_robot *r = &m->robot;
  const double l_inv = 1.0 / r->link_length_m, lc = r->link_com_m;
  const double g0 = r->gravity_mps2[0], g1 = r->gravity_mps2[1];
  const V wd2 = wd * wd;
  V Wr[3] = {r->platform_inertia_kgm2 * pdd[0], r->platform_mass_kg * (pdd[1] - g0),
             r->platform_mass_kg * (pdd[2] - g1)};
  V direct[3];
  TSK__UNROLL for (int j = 0; j < 3; j++) {
    const limb *b = &L[j];
    const double e0 = m->e[j][0], e1 = m->e[j][1];
    /* Mddot_j = cddot + thetaddot E r - thetadot^2 r */
    const V mdd0 = vfma(pdd[0], b->er[0], pdd[1]) - wd2 * b->rv[0];
    const V mdd1 = vfma(pdd[0], b->er[1], pdd[2]) - wd2 * b->rv[1];
    const V ud = (vfma(b->f[0], mdd0, b->f[1] * mdd1) + b->lw2) * b->rc;
    const V alpha = vfma(b->ef[0], mdd0 - ud * e0, b->ef[1] * (mdd1 - ud * e1)) * l_inv;
    ud_out[j] = ud;
    const V w2 = b->w * b->w;
    const V ls1 = vfma(ud, vset(e0), lc * (alpha * b->ef[0] - w2 * b->f[0]));
    const V ls2 = vfma(ud, vset(e1), lc * (alpha * b->ef[1] - w2 * b->f[1]));
    const V fs0 = r->slider_mass_kg * (ud * e0 - g0), fs1 = r->slider_mass_kg * (ud * e1 - g1);
    const V fl0 = r->link_mass_kg * (ls1 - g0), fl1 = r->link_mass_kg * (ls2 - g1);
    direct[j] = vfma(fs0 + fl0, vset(e0), (fs1 + fl1) * e1) -
                limb_wrench(r, b, e0, e1, alpha, fl0, fl1, Wr) + r->slider_damping_Nspm * u[j];
  }
  actuate(L, Hinv, Wr, direct, tau);
}

/* One group's results, W samples, struct of arrays; bad: the lanes the
 * kernel could not compute (non-finite input, a limb at its reach, H
 * singular, an overflow). */
typedef struct group {
  V rho[3], u[3], ud[3], tau[3], tau_step[3], c[3], cond;
  M bad;
} group;

/* Lanes whose sample would change `s` (tsk_summary_add): a new peak or
 * margin, or a step force over the limit not yet reported. Any new
 * violation of a sample's own value is a new peak too (a peak beyond a
 * limit was reported when it was reached), so the others only count. */
static M touches(const tsk_summary *s, const tsk_limits *lim, const group *o) {
  M t = o->cond > vset(s->max_cond_h);
  TSK__UNROLL for (int j = 0; j < 3; j++) {
    t |= (vabs(o->rho[j]) > vset(s->peak_rho_m[j])) |
         (vabs(o->u[j]) > vset(s->peak_rhodot_mps[j])) |
         (vabs(o->tau[j]) > vset(s->peak_tau_N[j])) | (o->c[j] < vset(s->min_cos_phi_a));
    if (!s->viol[TSK_Q_FORCE][j].present) t |= vabs(o->tau_step[j]) > vset(lim->force_peak_N);
  }
  return t;
}

/* The forces' change when the actuators' accelerations change by du at the
 * same posture and speeds (forces() is affine in them: this is its linear
 * part, without the velocity, gravity and damping terms), where H dp = D du
 * is the platform's change. */
static void forces_delta(const tsk_model *m, const limb L[3], const V Hinv[3][3], const V du[3],
                         const V dp[3], V dtau[3]) {
  const tsk_robot *r = &m->robot;
  const double l_inv = 1.0 / r->link_length_m, lc = r->link_com_m;
  V Wr[3] = {r->platform_inertia_kgm2 * dp[0], r->platform_mass_kg * dp[1],
             r->platform_mass_kg * dp[2]};
  V direct[3];
  TSK__UNROLL for (int j = 0; j < 3; j++) {
    const limb *b = &L[j];
    const double e0 = m->e[j][0], e1 = m->e[j][1];
    const V mdd0 = vfma(dp[0], b->er[0], dp[1]), mdd1 = vfma(dp[0], b->er[1], dp[2]);
    const V alpha = vfma(b->ef[0], mdd0 - du[j] * e0, b->ef[1] * (mdd1 - du[j] * e1)) * l_inv;
    const V ls1 = vfma(du[j], vset(e0), lc * alpha * b->ef[0]);
    const V ls2 = vfma(du[j], vset(e1), lc * alpha * b->ef[1]);
    const V fl0 = r->link_mass_kg * ls1, fl1 = r->link_mass_kg * ls2;
    /* the slider's own r->slider_mass_kg du (e . e = 1) and the link's */
    direct[j] = vfma(vset(r->slider_mass_kg), du[j], vfma(fl0, vset(e0), fl1 * e1)) -
                limb_wrench(r, b, e0, e1, alpha, fl0, fl1, Wr);
  }
  actuate(L, Hinv, Wr, direct, dtau);
}

/* One group of samples at p, pd, pdd (W lanes), prev_u the rhodot of the
 * sample before lane 0 (NULL: none; its step is then garbage, and the
 * caller's to drop), into o. */
static void lanes(const tsk_model *m, const V p[3], const V pd[3], const V pdd[3],
                  const double *prev_u, double rate_hz, group *o) {
  const double l = m->robot.link_length_m, l_inv = 1.0 / l, r_m = m->r_m, r_inv = 1.0 / r_m;
  M bad = (M){0};
  TSK__UNROLL for (int a = 0; a < 3; a++) bad |= ~(vfinite(p[a]) & vfinite(pd[a]) & vfinite(pdd[a]));
  V st, ct;
  vsincos(p[0], &st, &ct);
  limb L[3];
  V H[3][3], rho[3];
  TSK__UNROLL for (int j = 0; j < 3; j++) {
    limb *b = &L[j];
    const double e0 = m->e[j][0], e1 = m->e[j][1], n0 = -e1, n1 = e0;
    const double cv = m->vertex_ref_m[j][0], sv = m->vertex_ref_m[j][1];
    b->rv[0] = vfma(ct, vset(cv), -(st * sv));
    b->rv[1] = vfma(st, vset(cv), ct * sv);
    const V m0 = p[1] + b->rv[0], m1 = p[2] + b->rv[1];
    const V d = vfma(vset(n0), m0 - m->b[j][0], n1 * (m1 - m->b[j][1]));
    const V s = d * l_inv;
    bad |= ~((s < vset(TSK__REACH_MAX)) & (s > vset(-TSK__REACH_MAX)));
    b->c = vsqrt((1.0 - s) * (1.0 + s));
    b->rc = 1.0 / b->c;
    b->f[0] = vfma(b->c, vset(e0), s * n0);
    b->f[1] = vfma(b->c, vset(e1), s * n1);
    b->ef[0] = -b->f[1];
    b->ef[1] = b->f[0];
    b->er[0] = -b->rv[1];
    b->er[1] = b->rv[0];
    const V a0 = m0 - l * b->f[0], a1 = m1 - l * b->f[1];
    rho[j] = vfma(vset(e0), a0, e1 * a1) - m->a_ref_along[j];
    bad |= ~vfinite(rho[j]);
    H[j][0] = vfma(b->rv[0], b->f[1], -(b->rv[1] * b->f[0]));
    H[j][1] = b->f[0];
    H[j][2] = b->f[1];
    b->fr = vfma(b->f[0], b->rv[0], b->f[1] * b->rv[1]);
  }
  /* H^-1 by cofactors, as tsk__inv3 */
  const V c00 = vfma(H[1][1], H[2][2], -(H[1][2] * H[2][1]));
  const V c01 = vfma(H[1][2], H[2][0], -(H[1][0] * H[2][2]));
  const V c02 = vfma(H[1][0], H[2][1], -(H[1][1] * H[2][0]));
  const V det = vfma(H[0][0], c00, vfma(H[0][1], c01, H[0][2] * c02));
  bad |= (det == vset(0.0)) | ~vfinite(det);
  const V k = 1.0 / det;
  V Hinv[3][3];
  Hinv[0][0] = c00 * k;
  Hinv[1][0] = c01 * k;
  Hinv[2][0] = c02 * k;
  Hinv[0][1] = vfma(H[0][2], H[2][1], -(H[0][1] * H[2][2])) * k;
  Hinv[1][1] = vfma(H[0][0], H[2][2], -(H[0][2] * H[2][0])) * k;
  Hinv[2][1] = vfma(H[0][1], H[2][0], -(H[0][0] * H[2][1])) * k;
  Hinv[0][2] = vfma(H[0][1], H[1][2], -(H[0][2] * H[1][1])) * k;
  Hinv[1][2] = vfma(H[0][2], H[1][0], -(H[0][0] * H[1][2])) * k;
  Hinv[2][2] = vfma(H[0][0], H[1][1], -(H[0][1] * H[1][0])) * k;
  /* cond(H diag(1/r, 1, 1)) in the Frobenius norm */
  V nh = (V){0}, ni = (V){0};
  TSK__UNROLL for (int i = 0; i < 3; i++) {
    const V h0 = H[i][0] * r_inv;
    nh = vfma(h0, h0, vfma(H[i][1], H[i][1], vfma(H[i][2], H[i][2], nh)));
    const double sc = i == 0 ? r_m : 1.0;
    TSK__UNROLL for (int c = 0; c < 3; c++) {
      const V x = sc * Hinv[i][c];
      ni = vfma(x, x, ni);
    }
  }
  const V cond = vsqrt(nh * ni);
  bad |= ~vfinite(cond);
  /* rates: rhodot and the link angular rates */
  const V wd = pd[0];
  V u[3];
  TSK__UNROLL for (int j = 0; j < 3; j++) {
    limb *b = &L[j];
    const double e0 = m->e[j][0], e1 = m->e[j][1];
    const V md0 = vfma(wd, b->er[0], pd[1]), md1 = vfma(wd, b->er[1], pd[2]);
    u[j] = vfma(b->f[0], md0, b->f[1] * md1) * b->rc;
    b->w = vfma(b->ef[0], md0 - u[j] * e0, b->ef[1] * (md1 - u[j] * e1)) * l_inv;
    b->lw2 = l * (b->w * b->w);
  }
  V tau[3], ud[3];
  forces(m, L, Hinv, u, wd, pdd, tau, ud);
  /* the step from the previous sample: its mean accelerations change
   * pddot by H^-1 D du (H pddot + b = D udot) */
  V prev[3];
  TSK__UNROLL for (int j = 0; j < 3; j++) {
    V x = u[j]; /* each lane's previous lane, lane 0's from prev_u */
    x[0] = prev_u ? prev_u[j] : u[j][0];
    TSK__UNROLL for (int i = 1; i < W; i++) x[i] = u[j][i - 1];
    prev[j] = x;
  }
  V du[3], Ddu[3], dp[3], dtau[3], tau_step[3];
  TSK__UNROLL for (int j = 0; j < 3; j++) {
    du[j] = (u[j] - prev[j]) * rate_hz - ud[j];
    Ddu[j] = L[j].c * du[j];
  }
  TSK__UNROLL for (int a = 0; a < 3; a++)
    dp[a] = vfma(Hinv[a][0], Ddu[0], vfma(Hinv[a][1], Ddu[1], Hinv[a][2] * Ddu[2]));
  forces_delta(m, L, Hinv, du, dp, dtau);
  TSK__UNROLL for (int j = 0; j < 3; j++) tau_step[j] = tau[j] + dtau[j];
  TSK__UNROLL for (int j = 0; j < 3; j++)
    bad |= ~(vfinite(u[j]) & vfinite(ud[j]) & vfinite(tau[j]) & vfinite(tau_step[j]));
  TSK__UNROLL for (int j = 0; j < 3; j++) {
    o->rho[j] = rho[j];
    o->u[j] = u[j];
    o->ud[j] = ud[j];
    o->tau[j] = tau[j];
    o->tau_step[j] = tau_step[j];
    o->c[j] = L[j].c;
  }
  o->cond = cond;
  o->bad = bad;
}

/* Lanes lo .. hi - 1 of group g of sp into out[0 .. hi - lo - 1]. */
static void store(const group *o, const tsk__span *sp, size_t g, int lo, int hi,
                  tsk_sample *out) {
  for (int i = lo; i < hi; i++) {
    tsk_sample *x = &out[i - lo];
    x->t_s = sp->t_s[g][i];
    TSK__UNROLL for (int j = 0; j < 3; j++) {
      x->p[j] = sp->p[j][g][i];
      x->rho_m[j] = o->rho[j][i];
      x->rhodot_mps[j] = o->u[j][i];
      x->rhoddot_mps2[j] = o->ud[j][i];
      x->tau_N[j] = o->tau[j][i];
      x->tau_step_N[j] = o->tau_step[j][i];
      x->cos_phi_a[j] = o->c[j][i];
    }
    x->cond_h = o->cond[i];
  }
}

/* Lanes lo .. hi - 1 of group g of sp into samples n .. of out. */
static void store_columns(const group *o, const tsk__span *sp, size_t g, int lo, int hi,
                          const tsk_columns *out, size_t n) {
  double *p = out->p + 3 * n, *rho = out->rho_m + 3 * n, *u = out->rhodot_mps + 3 * n,
         *ud = out->rhoddot_mps2 + 3 * n, *tau = out->tau_N + 3 * n;
  for (int i = lo; i < hi; i++, p += 3, rho += 3, u += 3, ud += 3, tau += 3)
    TSK__UNROLL for (int j = 0; j < 3; j++) {
      p[j] = sp->p[j][g][i];
      rho[j] = o->rho[j][i];
      u[j] = o->u[j][i];
      ud[j] = o->ud[j][i];
      tau[j] = o->tau[j][i];
    }
}

static inline int vany(M m) {
  long long r = 0;
  TSK__UNROLL for (int i = 0; i < W; i++) r |= m[i];
  return r != 0;
}

/* The reference says what is wrong with lane i of group g (and where it
 * agrees that nothing is, at a hair from a limit: the kernel's verdict
 * holds, so that the samples never depend on the path). */
static int diagnose(const tsk_model *m, const tsk__span *sp, size_t g, int i,
                    const double *prev_u, double rate_hz, tsk_diag *diag) {
  tsk_traj_point tp;
  TSK__UNROLL for (int a = 0; a < 3; a++) {
    tp.p[a] = sp->p[a][g][i];
    tp.pdot[a] = sp->pdot[a][g][i];
    tp.pddot[a] = sp->pddot[a][g][i];
  }
  tsk_sample ref;
  tsk_diag why;
  int err = tsk__sample_ref(m, &tp, prev_u, rate_hz, &ref, &why);
  if (!err) {
    err = TSK_ERANGE;
    (void)tsk_diag_fail(&why, err,
                        "the batch kernel cannot compute this sample (a pose at a hair "
                        "from the workspace's edge or a singularity)");
  }
  return tsk_diag_fail(diag, err, "t = %.9g s: %s", sp->t_s[g][i], why.msg);
}

/* Both outputs' kernel: rows into out, columns into cols (at most one of
 * them; neither: the summary only). */
static int predict(const tsk_model *m, const tsk_profile *pr, double rate_hz, uint64_t k0,
                   size_t count, tsk_sample *out, const tsk_columns *cols, tsk_summary *summary,
                   tsk_diag *diag) {
  if (count == 0) return TSK_OK;
  const double end_s = tsk_profile_end_s(pr, rate_hz);
  /* the step into sample k0 needs sample k0 - 1, computed as any other
   * (lanes do not mix: the same doubles in any lane) */
  const uint64_t first = k0 > 0 ? k0 - 1 : 0, last = k0 + count;
  double prev[3] = {0}; /* rhodot of the sample before the group's lane 0 */
  int have_prev = 0, prev_bad = 0; /* prev_bad: sample k0 - 1 failed, k0 has no step */
  V iota;
  TSK__UNROLL for (int i = 0; i < W; i++) iota[i] = (double)i;
  tsk__span sp;
  for (uint64_t ka = first - first % TSK__SPAN; ka < last; ka += TSK__SPAN) {
    const size_t g0 = (size_t)((first > ka ? first - ka : 0) / W);
    const size_t g1 = last - ka >= TSK__SPAN ? TSK__GROUPS : (size_t)((last - ka + W - 1) / W);
    tsk__walk_span(pr, rate_hz, end_s, ka, g0, g1, &sp);
    for (size_t g = g0; g < g1; g++) {
      const uint64_t kg = ka + g * W;
      V p[3], pd[3], pdd[3];
      TSK__UNROLL for (int a = 0; a < 3; a++) {
        p[a] = sp.p[a][g];
        pd[a] = sp.pdot[a][g];
        pdd[a] = sp.pddot[a][g];
      }
      group o;
      lanes(m, p, pd, pdd, have_prev ? prev : NULL, rate_hz, &o);
      if (k0 > 0 && k0 - 1 - kg < W) prev_bad = o.bad[k0 - 1 - kg] != 0;
      /* no step into k = 0, nor into k0 when k0 - 1 failed */
      const V kt = vset((double)kg) + iota;
      M nostep = kt == vset(0.0);
      if (prev_bad) nostep |= kt == vset((double)k0);
      TSK__UNROLL for (int j = 0; j < 3; j++) o.tau_step[j] = vsel(nostep, o.tau[j], o.tau_step[j]);
      const int lo = kg < k0 ? (int)(k0 - kg) : 0;
      const int hi = last - kg < W ? (int)(last - kg) : W;
      const M valid = (kt >= vset((double)k0)) & (kt < vset((double)last));
      const M touch = summary ? touches(summary, &m->robot.limits, &o) : (M){0};
      const size_t n_lo = (size_t)(kg + (uint64_t)lo - k0); /* lane lo's sample */
      tsk_sample *dst = out ? out + n_lo : NULL;
      if (!vany((o.bad | touch) & valid)) {
        if (dst) store(&o, &sp, g, lo, hi, dst);
        else if (cols) store_columns(&o, &sp, g, lo, hi, cols, n_lo);
        if (summary) summary->n_samples += (uint64_t)(hi - lo); /* all tsk_summary_add would do */
      } else {
        for (int i = lo; i < hi; i++) {
          if (o.bad[i]) {
            double before[3];
            TSK__UNROLL for (int j = 0; j < 3; j++) before[j] = i > 0 ? o.u[j][i - 1] : prev[j];
            const int step = !nostep[i] && (i > 0 || have_prev);
            return diagnose(m, &sp, g, i, step ? before : NULL, rate_hz, diag);
          }
          tsk_sample one, *x = dst ? &dst[i - lo] : &one;
          store(&o, &sp, g, i, i + 1, x);
          if (cols) store_columns(&o, &sp, g, i, i + 1, cols, n_lo + (size_t)(i - lo));
          if (!summary) continue;
          if (touch[i])
            tsk_summary_add(summary, &m->robot.limits, x);
          else
            summary->n_samples++;
        }
      }
      TSK__UNROLL for (int j = 0; j < 3; j++) prev[j] = o.u[j][W - 1];
      have_prev = 1;
    }
  }
  return TSK_OK;
}

int tsk_predict_block(const tsk_model *m, const tsk_profile *pr, double rate_hz, uint64_t k0,
                      size_t count, tsk_sample *out, tsk_summary *summary, tsk_diag *diag) {
  return predict(m, pr, rate_hz, k0, count, out, NULL, summary, diag);
}

int tsk_predict_columns(const tsk_model *m, const tsk_profile *pr, double rate_hz, uint64_t k0,
                        size_t count, const tsk_columns *out, tsk_summary *summary,
                        tsk_diag *diag) {
  return predict(m, pr, rate_hz, k0, count, NULL, out, summary, diag);
}

int tsk_pose_margins(const tsk_model *m, const double p[3], double cos_phi_a[3], double *cond_h,
                     tsk_diag *diag) {
  /* the pose in every lane, at rest: the margins depend on the pose only */
  V pv[3], zero[3] = {{0}, {0}, {0}};
  for (int a = 0; a < 3; a++) pv[a] = vset(p[a]);
  group o;
  lanes(m, pv, zero, zero, NULL, 1.0, &o);
  if (o.bad[0]) {
    tsk_posture pos;
    const int err = tsk_posture_solve(m, p, &pos, diag);
    return err ? err
               : tsk_diag_fail(diag, TSK_ERANGE,
                               "the batch kernel cannot compute this pose (at a hair from the "
                               "workspace's edge or a singularity)");
  }
  for (int j = 0; j < 3; j++) cos_phi_a[j] = o.c[j][0];
  *cond_h = o.cond[0];
  return TSK_OK;
}

const char *tsk_kernel_name(void) {
#if defined(TSK__KERNEL_AVX2)
  return "avx2+fma";
#elif defined(TSK__KERNEL_SSE2)
  return "sse2";
#else
  return "scalar";
#endif
}
