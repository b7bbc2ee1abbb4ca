/*
 * trishake model: the 3-PRR planar parallel robot and its dynamics, after the
 * natural-orthogonal-complement (NOC) formulation of the paper (see
 * docs/model.md and README.md, "The model").
 *
 * Pure C11: no DDS, no I/O, no globals, no allocation. Every function takes
 * plain structs in and writes plain structs out; the caller owns all memory.
 *
 * Units: SI everywhere (m, rad, s, kg, N). Poses are arrays ordered as in the
 * paper, p = [theta_rad, x_m, y_m]; planar twists are [omega_radps, vx_mps,
 * vy_mps]; planar wrenches [moment_Nm, fx_N, fy_N].
 *
 * Errors: functions return 0 (TSK_OK) on success or a negative TSK_E* code;
 * tsk_strerror() and tsk_err_name() describe a code. Functions that can
 * explain a failure in more detail take a `tsk_diag *` (may be NULL) and fill
 * it with a one-line message naming the field, limb or limit at fault.
 */
#ifndef TRISHAKE_MODEL_H
#define TRISHAKE_MODEL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------ */
/* Errors                                                                   */

enum {
  TSK_OK = 0,
  TSK_EINVAL = -1,      /* an argument or field is invalid (NaN, <= 0, ...) */
  TSK_EWORKSPACE = -2,  /* a pose a limb cannot reach (|d_j| >= l) */
  TSK_ESINGULAR = -3,   /* H (parallel) or D (serial) singular at this pose */
  TSK_ENOCONVERGE = -4, /* forward displacement: Newton did not converge */
  TSK_ENOASSEMBLY = -5, /* forward displacement: no pose gives these rho */
  TSK_ERANGE = -6,      /* a count or size beyond what the model accepts */
};

/* Returns a static, human-readable description of `err`, "unknown error"
 * for codes this library does not define. Never NULL. */
const char *tsk_strerror(int err);
/* Returns the symbolic name of `err` ("TSK_EWORKSPACE"), or "TSK_UNKNOWN". */
const char *tsk_err_name(int err);

/* Where a function explains a failure. `msg` is always NUL-terminated. */
typedef struct tsk_diag {
  char msg[256];
} tsk_diag;

/* Formats a one-line message into `diag` (if not NULL; cut at its size;
 * control characters, e.g. from a quoted file, become "?") and
 * returns `err`, so that `return tsk_diag_fail(diag, TSK_EINVAL, "...")`
 * reports and fails in one step. Every trishake library uses this one. */
int tsk_diag_fail(tsk_diag *diag, int err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* ------------------------------------------------------------------------ */
/* Robot description                                                        */

/* Limits the bench must respect. A limit of 0 is "not checked" only where
 * the field says so. */
typedef struct tsk_limits {
  double stroke_half_m;  /* |rho_j| <= this, rho measured from mid-stroke (12.45e-3) */
  double force_peak_N;   /* |tau_j| <= this (262) */
  double speed_max_mps;  /* |rhodot_j| <= this; 0 = no speed limit */
  double cos_phi_a_min;  /* serial-singularity margin: cos(phi_Aj) >= this */
  double cond_h_max;     /* parallel-singularity margin: cond(H_hat) <= this,
                            H_hat = H with its first column divided by r so it
                            is dimensionless (see tsk_posture.cond_h) */
} tsk_limits;

typedef struct tsk_robot {
  double base_side_m;           /* b: side of the base triangle (rails on its sides) */
  double platform_side_m;       /* a: side of the moving-platform triangle */
  double link_length_m;         /* l: |A_j M_j| */
  double link_com_m;            /* distance from A_j to the link's c.o.m. (paper: l/2, assumed) */
  double slider_mass_kg;        /* moving coil + actuator plate, translation only */
  double link_mass_kg;
  double link_inertia_kgm2;     /* about the link's c.o.m. */
  double platform_mass_kg;
  double platform_inertia_kgm2; /* about the platform centroid (its c.o.m.) */
  double gravity_mps2[2];       /* in-plane gravity [gx, gy]; 0 for a level bench */
  double slider_damping_Nspm;   /* viscous friction on each slider, tau += c*rhodot; >= 0 */
  tsk_limits limits;
} tsk_robot;

/* The paper's robot (eq. 32, Table I, 262 N / +-12.45 mm VCAR0262 actuators),
 * with the assumptions of model-notes.md. Always valid. */
tsk_robot tsk_robot_default(void);

/* Checks every field of `robot`. Returns TSK_OK, or TSK_EINVAL with `diag`
 * naming the first bad field ("link_length_m: must be finite and > 0, got -1"),
 * or TSK_EWORKSPACE when the geometry has no reachable reference posture. */
int tsk_robot_validate(const tsk_robot *robot, tsk_diag *diag);

/* A validated robot with everything that follows from its geometry. Fill
 * with tsk_model_init; treat as read-only afterwards (it may be shared by
 * threads). */
typedef struct tsk_model {
  tsk_robot robot;
  double R_m;             /* circumradius of the base */
  double r_m;             /* circumradius of the platform */
  double e[3][2];         /* rail directions e_j */
  double b[3][2];         /* B_j: a point of rail j */
  double vertex_ref_m[3][2]; /* M_j - C at theta = 0: r [cos(phi_j - pi/6), sin(...)] */
  double a_ref_along[3];  /* e_j . A_j at the reference posture (rho = 0) */
} tsk_model;

/* Validates `robot` (as tsk_robot_validate) and fills `model`. Returns TSK_OK
 * or the validation error; `model` is unspecified on failure. */
int tsk_model_init(tsk_model *model, const tsk_robot *robot, tsk_diag *diag);

/* ------------------------------------------------------------------------ */
/* Kinematics                                                               */

enum { TSK_NBODIES = 7 }; /* bodies: 0-2 sliders, 3-5 links, 6 platform */

/* Everything that depends on the pose alone (inverse displacement, H, D and
 * the twist-shaping matrices). */
typedef struct tsk_posture {
  double p[3];           /* [theta_rad, x_m, y_m] */
  double rho_m[3];       /* actuator displacements from mid-stroke */
  double sin_phi_a[3];   /* phi_A: the angle from e_j to A_jM_j (tsk_posture_angles) */
  double cos_phi_a[3];   /* D = diag(cos phi_Aj) */
  double a_m[3][2];      /* joint points A_j (on the rails) */
  double m_m[3][2];      /* joint points M_j (platform vertices) */
  double f[3][2];        /* unit vector along A_jM_j */
  double r_vec_m[3][2];  /* M_j - C  (= -p_Mj of the paper) */
  double H[3][3];        /* rows h_j = [r sin(phi_Mj - pi/6), f_j]: H t_M = D u */
  double Hinv[3][3];
  double cond_h;         /* Frobenius condition number ||H_hat|| ||H_hat^-1|| of the
                            dimensionless H_hat = H diag(1/r, 1, 1); >= 1, grows
                            without bound towards a parallel singularity */
} tsk_posture;

/* Inverse displacement (Appendix A) plus H, D. Returns TSK_OK, or
 * TSK_EINVAL for a non-finite pose, TSK_EWORKSPACE when a limb cannot reach
 * (diag names it), TSK_ESINGULAR when H or D is singular. Never yields NaN. */
int tsk_posture_solve(const tsk_model *model, const double p[3], tsk_posture *out,
                      tsk_diag *diag);

/* The joint angles of a solved posture: phi_Aj (from e_j to A_jM_j) and
 * phi_Mj = pi + theta - phi_Aj (from A_jM_j to the platform side), rad.
 * Kept out of tsk_posture_solve because nothing on the per-sample path
 * needs them (three atan2 calls are a fifth of its cost). */
void tsk_posture_angles(const tsk_posture *pos, double phi_a_rad[3], double phi_m_rad[3]);

/* Rates at a posture given the platform twist pdot = [thetadot, xdot, ydot]. */
typedef struct tsk_rates {
  double pdot[3];
  double u[3];            /* actuator rates rhodot_j, m/s */
  double eta[3][3];       /* limb rates [rhodot_j, phidot_Aj, psidot_Mj] */
  double omega_link[3];   /* link angular rates (= phidot_Aj) */
  double twist[TSK_NBODIES][3];
  double Hdot[3][3];
  double Ddot[3];
  double bias[3];         /* velocity-product term b: H pddot + b = D udot */
} tsk_rates;

/* Fills `out` from a solved posture. Cannot fail on a solved posture. */
void tsk_rates_solve(const tsk_model *model, const tsk_posture *pos, const double pdot[3],
                     tsk_rates *out);

/* Accelerations given the platform twist rate pddot. */
typedef struct tsk_accels {
  double pddot[3];
  double udot[3];                /* rhoddot_j, m/s^2 */
  double twist_rate[TSK_NBODIES][3];
} tsk_accels;

void tsk_accels_solve(const tsk_model *model, const tsk_posture *pos, const tsk_rates *rates,
                      const double pddot[3], tsk_accels *out);

/* Platform twist from actuator rates: pdot = H^-1 D u. */
void tsk_platform_rates(const tsk_posture *pos, const double u[3], double pdot_out[3]);

/* The seven twist-shaping matrices at a posture (the NOC): t_i = T_i u,
 * bodies 0-2 sliders, 3-5 links, 6 the platform (T_6 = H^-1 D). */
void tsk_twist_shaping(const tsk_model *model, const tsk_posture *pos,
                       double T[TSK_NBODIES][3][3]);

/* Time derivatives of the twist-shaping matrices along the motion `rates`. */
void tsk_twist_shaping_rate(const tsk_model *model, const tsk_posture *pos,
                            const tsk_rates *rates, double Tdot[TSK_NBODIES][3][3]);

/* Forward displacement: the pose that gives actuator displacements rho_m,
 * by Newton iteration on rho(p) with Jacobian D^-1 H, starting at `p_guess`
 * (NULL = the reference posture). Returns TSK_OK with `out` solved, or
 * TSK_EINVAL (non-finite rho), TSK_ENOASSEMBLY (no pose reached: a limb
 * cannot close), TSK_ENOCONVERGE (no convergence in the iteration budget). */
int tsk_forward_displacement(const tsk_model *model, const double rho_m[3],
                             const double p_guess[3], tsk_posture *out, tsk_diag *diag);

/* ------------------------------------------------------------------------ */
/* Dynamics                                                                 */

/* Generalised inertia I(q) = sum T_i^T M_i T_i, kg, symmetric positive definite. */
void tsk_inertia_matrix(const tsk_model *model, const tsk_posture *pos, double I[3][3]);

/* Coriolis and centrifugal matrix C(q,u) = sum T_i^T M_i Tdot_i, kg/s. */
void tsk_coriolis_matrix(const tsk_model *model, const tsk_posture *pos, const tsk_rates *rates,
                         double C[3][3]);

/* Generalised forces of gravity and slider damping, N: what the actuators must
 * add to I udot + C u (zero on a level bench without friction). */
void tsk_passive_forces(const tsk_model *model, const tsk_posture *pos, const tsk_rates *rates,
                        double tau_N[3]);

/* Actuator forces by the NOC projection of the bodies' Newton-Euler terms,
 * tau = sum T_i^T (M_i tdot_i - w_gravity_i) + c u, applied without forming T
 * (the per-sample path). Equals I udot + C u + tsk_passive_forces. */
void tsk_actuator_forces(const tsk_model *model, const tsk_posture *pos, const tsk_rates *rates,
                         const tsk_accels *acc, double tau_N[3]);

/* Kinetic energy 1/2 sum t_i^T M_i t_i, J. */
double tsk_kinetic_energy(const tsk_model *model, const tsk_rates *rates);

/* Forward dynamics: the platform state and one fixed RK4 step under the
 * actuator forces at the step's start, middle and end. */
typedef struct tsk_state {
  double p[3];    /* pose */
  double pdot[3]; /* platform twist */
} tsk_state;

/* Advances `state` by dt_s. Returns TSK_OK, TSK_EINVAL (dt <= 0 or non-finite
 * input), TSK_EWORKSPACE or TSK_ESINGULAR when the motion leaves the workspace
 * (state is then left unchanged). */
int tsk_forward_dynamics_step(const tsk_model *model, tsk_state *state, const double tau0_N[3],
                              const double tau_mid_N[3], const double tau1_N[3], double dt_s,
                              tsk_diag *diag);

/* ------------------------------------------------------------------------ */
/* Profiles                                                                 */

enum { TSK_AXIS_THETA = 0, TSK_AXIS_X = 1, TSK_AXIS_Y = 2 };
/* Upper bound on harmonics per axis; larger lists are refused (TSK_ERANGE). */
enum { TSK_MAX_HARMONICS = 256 };
/* Upper bound on samples in one profile (10^8). */
#define TSK_MAX_SAMPLES 100000000.0

typedef struct tsk_harmonic {
  double amp;       /* m for x/y, rad for theta; may be negative */
  double freq_hz;   /* >= 0 */
  double phase_rad;
} tsk_harmonic;

/* A motion sampled on uniform knots as natural cubic splines, one per axis,
 * that the model evaluates itself, a vector of samples at a time with no
 * call per sample: knot i at x_i = ((double)i + k_first) * dt_s, i = 0 .. n_knots -
 * 1; on [x_i, x_i+1) axis a is gain (y + dx (b + dx (c + dx d))) with {y,
 * b, c, d} = coef[a][i] and dx = t - x_i, its derivatives gain (b + dx (2c
 * + 3 d dx)) and gain (2c + 6 d dx) (GSL's cspline evaluation, term by
 * term); at and before x_0 (and at NaN) gain end_first, from x_last on
 * gain end_last, with zero derivatives. Caller-owned, read-only. */
typedef struct tsk_uniform_spline {
  size_t n_knots;             /* >= 2 */
  double dt_s;                /* > 0 */
  double k_first;             /* an integer: knot 0's index on the grid k dt_s */
  const double (*coef[3])[4]; /* n_knots - 1 intervals per axis; NULL: no motion there */
  double end_first[3], end_last[3];
  double gain;
} tsk_uniform_spline;

/* The motion of `s` at t_s, every axis (the scalar form of what the batch kernel does). */
void tsk_uniform_spline_eval(const tsk_uniform_spline *s, double t_s, double p[3], double pdot[3],
                             double pddot[3]);

/* A sampled motion added to the harmonic part (an earthquake record): `eval`
 * writes the pose, twist and twist rate it adds at t_s (all three arrays,
 * continuous in t). `ctx` is the source's own state (e.g. a spline); one
 * evaluator per thread. eval == NULL: no such motion. `spline`, when not
 * NULL, adds its motion too, evaluated by the model (see
 * tsk_uniform_spline): the fast form of a uniformly sampled record. */
typedef struct tsk_motion_source {
  void (*eval)(void *ctx, double t_s, double p[3], double pdot[3], double pddot[3]);
  void *ctx;
  const tsk_uniform_spline *spline;
} tsk_motion_source;

typedef struct tsk_axis {
  double offset;            /* m or rad */
  const tsk_harmonic *harm; /* caller-owned; may be NULL when n_harm == 0 */
  size_t n_harm;
} tsk_axis;

/* A motion of the platform: per axis offset + sum amp sin(2 pi f t + phase),
 * times the ramp weight w(t) when ramp_s > 0 (see tsk_ramp_weight).
 * Sampled at rate_hz, a profile has round(duration_s * rate_hz) samples at
 * t = k / rate_hz, and its ramp ends on the last one, t_end = (n - 1) /
 * rate_hz (tsk_profile_end_s), so that a ramped profile's first and last
 * samples are exactly at rest. */
typedef struct tsk_profile {
  double duration_s;
  double ramp_s;   /* 0 = no ramp; else at least tsk_ramp_min_s(rate) */
  tsk_axis axis[3];
  tsk_motion_source source; /* optional sampled motion; zeroed = none */
  /* A stop (an abort's ramp-down, see tsk_profile_stopped): from stop_s on
   * the motion is weighed down from 1 to 0 over stop_ramp_s (the falling
   * half of the ramp's quintic) and stays at rest after. stop_ramp_s = 0:
   * no stop. */
  double stop_s, stop_ramp_s;
} tsk_profile;

/* A point of a trajectory: pose and its first two time derivatives. */
typedef struct tsk_traj_point {
  double p[3], pdot[3], pddot[3];
} tsk_traj_point;

/* The shortest ramp (and stop ramp) a profile may have: TSK_RAMP_MIN_SAMPLES
 * sample periods, and at least TSK_RAMP_MIN_S. A shorter one starts or stops
 * the motion within a few samples, i.e. with a jump of velocity between
 * samples that no sample shows. */
enum { TSK_RAMP_MIN_SAMPLES = 10 };
#define TSK_RAMP_MIN_S 0.01
double tsk_ramp_min_s(double rate_hz);

/* The time of a profile's last sample at rate_hz, (n - 1) / rate_hz: where
 * its ramp ends. */
double tsk_profile_end_s(const tsk_profile *profile, double rate_hz);

/* The ramp a run gets when it asks for none: default_ramp_s, at most half
 * of the span to the last sample, and at least tsk_ramp_min_s (so that a
 * profile too short for two of those fails tsk_profile_validate rather
 * than runs without a ramp). */
double tsk_run_ramp_s(const tsk_profile *profile, double rate_hz, double default_ramp_s);

/* Checks a profile for sampling at rate_hz: its fields (finite, freq >= 0,
 * at most TSK_MAX_HARMONICS per axis), its sample count (tsk_sample_count),
 * no harmonic above half the rate (it would alias), a ramp of 0 or at least
 * tsk_ramp_min_s with two of them between the first and the last sample,
 * and a stop ramp likewise. Returns TSK_OK, TSK_EINVAL or TSK_ERANGE, with
 * diag naming the field ("x.harmonics[2].freq_hz: ..."). */
int tsk_profile_validate(const tsk_profile *profile, double rate_hz, tsk_diag *diag);

/* The ramp weight and its derivatives at t: w = 10s^3 - 15s^4 + 6s^5 with
 * s = t/ramp over [0, ramp], 1 in between, mirrored over the last ramp
 * seconds before end_s, 0 at and after end_s. w[0] = w, w[1] = dw/dt,
 * w[2] = d2w/dt2. */
void tsk_ramp_weight(double t_s, double ramp_s, double end_s, double w[3]);

/* The profile with a stop at stop_s (see tsk_profile.stop_s): the abort's
 * ramp-down, evaluated like the rest of the run. */
tsk_profile tsk_profile_stopped(const tsk_profile *profile, double stop_s, double stop_ramp_s);

/* Evaluates a profile validated for rate_hz at t_s (analytic derivatives,
 * libm sin and cos: the reference the sampled walk is held against). */
void tsk_profile_eval(const tsk_profile *profile, double rate_hz, double t_s, tsk_traj_point *out);

/* Number of samples round(duration*rate), checked: TSK_OK, or TSK_EINVAL
 * (non-finite, rate <= 0, duration < 0) or TSK_ERANGE (more than
 * TSK_MAX_SAMPLES, or none) with diag. */
int tsk_sample_count(double rate_hz, double duration_s, uint64_t *n_out, tsk_diag *diag);

/* ------------------------------------------------------------------------ */
/* Inverse dynamics of one sample, and limit checks over a profile          */

typedef struct tsk_sample {
  double t_s;
  double p[3];             /* [theta_rad, x_m, y_m] */
  double rho_m[3];
  double rhodot_mps[3];
  double rhoddot_mps2[3];
  double tau_N[3];
  double cos_phi_a[3];     /* serial-singularity margins */
  double cond_h;           /* parallel-singularity margin, see tsk_posture.cond_h */
  /* The forces the step from the previous sample implies: at this sample's
   * posture and speeds, with the step's mean accelerations (rhodot_k -
   * rhodot_{k-1}) * rate instead of rhoddot_k. tsk_predict_block fills it
   * (tau_N itself at k = 0); tsk_inverse_dynamics sets it to tau_N. */
  double tau_step_N[3];
} tsk_sample;

/* Inverse kinematics and dynamics of one trajectory point. Returns as
 * tsk_posture_solve. */
int tsk_inverse_dynamics(const tsk_model *model, const tsk_traj_point *tp, tsk_sample *out,
                         tsk_diag *diag);

struct tsk_summary;
/* Predicts samples k = k0 .. k0 + count - 1 of `profile` at t = k / rate_hz
 * into out[0 .. count-1] (caller memory; NULL: the summary only) and adds
 * each to `summary` (may be NULL) against the model's limits. Returns
 * TSK_OK, or the first sample's error (diag says which time); samples
 * before it are filled.
 * The batch kernel (several samples to a vector, see tsk_kernel_name)
 * walks the harmonics as the reference does, exact (SLEEF sincos) at every
 * 256th sample index and rotated in between (W samples at a step), and
 * runs the inverse dynamics lane by lane, lanes never mixing: a sample's
 * doubles do not depend on k0 or count (any cut of a profile into blocks
 * gives the same samples). They differ from tsk_predict_block_scalar by
 * rounding only (~1e-13 of each quantity's scale). */
int tsk_predict_block(const tsk_model *model, const tsk_profile *profile, double rate_hz,
                      uint64_t k0, size_t count, tsk_sample *out, struct tsk_summary *summary,
                      tsk_diag *diag);

/* Samples as the wire carries them (trishake.idl's CommandBlock and
 * ForceBlock): five arrays of 3 doubles a sample, sample-major, element
 * 3 * i + j for sample i of the block. */
typedef struct tsk_columns {
  double *p; /* [theta_rad, x_m, y_m] */
  double *rho_m;
  double *rhodot_mps;
  double *rhoddot_mps2;
  double *tau_N;
} tsk_columns;

/* tsk_predict_block with samples k0 .. k0 + count - 1 written into out's
 * arrays (sample k0 + i at 3 * i + j) instead of rows: the same doubles,
 * without the margins and the step's forces (the summary still sees
 * them), so that a block to send is not reshaped from rows. Returns as
 * tsk_predict_block; samples before a failing one are filled. */
int tsk_predict_columns(const tsk_model *model, const tsk_profile *profile, double rate_hz,
                        uint64_t k0, size_t count, const tsk_columns *out,
                        struct tsk_summary *summary, tsk_diag *diag);

/* The scalar reference of tsk_predict_block: harmonics advanced from
 * sample to sample by rotation (exact again at every 256th sample index,
 * ~1e-13 of the amplitude from tsk_profile_eval), then tsk_inverse_dynamics
 * and the step one sample at a time. What the tests hold the kernel
 * against, and bench-model's scalar_predict figure. */
int tsk_predict_block_scalar(const tsk_model *model, const tsk_profile *profile, double rate_hz,
                             uint64_t k0, size_t count, tsk_sample *out,
                             struct tsk_summary *summary, tsk_diag *diag);

/* A pose's singularity margins (cos_phi_a, cond_h) as tsk_predict_block
 * computes them, the same doubles: for samples whose margins did not
 * travel (the wire's). Returns TSK_OK, or tsk_posture_solve's error (or
 * TSK_ERANGE at a hair from a limit) with diag. */
int tsk_pose_margins(const tsk_model *model, const double p[3], double cos_phi_a[3],
                     double *cond_h, tsk_diag *diag);

/* Which batch kernel this build has: "avx2+fma" (4 samples to a vector),
 * "sse2" (2) or "scalar" (1). Chosen at build time (TRISHAKE_KERNEL). */
const char *tsk_kernel_name(void);

/* Quantities that limits apply to. */
typedef enum tsk_quantity {
  TSK_Q_STROKE = 0,   /* |rho_j| */
  TSK_Q_SPEED = 1,    /* |rhodot_j| */
  TSK_Q_FORCE = 2,    /* |tau_j| */
  TSK_Q_COS_PHI_A = 3,/* cos(phi_Aj), lower bound */
  TSK_Q_COND_H = 4,   /* cond(H_hat), upper bound; actuator index unused */
  TSK_NQUANTITIES = 5
} tsk_quantity;

/* Short name of a quantity for messages: "rho", "rhodot", "tau", "cos_phi_a", "cond_h". */
const char *tsk_quantity_name(tsk_quantity q);

typedef struct tsk_violation {
  int present;       /* 0: this (quantity, actuator) never broke its limit */
  int step;          /* 1: the force of the step into this sample (tau_step_N) broke
                        it, the sample's own did not */
  double t_s;        /* first time it did */
  double value;      /* the value then (SI) */
  double limit;
} tsk_violation;

/* Peaks, margins and violations over a sequence of samples. */
typedef struct tsk_summary {
  uint64_t n_samples;
  double peak_rho_m[3], peak_rho_t_s[3];
  double peak_rhodot_mps[3], peak_rhodot_t_s[3];
  double peak_tau_N[3], peak_tau_t_s[3];
  double min_cos_phi_a, min_cos_phi_a_t_s;
  double max_cond_h, max_cond_h_t_s;
  tsk_violation viol[TSK_NQUANTITIES][3]; /* first violation per quantity, actuator */
  int n_violated;                         /* how many (quantity, actuator) pairs broke */
  int first_q, first_j;                   /* the earliest violation; first_q = -1 if none */
} tsk_summary;

void tsk_summary_init(tsk_summary *s);
/* Adds one sample, checking it (and the force of the step into it,
 * tau_step_N, against the force limit) against `limits`. */
void tsk_summary_add(tsk_summary *s, const tsk_limits *limits, const tsk_sample *sample);
/* Merges b into a, their samples disjoint, as if every sample of both had
 * been added to one summary in time order (peaks and first violations at
 * the earliest time; among violations at one time, tsk_summary_add's order). */
void tsk_summary_merge(tsk_summary *a, const tsk_summary *b);
/* Writes a one-line description of violation (q, j), e.g.
 * "tau2 reaches 301 N at t = 0.213 s, limit 262 N", into buf. Returns the
 * length snprintf would write. */
int tsk_violation_describe(const tsk_summary *s, int q, int j, char *buf, size_t size);

#ifdef __cplusplus
}
#endif

#endif /* TRISHAKE_MODEL_H */
