/* The robot description: the paper's robot, validation, derived geometry. */
#include "internal.h"

#include <math.h>

/* Default singularity margins. At the reference posture cos(phi_A) = 0.851
 * and cond_h = 3.1; the margins leave the paper's trajectories (cos >= 0.80,
 * cond <= 3.5) far inside, and stop well before the Jacobians blow up. */
#define TSK__DEFAULT_COS_PHI_A_MIN 0.25
#define TSK__DEFAULT_COND_H_MAX 25.0

tsk_robot tsk_robot_default(void) {
  /* paper eq. 32 and Table I, in SI (Table I gives g and g mm^2) */
  tsk_robot r = {
      .base_side_m = 0.400,
      .platform_side_m = 0.110,
      .link_length_m = 0.15915,
      .link_com_m = 0.079575,            /* assumed: mid-link, l / 2 */
      .slider_mass_kg = 1.46966,         /* moving coil 1020 g + actuator plate 449.66 g */
      .link_mass_kg = 0.63863,
      .link_inertia_kgm2 = 1.5786066e-3, /* 1 578 606.60 g mm^2 */
      .platform_mass_kg = 1.75257,       /* 417.35 g + 287.65 g + 1047.57 g */
      /* 716 283.92 + 132 353.74 + 5 324 476.16 g mm^2; assumed: all three
       * parts' c.o.m. at the centroid */
      .platform_inertia_kgm2 = 6.17311382e-3,
      .gravity_mps2 = {0.0, 0.0},
      .slider_damping_Nspm = 0.0,
      .limits =
          {
              .stroke_half_m = 0.01245, /* 24.9 mm total stroke */
              .force_peak_N = 262.0,
              .speed_max_mps = 0.0,
              .cos_phi_a_min = TSK__DEFAULT_COS_PHI_A_MIN,
              .cond_h_max = TSK__DEFAULT_COND_H_MAX,
          },
  };
  return r;
}

/* Field checks: one table so that every field is checked the same way and
 * named in the message exactly as in the struct (and in robot files). */
enum tsk__rule { POSITIVE, NON_NEGATIVE, FINITE };

static int tsk__check(double v, enum tsk__rule rule, const char *name, tsk_diag *diag) {
  static const char *const what[] = {"finite and > 0", "finite and >= 0", "finite"};
  int ok = isfinite(v) && (rule == FINITE || (rule == POSITIVE ? v > 0.0 : v >= 0.0));
  if (ok) return TSK_OK;
  return tsk_diag_fail(diag, TSK_EINVAL, "%s: must be %s, got %g", name, what[rule], v);
}

/* Everything that follows from the geometry, with rho still measured from
 * e_j . A_j = 0 (tsk_model_init then moves its origin to the reference). */
static void tsk__fill_geometry(tsk_model *m, const tsk_robot *r) {
  m->robot = *r;
  m->R_m = r->base_side_m / sqrt(3.0);
  m->r_m = r->platform_side_m / sqrt(3.0);
  /* Rails run counter-clockwise along the base sides: phi_j = 0, 2pi/3, -2pi/3. */
  static const double phi_turns[3] = {0.0, 1.0 / 3.0, -1.0 / 3.0};
  for (int j = 0; j < 3; j++) {
    const double phi = 2.0 * TSK__PI * phi_turns[j];
    m->e[j][0] = cos(phi);
    m->e[j][1] = sin(phi);
    const double va = phi - TSK__PI / 6.0; /* B_j and M_j share this angle */
    m->vertex_ref_m[j][0] = m->r_m * cos(va);
    m->vertex_ref_m[j][1] = m->r_m * sin(va);
    m->b[j][0] = m->R_m * cos(va);
    m->b[j][1] = m->R_m * sin(va);
    m->a_ref_along[j] = 0.0;
  }
}

int tsk_robot_validate(const tsk_robot *r, tsk_diag *diag) {
  if (!r) return tsk_diag_fail(diag, TSK_EINVAL, "robot: NULL");
  const struct {
    double v;
    enum tsk__rule rule;
    const char *name;
  } fields[] = {
      {r->base_side_m, POSITIVE, "base_side_m"},
      {r->platform_side_m, POSITIVE, "platform_side_m"},
      {r->link_length_m, POSITIVE, "link_length_m"},
      {r->link_com_m, NON_NEGATIVE, "link_com_m"},
      {r->slider_mass_kg, POSITIVE, "slider_mass_kg"},
      {r->link_mass_kg, POSITIVE, "link_mass_kg"},
      {r->link_inertia_kgm2, POSITIVE, "link_inertia_kgm2"},
      {r->platform_mass_kg, POSITIVE, "platform_mass_kg"},
      {r->platform_inertia_kgm2, POSITIVE, "platform_inertia_kgm2"},
      {r->gravity_mps2[0], FINITE, "gravity_mps2[0]"},
      {r->gravity_mps2[1], FINITE, "gravity_mps2[1]"},
      {r->slider_damping_Nspm, NON_NEGATIVE, "slider_damping_Nspm"},
      {r->limits.stroke_half_m, POSITIVE, "limits.stroke_half_m"},
      {r->limits.force_peak_N, POSITIVE, "limits.force_peak_N"},
      {r->limits.speed_max_mps, NON_NEGATIVE, "limits.speed_max_mps"},
      {r->limits.cos_phi_a_min, NON_NEGATIVE, "limits.cos_phi_a_min"},
      {r->limits.cond_h_max, POSITIVE, "limits.cond_h_max"},
  };
  for (size_t i = 0; i < sizeof fields / sizeof fields[0]; i++) {
    int err = tsk__check(fields[i].v, fields[i].rule, fields[i].name, diag);
    if (err) return err;
  }
  if (r->link_com_m > r->link_length_m)
    return tsk_diag_fail(diag, TSK_EINVAL, "link_com_m: must not exceed link_length_m (%g m), got %g",
                     r->link_length_m, r->link_com_m);
  if (r->limits.cos_phi_a_min >= 1.0)
    return tsk_diag_fail(diag, TSK_EINVAL, "limits.cos_phi_a_min: must be < 1, got %g",
                     r->limits.cos_phi_a_min);
  if (r->limits.cond_h_max < 1.0)
    return tsk_diag_fail(diag, TSK_EINVAL, "limits.cond_h_max: must be >= 1, got %g",
                     r->limits.cond_h_max);
  if (r->platform_side_m >= r->base_side_m)
    return tsk_diag_fail(diag, TSK_EINVAL,
                     "platform_side_m: must be smaller than base_side_m (%g m), got %g",
                     r->base_side_m, r->platform_side_m);

  /* The reference posture (C = O, theta = 0) must be reachable, in the
   * working mode and inside the singularity margins. */
  tsk_model m;
  tsk__fill_geometry(&m, r);
  const double d_ref = (m.R_m - m.r_m) / 2.0;
  if (d_ref >= r->link_length_m)
    return tsk_diag_fail(diag, TSK_EWORKSPACE,
                     "link_length_m: %g m cannot reach the rails from the reference posture "
                     "(needs > %g m)",
                     r->link_length_m, d_ref);
  tsk_posture pos;
  tsk_diag why;
  const double p0[3] = {0, 0, 0};
  int err = tsk_posture_solve(&m, p0, &pos, &why);
  if (err) return tsk_diag_fail(diag, TSK_EWORKSPACE, "geometry: reference posture: %s", why.msg);
  if (pos.cos_phi_a[0] < r->limits.cos_phi_a_min)
    return tsk_diag_fail(diag, TSK_EWORKSPACE,
                     "limits.cos_phi_a_min: the reference posture has cos(phi_A) = %.4g, below "
                     "the margin %g",
                     pos.cos_phi_a[0], r->limits.cos_phi_a_min);
  if (pos.cond_h > r->limits.cond_h_max)
    return tsk_diag_fail(diag, TSK_EWORKSPACE,
                     "limits.cond_h_max: the reference posture has cond_h = %.4g, above the "
                     "margin %g",
                     pos.cond_h, r->limits.cond_h_max);
  return TSK_OK;
}

int tsk_model_init(tsk_model *m, const tsk_robot *r, tsk_diag *diag) {
  int err = tsk_robot_validate(r, diag);
  if (err) return err;
  tsk__fill_geometry(m, r);
  /* rho is measured from the reference posture, taken as mid-stroke (assumed). */
  tsk_posture pos;
  const double p0[3] = {0, 0, 0};
  err = tsk_posture_solve(m, p0, &pos, diag);
  if (err) return err;
  for (int j = 0; j < 3; j++) m->a_ref_along[j] = tsk__dot2(m->e[j], pos.a_m[j]);
  return TSK_OK;
}

void tsk__body_dyad(const tsk_robot *r, int body, double m[3]) {
  if (body < 3) { /* sliders translate only: their rotational inertia never enters */
    m[0] = 0.0;
    m[1] = m[2] = r->slider_mass_kg;
  } else if (body < 6) {
    m[0] = r->link_inertia_kgm2;
    m[1] = m[2] = r->link_mass_kg;
  } else {
    m[0] = r->platform_inertia_kgm2;
    m[1] = m[2] = r->platform_mass_kg;
  }
}
