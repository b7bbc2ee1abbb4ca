/*
 * fuzz_model: the model's entry points on raw doubles (every bit pattern:
 * NaN, inf, huge, denormal), on the paper's robot or on a robot whose fields
 * come from the input:
 *
 *   byte 0, bits 0-2: 0 tsk_posture_solve        1 tsk_forward_displacement
 *                     2 tsk_forward_dynamics_step 3 tsk_sample_count
 *                     4 tsk_inverse_dynamics      5 tsk_model_init only
 *                     6, 7: all of 0-4 in turn on the same input
 *   byte 0, bit 3:    the robot's fields come from the input (else the paper's)
 *   then the doubles each call takes (fuzz_util.h tsf_double: one selector
 *   byte, then 0, 2 or 8 bytes).
 *
 * The contract checked (model.h): a call returns TSK_OK or one of the TSK_E*
 * codes, and whatever it reports as success holds finite numbers only (no
 * NaN or inf in an output reported as TSK_OK), with the documented
 * relations (cos(phi_A) in (0, 1], cond_h >= 1, forward displacement
 * reproducing rho, sample counts in [1, 1e8], forward dynamics leaving the
 * state unchanged on failure). Any violation aborts.
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "fuzz_util.h"
#include "trishake/model.h"

static tsk_model paper;

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  tsk_robot r = tsk_robot_default();
  TSF_CHECK(tsk_model_init(&paper, &r, NULL) == TSK_OK, "the paper's robot does not initialise");
  return 0;
}

static int known_code(int rc) { return rc <= TSK_OK && rc >= TSK_ERANGE; }

static void check_diag(const tsk_diag *d, int rc, const char *what) {
  size_t n = strnlen(d->msg, sizeof d->msg);
  TSF_CHECK(n < sizeof d->msg, "%s: diag not NUL-terminated", what);
  TSF_CHECK(n > 0, "%s: error %d with an empty diag", what, rc);
}

static void check_posture(const tsk_posture *pos, const char *what) {
  size_t bad = tsf_first_nonfinite((const double *)pos, sizeof *pos / sizeof(double));
  TSF_CHECK(bad == sizeof *pos / sizeof(double),
            "%s: TSK_OK with a non-finite posture value (double #%zu of tsk_posture; p = %g %g %g)",
            what, bad, pos->p[0], pos->p[1], pos->p[2]);
  for (int j = 0; j < 3; j++) {
    TSF_CHECK(pos->cos_phi_a[j] > 0.0 && pos->cos_phi_a[j] <= 1.0,
              "%s: cos_phi_a[%d] = %g outside (0, 1]", what, j, pos->cos_phi_a[j]);
    TSF_CHECK(fabs(pos->sin_phi_a[j]) < 1.0, "%s: |sin_phi_a[%d]| = %g >= 1", what, j,
              pos->sin_phi_a[j]);
  }
  TSF_CHECK(pos->cond_h >= 1.0 - 1e-9, "%s: cond_h = %g < 1", what, pos->cond_h);
}

static void check_sample(const tsk_sample *s, const char *what) {
  size_t bad = tsf_first_nonfinite((const double *)s, sizeof *s / sizeof(double));
  TSF_CHECK(bad == sizeof *s / sizeof(double),
            "%s: TSK_OK with a non-finite sample value (double #%zu of tsk_sample: "
            "p %g %g %g, rhodot %g %g %g, rhoddot %g %g %g, tau %g %g %g)",
            what, bad, s->p[0], s->p[1], s->p[2], s->rhodot_mps[0], s->rhodot_mps[1],
            s->rhodot_mps[2], s->rhoddot_mps2[0], s->rhoddot_mps2[1], s->rhoddot_mps2[2],
            s->tau_N[0], s->tau_N[1], s->tau_N[2]);
}

static void fuzz_posture(const tsk_model *m, tsf_bytes *b) {
  double p[3];
  p[0] = tsf_double(b, 0.5);
  p[1] = tsf_double(b, 0.05);
  p[2] = tsf_double(b, 0.05);
  tsk_posture pos;
  tsk_diag d = {{0}};
  int rc = tsk_posture_solve(m, p, &pos, &d);
  TSF_CHECK(rc == TSK_OK || rc == TSK_EINVAL || rc == TSK_EWORKSPACE || rc == TSK_ESINGULAR,
            "posture_solve: unexpected code %d", rc);
  const int finite = tsf_all_finite(p, 3);
  TSF_CHECK((rc == TSK_EINVAL) == !finite, "posture_solve: EINVAL iff the pose is not finite (%d)",
            rc);
  if (rc != TSK_OK) {
    check_diag(&d, rc, "posture_solve");
    return;
  }
  check_posture(&pos, "posture_solve");
  double pa[3], pm[3];
  tsk_posture_angles(&pos, pa, pm);
  TSF_CHECK(tsf_all_finite(pa, 3) && tsf_all_finite(pm, 3), "posture_angles: not finite");
}

static void fuzz_forward_displacement(const tsk_model *m, tsf_bytes *b, uint8_t flags) {
  double rho[3], guess[3];
  for (int j = 0; j < 3; j++) rho[j] = tsf_double(b, 0.02);
  const int with_guess = flags & 0x10;
  if (with_guess) {
    guess[0] = tsf_double(b, 0.5);
    guess[1] = tsf_double(b, 0.05);
    guess[2] = tsf_double(b, 0.05);
  }
  tsk_posture pos;
  tsk_diag d = {{0}};
  int rc = tsk_forward_displacement(m, rho, with_guess ? guess : NULL, &pos, &d);
  TSF_CHECK(known_code(rc), "forward_displacement: unexpected code %d", rc);
  if (!tsf_all_finite(rho, 3))
    TSF_CHECK(rc == TSK_EINVAL, "forward_displacement: non-finite rho gave %d", rc);
  if (rc != TSK_OK) {
    check_diag(&d, rc, "forward_displacement");
    return;
  }
  check_posture(&pos, "forward_displacement");
  for (int j = 0; j < 3; j++)
    TSF_CHECK(fabs(pos.rho_m[j] - rho[j]) <= 1e-12,
              "forward_displacement: TSK_OK but rho%d = %.17g, asked %.17g", j + 1, pos.rho_m[j],
              rho[j]);
}

static void fuzz_forward_dynamics(const tsk_model *m, tsf_bytes *b) {
  tsk_state s;
  s.p[0] = tsf_double(b, 0.2);
  s.p[1] = tsf_double(b, 0.02);
  s.p[2] = tsf_double(b, 0.02);
  for (int i = 0; i < 3; i++) s.pdot[i] = tsf_double(b, 1.0);
  double tau[3][3];
  for (int k = 0; k < 3; k++)
    for (int j = 0; j < 3; j++) tau[k][j] = tsf_double(b, 300.0);
  const double dt = tsf_double(b, 1e-3);
  const tsk_state before = s;
  tsk_diag d = {{0}};
  int rc = tsk_forward_dynamics_step(m, &s, tau[0], tau[1], tau[2], dt, &d);
  TSF_CHECK(known_code(rc), "forward_dynamics_step: unexpected code %d", rc);
  if (rc != TSK_OK) {
    TSF_CHECK(memcmp(&s, &before, sizeof s) == 0, "forward_dynamics_step: state changed on %d",
              rc);
    check_diag(&d, rc, "forward_dynamics_step");
    return;
  }
  TSF_CHECK(tsf_all_finite(s.p, 3) && tsf_all_finite(s.pdot, 3),
            "forward_dynamics_step: TSK_OK with a non-finite state "
            "(p %g %g %g, pdot %g %g %g; from p %g %g %g, pdot %g %g %g, dt %g)",
            s.p[0], s.p[1], s.p[2], s.pdot[0], s.pdot[1], s.pdot[2], before.p[0], before.p[1],
            before.p[2], before.pdot[0], before.pdot[1], before.pdot[2], dt);
}

static void fuzz_sample_count(tsf_bytes *b) {
  const double rate = tsf_double(b, 1e4);
  const double dur = tsf_double(b, 10.0);
  uint64_t n = 12345;
  tsk_diag d = {{0}};
  int rc = tsk_sample_count(rate, dur, &n, &d);
  TSF_CHECK(rc == TSK_OK || rc == TSK_EINVAL || rc == TSK_ERANGE,
            "sample_count: unexpected code %d", rc);
  if (rc != TSK_OK) {
    check_diag(&d, rc, "sample_count");
    TSF_CHECK(n == 12345, "sample_count: *n_out changed on failure");
    return;
  }
  TSF_CHECK(isfinite(rate) && rate > 0 && isfinite(dur) && dur >= 0,
            "sample_count: accepted rate %g, duration %g", rate, dur);
  TSF_CHECK(n >= 1 && n <= (uint64_t)TSK_MAX_SAMPLES, "sample_count: n = %llu out of range",
            (unsigned long long)n);
  TSF_CHECK((double)n == round(dur * rate), "sample_count: n = %llu, round(%g * %g) = %.17g",
            (unsigned long long)n, dur, rate, round(dur * rate));
}

static void fuzz_inverse_dynamics(const tsk_model *m, tsf_bytes *b) {
  tsk_traj_point tp;
  tp.p[0] = tsf_double(b, 0.2);
  tp.p[1] = tsf_double(b, 0.02);
  tp.p[2] = tsf_double(b, 0.02);
  for (int i = 0; i < 3; i++) tp.pdot[i] = tsf_double(b, 1.0);
  for (int i = 0; i < 3; i++) tp.pddot[i] = tsf_double(b, 100.0);
  tsk_sample s;
  memset(&s, 0, sizeof s);
  tsk_diag d = {{0}};
  int rc = tsk_inverse_dynamics(m, &tp, &s, &d);
  TSF_CHECK(rc == TSK_OK || rc == TSK_EINVAL || rc == TSK_EWORKSPACE || rc == TSK_ESINGULAR ||
                rc == TSK_ERANGE,
            "inverse_dynamics: unexpected code %d", rc);
  if (rc != TSK_OK) {
    check_diag(&d, rc, "inverse_dynamics");
    return;
  }
  check_sample(&s, "inverse_dynamics");
}

/* A robot near the paper's, or wild: each field one tsf_double, scaled to
 * the paper's value. */
static int fuzz_robot(tsf_bytes *b, tsk_model *m) {
  tsk_robot r = tsk_robot_default();
  double *f = (double *)&r;
  const size_t nf = sizeof r / sizeof(double);
  const uint32_t which = tsf_u32(b); /* the fields to change */
  for (size_t i = 0; i < nf; i++)
    if (which & (1u << i)) f[i] = tsf_double(b, f[i] != 0.0 ? 2.0 * f[i] : 1.0);
  tsk_diag d = {{0}};
  int rc = tsk_model_init(m, &r, &d);
  TSF_CHECK(rc == TSK_OK || rc == TSK_EINVAL || rc == TSK_EWORKSPACE,
            "model_init: unexpected code %d", rc);
  if (rc != TSK_OK) {
    check_diag(&d, rc, "model_init");
    TSF_CHECK(tsk_robot_validate(&r, NULL) == rc, "model_init and robot_validate disagree");
    return rc;
  }
  TSF_CHECK(tsf_all_finite(f, nf), "model_init accepted a non-finite robot field");
  TSF_CHECK(tsf_all_finite((const double *)m, sizeof *m / sizeof(double)),
            "model_init: non-finite derived geometry");
  const double p0[3] = {0, 0, 0};
  tsk_posture pos;
  rc = tsk_posture_solve(m, p0, &pos, &d);
  TSF_CHECK(rc == TSK_OK, "valid robot: the reference posture fails: %s", d.msg);
  check_posture(&pos, "reference posture");
  for (int j = 0; j < 3; j++)
    TSF_CHECK(fabs(pos.rho_m[j]) <= 1e-9 * r.link_length_m, "reference posture: rho%d = %g",
              j + 1, pos.rho_m[j]);
  return TSK_OK;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  tsf_bytes b = {data, size};
  const uint8_t flags = tsf_u8(&b);
  tsk_model custom;
  const tsk_model *m = &paper;
  if ((flags & 0x08) || (flags & 7) == 5) {
    if (fuzz_robot(&b, &custom) != TSK_OK) return 0;
    m = &custom;
  }
  switch (flags & 7) {
  case 0: fuzz_posture(m, &b); break;
  case 1: fuzz_forward_displacement(m, &b, flags); break;
  case 2: fuzz_forward_dynamics(m, &b); break;
  case 3: fuzz_sample_count(&b); break;
  case 4: fuzz_inverse_dynamics(m, &b); break;
  case 5: break;
  default:
    fuzz_posture(m, &b);
    fuzz_forward_displacement(m, &b, flags);
    fuzz_forward_dynamics(m, &b);
    fuzz_sample_count(&b);
    fuzz_inverse_dynamics(m, &b);
    break;
  }
  return 0;
}
