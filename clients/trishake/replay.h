/*
 * trishake replay: a campaign of earthquake records through the daemon.
 * For each record: load and process it, fit it to the bench's robot (from
 * the daemon's ServerInfo), submit it (replay_submit.c, the one DDS step),
 * check what comes back, draw it, and go on; a failed record is reported,
 * never fatal. At the end report.csv and report.json in the output
 * directory (replay_report.c).
 */
#ifndef TSC_REPLAY_H
#define TSC_REPLAY_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "dds_cli.h"
#include "trishake/client_record.h"

#define TSC_REPLAY_DEFAULT_DIR "replay-report"

/* The command line. */
typedef struct tsc_replay_opts {
  tsc_profile_args profile; /* harmonics added to every record, rate, duration, ramp */
  tsc_record_args record;   /* processing and scaling; --record adds an input */
  tsc_dds_target target;
  trishake_Mode mode;
  const char *out_dir;
  double timeout_s; /* per record; < 0: 30 s + its duration */
  tsc_format_args format; /* of each record's results file */
  char command_line[2048];
  int help;
} tsc_replay_opts;

/* What the daemon says about the bench (its ServerInfo). */
typedef struct tsc_replay_server {
  tsk_robot robot; /* RobotDescription with its limits */
  char version[64]; /* the daemon's (ServerInfo.server_version) */
  double default_ramp_s;
  uint32_t max_record_samples; /* 0: the daemon plays no records */
  double stop_wait_s; /* an interrupted request's final status: abort ramp, lead, margin */
} tsc_replay_server;

/* One record's outcome: a row of the report. */
typedef struct tsc_replay_result {
  char record[1024];    /* the path as found */
  char name[96];        /* the record's own name (AT2 line 2, file name) */
  char subdir[160];     /* its directory under the output directory */
  char request_id[TSDC_ID_MAX];
  const char *mode;     /* "predict" or "run" */
  bool loaded;          /* the record was read: name, duration_s, ramp_s hold */
  double scale;         /* 0 until scaled */
  const char *bound_by; /* tsr_bound_name, "given" for --scale K, NULL before a fit */
  int bound_actuator;   /* 1..3, 0 when not an actuator's limit */
  double bound_ratio;   /* peak / limit of the bound at the scale */
  double duration_s, rate_hz, ramp_s;
  bool submitted;   /* a request was sent: request_id and samples hold */
  uint64_t samples; /* received */
  bool have_csv, have_plots; /* the results file and the PNGs were written */
  const char *results_file;  /* "results.csv" or "results.h5" */
  const char *measured_file; /* "measured.csv" or "measured.h5" (a run) */
  bool have_peaks;
  double peak_rho_m[3], peak_rhodot_mps[3], peak_tau_N[3];
  bool pass;
  char reason[512]; /* "" when passed */
  /* To reproduce the line: */
  bool have_motion;               /* the record was scaled: the peaks below hold */
  double pga_mps2, pgv_mps, pgd_m; /* the played record's peak |a|, |v|, |x| (x, y) */
  /* A run its table measured (measured_file has every executed sample): */
  bool have_tracking, have_measured_csv;
  double tracking_rms_m[3], tracking_peak_m[3]; /* of err = rho_cmd - rho per actuator */
  double achieved_pga_mps2; /* peak |(xddot, yddot)| the table measured */
  double target_pga_mps2;   /* the same of the commanded platform motion */
  bool have_psa_ratio;      /* every sample measured: the spectra compare */
  double psa_ratio_min, psa_ratio_max; /* achieved / commanded PSA, 5 %, 0.02-2 s, x and y */
  /* A prediction received whole: */
  bool have_psa_cmd_over_record;
  double psa_cmd_over_record_min, psa_cmd_over_record_max; /* commanded / scaled record's PSA */
  bool have_tracking_plot, have_spectrum_plot; /* tracking.png, spectrum.png */
  char started_utc[32], ended_utc[32]; /* "2026-12-17T09:30:00.123Z" */
} tsc_replay_result;

/* What every record of a campaign shares. */
typedef struct tsc_replay_ctx {
  const tsc_replay_opts *opts;
  tsdc_session *session;
  tsc_replay_server server;
  tsk_model model; /* of server.robot: the fit's robot is the bench's */
  bool progress;   /* stderr is a terminal */
  size_t index, count; /* record index (0-based) and total, for progress */
  int shown_permille;  /* what the bar shows, to redraw only on a change */
  const char *gone;    /* why the campaign ended early ("the daemon shut down"), or NULL */
} tsc_replay_ctx;

/* A record's line fails with this reason (printf), unless it already
 * failed: the caller checks r->pass where the first reason must stay. */
__attribute__((format(printf, 2, 3))) void tsc_replay_fail(tsc_replay_result *r,
                                                          const char *fmt, ...);

/* ------------------------------------------------------------- spectra */

/* The response spectra a replay compares (replay_spectra.c): 5 % damping,
 * periods log-spaced over 0.02 .. 2 s (model scale), x and y; a run's
 * achieved against its commanded platform acceleration, a prediction's
 * commanded against the scaled record's. */
enum { TSC_REPLAY_PSA_PERIODS = 60 };

typedef struct tsc_replay_spectra {
  double periods_s[TSC_REPLAY_PSA_PERIODS];
  double psa[2][2][TSC_REPLAY_PSA_PERIODS]; /* [reference, compared][x, y], m/s^2 */
} tsc_replay_spectra;

/* The periods into sp. */
void tsc_replay_spectra_init(tsc_replay_spectra *sp);
/* The PSA at sp's periods into out[x, y] of, each sampled at rate_hz:
 * the commanded platform acceleration of s[0 .. n-1] (n >= 3; the second
 * difference of the pose, 0 at the ends: the samples carry no
 * acceleration of the platform); a measured one, xy[2k], xy[2k + 1] of
 * sample k; the record of m as scaled (its spline's, no ramp, no
 * harmonics) over its own span. Return 0, or -1 with err (no memory, a
 * value not finite). */
int tsc_replay_psa_commanded(const tsc_replay_spectra *sp, const tsk_sample *s, size_t n,
                             double rate_hz, double out[2][TSC_REPLAY_PSA_PERIODS], char *err,
                             size_t err_size);
int tsc_replay_psa_measured(const tsc_replay_spectra *sp, const double *xy, size_t n,
                            double rate_hz, double out[2][TSC_REPLAY_PSA_PERIODS], char *err,
                            size_t err_size);
int tsc_replay_psa_record(const tsc_replay_spectra *sp, const tsc_record_motion *m,
                          double rate_hz, double out[2][TSC_REPLAY_PSA_PERIODS], char *err,
                          size_t err_size);
/* The range of compared / reference over the periods and axes where the
 * reference reaches 1 % of its largest. Returns false when it reaches
 * nothing (no motion: no ratio). */
bool tsc_replay_spectra_ratio(const tsc_replay_spectra *sp, double *min, double *max);
/* spectrum.png of sp into dir, the curves named. Returns 0, or -1 with err. */
int tsc_replay_spectra_plot(const tsc_replay_spectra *sp, const char *reference_name,
                            const char *compared_name, const char *dir, const char *title,
                            char *err, size_t err_size);
/* A prediction received whole (n rows): the scaled record's spectrum and
 * the commanded one into sp, their ratio range into r. Returns true when
 * the spectra hold (else r says why). */
bool tsc_replay_predicted_spectra(tsc_replay_spectra *sp, const tsc_record_motion *m,
                                  const tsk_sample *s, size_t n, double rate_hz,
                                  tsc_replay_result *r);

/* ------------------------------------------------------------- measured */

/* A run's measured side (replay_measured.c): measured.csv or .h5 from the
 * table's FeedbackBlocks, the tracking figures, the spectra of the
 * commanded and the achieved platform acceleration, and their pictures. */

typedef struct tsc_replay_measured {
  tsc_replay_ctx *ctx;
  const char *name; /* the record, for messages */
  tsc_measured *writer; /* DIR/measured.csv or .h5, its file */
  bool hdf5;
  bool failed;      /* said on stderr; the writer takes no more */
  double *ach;      /* the measured (xddot, yddot) of sample k at [2k], [2k + 1] */
  size_t ach_n;     /* room for this many samples */
  uint64_t ach_filled;
  bool have_psa;    /* the spectra below hold */
  tsc_replay_spectra spectra; /* [commanded, achieved] */
} tsc_replay_measured;

/* Opens DIR/measured.csv (or measured.h5, HDF5 with `compress` and
 * `meta`) for a run of n_samples. Returns 0, or -1 with err. */
int tsc_replay_measured_open(tsc_replay_measured *m, tsc_replay_ctx *ctx, const char *name,
                             const char *dir, size_t n_samples, tsc_format format, bool compress,
                             const tsc_file_meta *meta, char *err, size_t err_size);
/* The rows as they arrive (their commands), and each FeedbackBlock (the
 * feedback callback: non-zero stops the request, on a malformed block). */
void tsc_replay_measured_commands(tsc_replay_measured *m, const tsk_sample *s, size_t n);
int tsc_replay_measured_feedback(tsc_replay_measured *m, const trishake_FeedbackBlock *b);
/* After the request: the measured file kept when the table executed anything,
 * the tracking figures, PGAs and PSA ratios into r (s: the n commanded
 * rows); a gap fails the record. */
void tsc_replay_measured_finish(tsc_replay_measured *m, const tsk_sample *s, size_t n,
                                double rate_hz, tsc_replay_result *r);
/* tracking.png (from a measured CSV: gnuplot reads no HDF5) and
 * spectrum.png into dir, where their data holds. */
void tsc_replay_measured_plot(const tsc_replay_measured *m, const char *dir, const char *title,
                              tsc_replay_result *r);
void tsc_replay_measured_free(tsc_replay_measured *m);

/* ------------------------------------------------------------- inputs */

typedef struct tsc_replay_inputs {
  char **paths; /* owned */
  size_t n, cap;
} tsc_replay_inputs;

/* Adds `arg`: a file as it is, a directory as its *.AT2, *.DT2 and *.csv entries
 * (case-insensitive), sorted by name. A path that cannot be listed or
 * opened is still added, so that it fails as a record. Returns 0, or -1
 * when out of memory. */
int tsc_replay_inputs_add(tsc_replay_inputs *in, const char *arg);
void tsc_replay_inputs_free(tsc_replay_inputs *in);

/* ------------------------------------------------------------- records */

/* Replays record `path` (the ctx->index'th) into `res`; never stops the
 * campaign. Returns 0, or -1 on an error that should end it (the daemon is
 * gone or shut down: res and ctx->gone say so). */
int tsc_replay_record(tsc_replay_ctx *ctx, const char *path, tsc_replay_result *res);

/* Fills `res` for record `path` (the index'th) that was not replayed, and
 * why ("not replayed: WHY"). */
void tsc_replay_not_replayed(const tsc_replay_ctx *ctx, size_t index, const char *path,
                             const char *why, tsc_replay_result *res);

/* ------------------------------------------------------------- DDS */

/* Reads the bench's ServerInfo (the session has seen it: tsdc_wait_server).
 * Returns 0, or -1 with err. */
int tsc_replay_server_info(tsdc_session *s, tsc_replay_server *out, char *err, size_t err_size);

/* The one submission step: sends `profile` (harmonics, duration, ramp; its
 * source is not sent) with the samples of `disp` as ProfileRequest.record,
 * with base's mode, timeout, request id and stop flag (its profile, rate
 * and record are set here), and collects the results through `cb`. */
tsdc_outcome tsc_replay_submit(tsdc_session *s, const tsc_replay_server *server,
                               const tsdc_submit_opts *base, const tsc_profile_view *v,
                               const tsr_record *disp, const tsdc_callbacks *cb,
                               tsdc_submit_result *res, char *err, size_t err_size);

/* ------------------------------------------------------------- progress */

/* "\r[#####-----] 2/5 I-ELC180.AT2 41%" on stderr when ctx->progress. */
void tsc_replay_progress(tsc_replay_ctx *ctx, const char *name, double record_fraction);
/* Ends the bar's line. */
void tsc_replay_progress_done(tsc_replay_ctx *ctx);

/* ------------------------------------------------------------- report */

/* Writes DIR/report.csv and DIR/report.json (jansson). Returns 0, or -1
 * with err. */
int tsc_replay_report_write(const tsc_replay_ctx *ctx, const tsc_replay_result *res, size_t n,
                            char *err, size_t err_size);

#endif
