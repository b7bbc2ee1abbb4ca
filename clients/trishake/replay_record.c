/* One record of a campaign: load, fit to the bench, submit, check, draw. */
#include "replay.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "trishake/plot.h"

/* A record "at rest" at an end: what the processing's rest taper leaves
 * one control period away from the end (microns, mm/s), far below anything
 * the bench would feel. */
#define TSC__REST_RHO_M 1e-6
#define TSC__REST_RHODOT_MPS 1e-3

void tsc_replay_fail(tsc_replay_result *r, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  (void)vsnprintf(r->reason, sizeof r->reason, fmt, ap);
  va_end(ap);
  r->pass = false;
}

/* "03-I-ELC180": index and the file's stem, made safe as a name. */
static void tsc__subdir_name(size_t index, const char *path, char *buf, size_t size) {
  const char *base = strrchr(path, '/');
  base = base ? base + 1 : path;
  char stem[96];
  (void)snprintf(stem, sizeof stem, "%s", *base ? base : "record");
  char *dot = strrchr(stem, '.');
  if (dot && dot != stem) *dot = '\0';
  for (char *c = stem; *c; c++)
    if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-", *c)) *c = '_';
  (void)snprintf(buf, size, "%02zu-%s", index + 1, stem);
}

/* The rows as they arrive: kept for the checks and the plots, and written
 * to the results CSV. */
typedef struct tsc__rows {
  tsk_sample *s;
  size_t n, cap;
  tsc_sample_file *out;
  bool io_error, no_memory;
  tsc_replay_ctx *ctx;
  const char *name;
  uint64_t total;
  tsk_summary sum; /* of what arrived, against the bench's limits */
  tsc_replay_measured *meas; /* a run: what its table measured; NULL: a prediction */
} tsc__rows;

static int tsc__on_feedback(void *vctx, const trishake_FeedbackBlock *b) {
  return tsc_replay_measured_feedback(((tsc__rows *)vctx)->meas, b);
}

static int tsc__on_rows(void *vctx, const tsk_sample *s, size_t n) {
  tsc__rows *k = vctx;
  if (k->n + n > k->cap) {
    size_t cap = k->cap ? k->cap : 4096;
    while (cap < k->n + n) cap *= 2;
    tsk_sample *bigger = realloc(k->s, cap * sizeof *bigger);
    if (!bigger) {
      k->no_memory = true;
      return -1;
    }
    k->s = bigger;
    k->cap = cap;
  }
  memcpy(k->s + k->n, s, n * sizeof *s);
  if (k->meas) tsc_replay_measured_commands(k->meas, s, n);
  for (size_t i = 0; i < n; i++) tsk_summary_add(&k->sum, &k->ctx->server.robot.limits, &s[i]);
  if (tsc_sample_file_write(k->out, s, n) != 0) {
    k->io_error = true;
    return -1;
  }
  k->n += n;
  if (k->total) tsc_replay_progress(k->ctx, k->name, (double)k->n / (double)k->total);
  return 0;
}

static void tsc__on_status(void *vctx, const trishake_RequestStatus *st) {
  tsc__rows *k = vctx;
  k->total = st->samples_total;
}

/* Whether sample s is at rest (within the tolerances above). */
static bool tsc__at_rest(const tsk_sample *s) {
  for (int j = 0; j < 3; j++)
    if (fabs(s->rho_m[j]) > TSC__REST_RHO_M || fabs(s->rhodot_mps[j]) > TSC__REST_RHODOT_MPS)
      return false;
  return true;
}

/* The peaks of the rows that arrived, all or some, into r; their summary. */
static tsk_summary tsc__peaks(const tsc__rows *k, tsc_replay_result *r) {
  const tsk_summary sum = k->sum; /* kept as the rows came */
  r->have_peaks = k->n > 0;
  memcpy(r->peak_rho_m, sum.peak_rho_m, sizeof r->peak_rho_m);
  memcpy(r->peak_rhodot_mps, sum.peak_rhodot_mps, sizeof r->peak_rhodot_mps);
  memcpy(r->peak_tau_N, sum.peak_tau_N, sizeof r->peak_tau_N);
  return sum;
}

/* The checks on what came back; fills the peaks. */
static void tsc__check_rows(const tsc_profile_view *v, const tsc__rows *k,
                            tsc_replay_result *r) {
  const tsk_summary sum = tsc__peaks(k, r);
  bool harmonic = false;
  for (int a = 0; a < 3; a++) harmonic |= v->profile.axis[a].n_harm > 0;
  if (k->n != v->n_samples) {
    tsc_replay_fail(r, "%zu samples received, %llu expected", k->n, (unsigned long long)v->n_samples);
  } else if (sum.n_violated > 0) {
    char what[256];
    (void)tsk_violation_describe(&sum, sum.first_q, sum.first_j, what, sizeof what);
    tsc_replay_fail(r, "limit broken: %s", what);
  } else if ((!harmonic || v->profile.ramp_s > 0) &&
             (!tsc__at_rest(&k->s[0]) || !tsc__at_rest(&k->s[k->n - 1]))) {
    tsc_replay_fail(r, "does not start and end at rest");
  }
}

/* Submits, collects into k, checks. Returns -1 when the daemon has gone or is shutting down (the campaign
 * ends: the next records would only wait), else 0. */
static int tsc__submit_and_check(tsc_replay_ctx *ctx, const tsc_profile_view *v,
                                 const tsc_record_motion *m, tsc_replay_result *r, tsc__rows *k,
                                 bool *complete, bool *interrupted) {
  const tsc_replay_opts *o = ctx->opts;
  const double timeout = o->timeout_s >= 0 ? o->timeout_s : 30.0 + v->profile.duration_s;
  tsdc_callbacks cb = {.rows = tsc__on_rows, .status = tsc__on_status,
                       .feedback = k->meas ? tsc__on_feedback : NULL, .ctx = k};
  tsdc_submit_result sub;
  char err[512] = "";
  const tsdc_submit_opts so = {.mode = o->mode,
                               .timeout_s = timeout,
                               .stop = &tsc_cli_stop,
                               .stop_wait_s = ctx->server.stop_wait_s,
                               /* as submit --measured: a second of silence is a lost table */
                               .feedback_wait_s = 1.0};
  const tsdc_outcome oc =
      tsc_replay_submit(ctx->session, &ctx->server, &so, v, m->disp, &cb, &sub, err, sizeof err);
  (void)snprintf(r->request_id, sizeof r->request_id, "%s", sub.request_id);
  r->submitted = sub.request_id[0] != '\0';
  r->samples = k->n;
  *complete = oc == TSDC_OK && sub.complete && k->n == v->n_samples;
  *interrupted = sub.interrupted && oc != TSDC_OK;
  if (*interrupted) {
    tsc_replay_fail(r, "interrupted by %s: %s", tsc_cli_signal_name(tsc_cli_stop_signal()),
              sub.final_seen ? tsw_state_name(sub.state) + 4 : err);
  } else if (oc == TSDC_OK && sub.complete) {
    tsc__check_rows(v, k, r);
  } else if (k->io_error || k->no_memory) {
    tsc_replay_fail(r, "%s", k->io_error ? "writing the results CSV failed" : "out of memory");
  } else if (oc == TSDC_REJECTED || oc == TSDC_ABORTED) {
    const char *what = oc == TSDC_REJECTED                ? "rejected"
                       : sub.state == trishake_REQ_FAILED ? "failed"
                                                          : "aborted";
    tsc_replay_fail(r, "%s: %s", what, sub.message[0] ? sub.message : err);
  } else {
    tsc_replay_fail(r, "%s", err[0] ? err : "incomplete answer");
  }
  if (!*complete && k->n > 0) {
    (void)tsc__peaks(k, r);
    const size_t len = strlen(r->reason);
    (void)snprintf(r->reason + len, sizeof r->reason - len, " (%zu of %llu samples kept)", k->n,
                   (unsigned long long)v->n_samples);
  }
  if (oc == TSDC_ABORTED && sub.state == trishake_REQ_FAILED &&
      sub.reason == trishake_REASON_SHUTDOWN)
    ctx->gone = "the daemon shut down";
  else if (oc == TSDC_TIMEOUT && tsdc_server_gone(ctx->session))
    ctx->gone = "the daemon went away";
  return ctx->gone ? -1 : 0;
}

/* Output directory of the record; -1 with r->reason. */
static int tsc__make_subdir(const tsc_replay_ctx *ctx, tsc_replay_result *r, char *dir,
                            size_t size) {
  if (snprintf(dir, size, "%s/%s", ctx->opts->out_dir, r->subdir) >= (int)size) {
    tsc_replay_fail(r, "output path too long");
    return -1;
  }
  if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
    tsc_replay_fail(r, "%s: %s", dir, strerror(errno));
    return -1;
  }
  return 0;
}

/* UTC now, to the millisecond. */
static void tsc__utc_now(char *buf, size_t size) {
  struct timespec ts;
  struct tm tm;
  clock_gettime(CLOCK_REALTIME, &ts);
  if (!gmtime_r(&ts.tv_sec, &tm) || strftime(buf, size, "%Y-%m-%dT%H:%M:%S", &tm) == 0) {
    (void)snprintf(buf, size, "?");
    return;
  }
  const size_t len = strlen(buf);
  (void)snprintf(buf + len, size - len, ".%03dZ", (int)(ts.tv_nsec / 1000000));
}

/* Peak |a|, |v| and |x| of the played record (horizontal, x and y), from
 * its spline at the control rate: what an earthquake engineer reads first. */
static void tsc__note_motion(const tsc_record_motion *m, const tsc_profile_view *v,
                             tsc_replay_result *r) {
  const double dt = 1.0 / v->rate_hz;
  for (double t = 0.0; t <= v->profile.duration_s; t += dt) {
    double p[3], pd[3], pdd[3];
    tsr_evaluator_eval(m->ev, t, p, pd, pdd);
    r->pga_mps2 = fmax(r->pga_mps2, hypot(pdd[TSK_AXIS_X], pdd[TSK_AXIS_Y]));
    r->pgv_mps = fmax(r->pgv_mps, hypot(pd[TSK_AXIS_X], pd[TSK_AXIS_Y]));
    r->pgd_m = fmax(r->pgd_m, hypot(p[TSK_AXIS_X], p[TSK_AXIS_Y]));
  }
  r->have_motion = true;
}

/* Scale and bound into the report. */
static void tsc__note_scale(const tsc_record_motion *m, tsc_replay_result *r) {
  r->scale = m->scale;
  r->bound_by = m->fitted ? tsr_bound_name(m->fit.bound) : "given";
  r->bound_actuator = m->fitted && m->fit.actuator >= 0 ? m->fit.actuator + 1 : 0;
  r->bound_ratio = m->fitted ? m->fit.ratio : 0.0;
}

/* Everything after the motion is bound: results CSV, submission, plots. */
static int tsc__play(tsc_replay_ctx *ctx, const char *dir, const tsc_profile_view *v,
                     const tsc_record_motion *m, tsc_replay_result *r) {
  char path[4200], err[512];
  const tsc_replay_opts *o = ctx->opts;
  const tsc_format format = tsc_format_for(&o->format, NULL);
  r->results_file = format == TSC_FORMAT_HDF5 ? "results.h5" : "results.csv";
  r->measured_file = format == TSC_FORMAT_HDF5 ? "measured.h5" : "measured.csv";
  (void)snprintf(path, sizeof path, "%s/%s", dir, r->results_file);
  char robot_json[4096];
  tsc_cli_robot_json(&ctx->server.robot, robot_json, sizeof robot_json);
  const tsc_file_meta meta = {.program = "trishake replay",
                              .version = TRISHAKE_VERSION,
                              .robot_json = robot_json,
                              .limits = &ctx->server.robot.limits,
                              .request = o->command_line,
                              .rate_hz = v->rate_hz,
                              .n_samples = v->n_samples};
  tsc_sample_file out;
  if (tsc_sample_file_open(&out, path, format, o->format.compress, &meta, err, sizeof err) !=
      TSC_EXIT_OK) {
    tsc_replay_fail(r, "%s", err);
    return 0;
  }
  tsc_cli_doomed_file(out.out.tmp_path);
  tsc__rows k = {.out = &out, .ctx = ctx, .name = r->record};
  tsk_summary_init(&k.sum);
  /* A run: what its table measured, beside the results. */
  tsc_replay_measured meas;
  if (o->mode == trishake_MODE_RUN) {
    if (tsc_replay_measured_open(&meas, ctx, r->record, dir, (size_t)v->n_samples, format,
                                 o->format.compress, &meta, err, sizeof err) != 0) {
      tsc_sample_file_discard(&out);
      tsc_cli_doomed_file(NULL);
      tsc_replay_fail(r, "%s: %s", r->measured_file, err);
      return 0;
    }
    k.meas = &meas;
  }
  r->pass = true;
  bool complete = false, interrupted = false;
  const int rc = tsc__submit_and_check(ctx, v, m, r, &k, &complete, &interrupted);
  if (k.meas) tsc_replay_measured_finish(k.meas, k.s, k.n, v->rate_hz, r);
  /* A prediction received whole: what it commands against the record it
   * was made of (a part would compare a cut motion with the whole). */
  tsc_replay_spectra spectra;
  const bool have_spectra = !k.meas && complete && k.n >= 3 &&
                            tsc_replay_predicted_spectra(&spectra, m, k.s, k.n, v->rate_hz, r);
  /* Results are kept even when a check failed or the request ended early
   * (interrupted, aborted, failed): the CSV and the pictures show what was
   * played and what went wrong; what did not end complete is kept as
   * results.csv.partial, as every partial file of ours is named. */
  char kept[4300] = "";
  int kept_rc = TSC_EXIT_OK;
  if (k.n == 0)
    tsc_sample_file_discard(&out);
  else if (complete)
    kept_rc = tsc_sample_file_commit(&out, &k.sum, err, sizeof err);
  else if ((kept_rc = tsc_sample_file_keep_partial(&out, &k.sum, kept, sizeof kept, err,
                                                   sizeof err)) == TSC_EXIT_OK) {
    r->results_file = format == TSC_FORMAT_HDF5 ? "results.h5.partial" : "results.csv.partial";
    if (interrupted)
      (void)fprintf(stderr, "trishake replay: %s: the %zu samples received are in %s\n",
                    r->record, k.n, kept);
  }
  if (k.n == 0) {
    /* nothing to show */
  } else if (kept_rc != TSC_EXIT_OK) {
    tsc_replay_fail(r, "%s", err);
  } else {
    r->have_csv = true;
    /* The title says what shaped the picture: the scale and what bound it. */
    char title[1200], bound[64] = "";
    if (r->bound_actuator > 0) (void)snprintf(bound, sizeof bound, " of actuator %d", r->bound_actuator);
    const char *stem = r->subdir + 3; /* "01-I-ELC180": the file's name fits a title */
    if (strcmp(r->bound_by, "given") == 0)
      (void)snprintf(title, sizeof title, "%s, scale %.4g (given)", stem, r->scale);
    else
      (void)snprintf(title, sizeof title, "%s, scale %.4g (bounded by %s%s, margin %g)", stem,
                     r->scale, r->bound_by, bound, ctx->opts->record.margin);
    r->have_plots =
        tsc_plot_record(dir, title, k.s, k.n, &ctx->server.robot.limits, err, sizeof err) == 0;
    if (!r->have_plots && r->pass) tsc_replay_fail(r, "%s", err);
    if (k.meas) tsc_replay_measured_plot(k.meas, dir, title, r);
    if (have_spectra) {
      r->have_spectrum_plot = tsc_replay_spectra_plot(&spectra, "scaled record", "commanded", dir,
                                                      title, err, sizeof err) == 0;
      if (!r->have_spectrum_plot && r->pass) tsc_replay_fail(r, "%s", err);
    }
  }
  tsc_cli_doomed_file(NULL);
  free(k.s);
  if (k.meas) tsc_replay_measured_free(k.meas);
  return rc;
}

static void tsc__result_init(const tsc_replay_ctx *ctx, size_t index, const char *path,
                             tsc_replay_result *r) {
  memset(r, 0, sizeof *r);
  r->measured_file = "measured.csv";
  r->results_file = "results.csv"; /* bound_by stays NULL: not fitted (null in the report) */
  r->mode = ctx->opts->mode == trishake_MODE_RUN ? "run" : "predict";
  (void)snprintf(r->record, sizeof r->record, "%s", path);
  tsc__subdir_name(index, path, r->subdir, sizeof r->subdir);
  r->rate_hz = ctx->opts->profile.rate_hz;
}

void tsc_replay_not_replayed(const tsc_replay_ctx *ctx, size_t index, const char *path,
                             const char *why, tsc_replay_result *r) {
  tsc__result_init(ctx, index, path, r);
  tsc_replay_fail(r, "not replayed: %s", why);
}

static int tsc__replay_steps(tsc_replay_ctx *ctx, const char *path, tsc_replay_result *r) {
  const tsc_replay_opts *o = ctx->opts;
  tsc_replay_progress(ctx, path, 0.0);
  char dir[4096], err[512];
  if (tsc__make_subdir(ctx, r, dir, sizeof dir) != 0) return 0;

  tsr_record *disp = NULL;
  if (tsc_record_load(&o->record, path, &disp, err, sizeof err) != TSC_EXIT_OK) {
    tsc_replay_fail(r, "%s", err);
    return 0;
  }
  (void)snprintf(r->name, sizeof r->name, "%s", disp->name);
  tsc_profile_view v;
  if (tsc_record_view(&o->profile, disp, &v, err, sizeof err) != TSC_EXIT_OK) {
    tsr_record_free(disp);
    tsc_replay_fail(r, "%s", err);
    return 0;
  }
  /* A run gets the daemon's default ramp when it has none: fit with it
   * and send it, so that what is fitted is what is played. */
  if (o->mode == trishake_MODE_RUN && v.profile.ramp_s == 0)
    v.profile.ramp_s = tsk_run_ramp_s(&v.profile, v.rate_hz, ctx->server.default_ramp_s);
  r->duration_s = v.profile.duration_s;
  r->ramp_s = v.profile.ramp_s;
  r->loaded = true;
  tsc_record_motion m;
  if (tsc_record_motion_bind(&m, &o->record, disp, &ctx->model, &v, err, sizeof err) !=
      TSC_EXIT_OK) {
    tsc_replay_fail(r, "no fit: %s", err);
    return 0;
  }
  tsc__note_scale(&m, r);
  tsc__note_motion(&m, &v, r);
  const int rc = tsc__play(ctx, dir, &v, &m, r);
  tsc_record_motion_free(&m);
  return rc;
}

int tsc_replay_record(tsc_replay_ctx *ctx, const char *path, tsc_replay_result *r) {
  tsc__result_init(ctx, ctx->index, path, r);
  tsc__utc_now(r->started_utc, sizeof r->started_utc);
  const int rc = tsc__replay_steps(ctx, path, r);
  tsc__utc_now(r->ended_utc, sizeof r->ended_utc);
  return rc;
}
