/* trishake submit: send a profile to a daemon (predict or run), write what
 * comes back as the same CSV as `trishake predict`. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "replay.h" /* the record's one submission step, shared with replay */
#include "trishake/measured.h"

static const char *const cmd = "submit";

enum { OPT_MODE = TSC_DDS_OPT_FIRST_FREE, OPT_TIMEOUT, OPT_REQUEST_ID, OPT_MEASURED };

static const char help[] =
    "usage: trishake submit [--profile NAME] [--x SPEC]... [--y SPEC]... [--theta SPEC]...\n"
    "                       [--rate HZ] [--duration S] [--ramp S] [--mode predict|run]\n"
    "                       [--bench ID] [--domain N] [--secure DIR] [--timeout S] [--request-id ID]\n"
    "                       [--record FILE [record options]] [--out FILE|-] [--format csv|hdf5]\n"
    "                       [--measured FILE|-]\n"
    "\n"
    "Sends a profile to the trishake daemon serving --bench and writes the commands\n"
    "and forces it returns, one CSV row per sample, exactly as `trishake predict`\n"
    "writes them. --mode predict (default) computes as fast as this client reads;\n"
    "--mode run drives the bench in real time (a run without --ramp gets the\n"
    "server's default ramp, and says so). Progress on stderr when it is a terminal.\n"
    "\n" TSC_PROFILE_HELP "\n" TSC_RECORD_HELP
    "  (--scale auto fits to the robot and limits of the daemon's ServerInfo)\n\n"
    "Other options:\n"
    "  --mode MODE       predict or run (default predict)\n" TSC_DDS_HELP
    "  --timeout S       give up after S seconds (default: 30 + the duration)\n"
    "  --request-id ID   use this request id (default: a fresh unique one)\n"
    "  -o, --out FILE    the samples (FILE.tmp renamed when complete); '-' = stdout\n"
    TSC_FORMAT_HELP
    "  --measured FILE   (--mode run) what the bench's table measured, one CSV row per\n"
    "                    executed sample in sample order ('-': stdout, if --out is a\n"
    "                    file), HDF5 with --format hdf5 or a FILE ending in .h5 or\n"
    "                    .hdf5 (without --format each file's name decides); see below\n"
    "  -h, --help        this help\n"
    "\n"
    "--measured FILE: from the table's FeedbackBlocks of this run, the columns\n"
    "  " TSC_MEASURED_CSV_HEADER
    "  SI, every double the shortest decimal that reads back to the same bits,\n"
    "  t_s = sample / rate; rho_cmd the command of the sample, err = rho_cmd - rho\n"
    "  (as the table computed it), force applied, tau_ff the feedforward it used,\n"
    "  the platform's accelerations, pose by forward displacement, late_us its\n"
    "  execution against its due time. Blocks the table numbered but that never\n"
    "  came are said on stderr (samples A..B are not in the file) and counted, never\n"
    "  left out in silence. Written when the table executed anything, also when the\n"
    "  run failed (a table fault: what it did up to its stop); the exit status is\n"
    "  the run's. Then the tracking summary (RMS and peak error, peak force, peak\n"
    "  acceleration) on stderr. As HDF5: one dataset per quantity, the vectors\n"
    "  [n, 3] by actuator (t_s, sample, rho_cmd_m, rho_m, err_m, force_N, tau_ff_N,\n"
    "  rhodot_mps, xddot_mps2, yddot_mps2, thetaddot_radps2, x_m, y_m, theta_rad,\n"
    "  late_us), the same values, units as attributes; the run, the gaps and the\n"
    "  tracking figures as attributes of the file (complete = 1: the last block\n"
    "  came and none was missing).\n"
    "\n"
    "SIGINT or SIGTERM aborts the request on the server, waits for its final status\n"
    "(the abort ramp and a margin), keeps what was received as FILE.partial and exits\n"
    "6; a second signal exits at once (130, 143) and removes FILE.tmp.\n"
    "\n"
    "Exit status: 0 done, 1 error (lost data, I/O), 2 bad input, 3 a predict broke a\n"
    "limit (written in full), 5 rejected by the server (its reason on stderr),\n"
    "6 aborted or failed on the server (a run also when its table stopped itself:\n"
    "TRACKING, SATURATION, STROKE_END, UNDERRUN, TABLE_FAULT, SERVER_LOST; its\n"
    "feedback stopped: TABLE_LOST; or no ready table: NO_TABLE, nothing sent), or\n"
    "interrupted, 7 timed out or the server was lost, 130/143 a second SIGINT/SIGTERM.\n";

typedef struct opts {
  tsc_profile_args profile;
  tsc_record_args record;
  tsc_dds_target target;
  trishake_Mode mode;
  double timeout_s; /* < 0: default */
  const char *request_id;
  const char *out_path;
  const char *measured_path; /* --measured, NULL: none */
  tsc_format_args format;
  char command_line[2048]; /* for the HDF5 file's request attribute */
  int help;
} opts;

static int parse(opts *o, int argc, char **argv) {
  static const struct option longopts[] = {
      TSC_PROFILE_LONG_OPTIONS,
      TSC_RECORD_LONG_OPTIONS,
      TSC_DDS_LONG_OPTIONS,
      TSC_FORMAT_LONG_OPTIONS,
      {"mode", required_argument, NULL, OPT_MODE},
      {"timeout", required_argument, NULL, OPT_TIMEOUT},
      {"request-id", required_argument, NULL, OPT_REQUEST_ID},
      {"measured", required_argument, NULL, OPT_MEASURED},
      {"out", required_argument, NULL, 'o'},
      {"help", no_argument, NULL, 'h'},
      {NULL, 0, NULL, 0},
  };
  int c;
  while ((c = tsc_dds_getopt(&o->target, cmd, argc, argv, ":ho:", longopts)) != -1) {
    switch (c) {
    case TSC_DDS_OPT_BAD:
      return TSC_EXIT_USAGE;
    case 'h':
      o->help = 1;
      break;
    case 'o':
      o->out_path = optarg;
      break;
    case OPT_MODE:
      if (strcmp(optarg, "predict") == 0)
        o->mode = trishake_MODE_PREDICT;
      else if (strcmp(optarg, "run") == 0)
        o->mode = trishake_MODE_RUN;
      else {
        tsc_cli_error(cmd, "--mode: must be predict or run, got '%s'", optarg);
        return TSC_EXIT_USAGE;
      }
      break;
    case OPT_TIMEOUT:
      if (tsc_dds_parse_seconds(cmd, "--timeout", optarg, 0.001, &o->timeout_s) < 0)
        return TSC_EXIT_USAGE;
      break;
    case OPT_REQUEST_ID:
      if (!optarg[0] || strlen(optarg) >= TSDC_ID_MAX) {
        tsc_cli_error(cmd, "--request-id: must be 1 to %d bytes", TSDC_ID_MAX - 1);
        return TSC_EXIT_USAGE;
      }
      o->request_id = optarg;
      break;
    case OPT_MEASURED:
      if (!optarg[0]) {
        tsc_cli_error(cmd, "--measured: needs a file name (or '-')");
        return TSC_EXIT_USAGE;
      }
      o->measured_path = optarg;
      break;
    case '?':
    case ':':
      return tsc_cli_bad_option(cmd, c, argv);
    case TSC_OPT_FORMAT:
    case TSC_OPT_COMPRESS:
      if (tsc_cli_format_opt(cmd, &o->format, c, optarg) < 0) return TSC_EXIT_USAGE;
      break;
    default: {
      int st = tsc_cli_motion_opt(cmd, &o->profile, &o->record, c, optarg);
      if (st != TSC_EXIT_OK) return st;
    }
    }
  }
  if (tsc_dds_no_operands(cmd, argc, argv) != TSC_EXIT_OK)
    return TSC_EXIT_USAGE;
  if (o->measured_path && o->mode != trishake_MODE_RUN) {
    tsc_cli_error(cmd, "--measured: only with --mode run (a prediction moves no table)");
    return TSC_EXIT_USAGE;
  }
  const bool out_stdout = !o->out_path || strcmp(o->out_path, "-") == 0;
  if (o->measured_path && strcmp(o->measured_path, "-") == 0 && out_stdout) {
    tsc_cli_error(cmd, "--measured -: stdout already takes the samples; give --out FILE");
    return TSC_EXIT_USAGE;
  }
  if (o->measured_path && strcmp(o->measured_path, "-") == 0 &&
      tsc_format_for(&o->format, o->measured_path) == TSC_FORMAT_HDF5) {
    tsc_cli_error(cmd, "--measured -: an HDF5 file cannot go to stdout; give --measured FILE");
    return TSC_EXIT_USAGE;
  }
  if (o->measured_path && o->out_path && strcmp(o->measured_path, o->out_path) == 0) {
    tsc_cli_error(cmd, "--measured and --out name the same file");
    return TSC_EXIT_USAGE;
  }
  return TSC_EXIT_OK;
}

/* What the callbacks write into. */
typedef struct sink {
  tsc_sample_file *out;
  bool io_error, progress, ramp_told;
  uint64_t rows, total;
  const char *state;
  tsk_limits limits;   /* the bench's, from its ServerInfo */
  tsk_model model;     /* of the bench's robot: the rows' singularity margins */
  bool have_model;
  tsk_summary summary; /* of the rows received: predict's summary, the HDF5 file's */
  tsc_measured *measured; /* --measured: its writer, NULL: none */
  bool measured_failed;   /* said on stderr */
} sink;

/* A line on stderr that the progress line does not swallow. */
static void say(const sink *k, const char *what, const char *text) {
  fprintf(stderr, "%strishake %s: %s: %s\n", k->progress ? "\r" : "", cmd, what, text);
}

static int on_feedback(void *ctx, const trishake_FeedbackBlock *b) {
  sink *k = ctx;
  if (!k->measured || k->measured_failed) return 0;
  const tsc_feedback_view v = tsc_dds_feedback_view(b);
  char note[512];
  const int rc = tsc_measured_feedback(k->measured, &v, note, sizeof note);
  if (rc != 0) say(k, "--measured", note);
  if (rc < 0) k->measured_failed = true;
  return rc < 0 ? -1 : 0;
}

static int on_rows(void *ctx, const tsk_sample *s, size_t n) {
  sink *k = ctx;
  if (tsc_sample_file_write(k->out, s, n) != 0) {
    k->io_error = true;
    return -1;
  }
  char err[256];
  if (k->measured && !k->measured_failed &&
      tsc_measured_commands(k->measured, s, n, err, sizeof err) != 0) {
    say(k, "--measured", err);
    k->measured_failed = true;
    return -1;
  }
  k->rows += n;
  /* The wire carries no singularity margins: they follow from each pose,
   * computed as predict's kernel computes them (the same doubles, so the
   * same peaks at the same times). */
  for (size_t i = 0; i < n; i++) {
    tsk_sample x = s[i];
    double c[3], cond;
    if (k->have_model && tsk_pose_margins(&k->model, x.p, c, &cond, NULL) == TSK_OK) {
      memcpy(x.cos_phi_a, c, sizeof x.cos_phi_a);
      x.cond_h = cond;
    }
    tsk_summary_add(&k->summary, &k->limits, &x);
  }
  if (k->progress)
    fprintf(stderr, "\r%s: %llu/%llu samples  %-12s", cmd, (unsigned long long)k->rows,
            (unsigned long long)k->total, k->state);
  return 0;
}

static void on_status(void *ctx, const trishake_RequestStatus *st) {
  sink *k = ctx;
  k->total = st->samples_total;
  k->state = tsw_state_name(st->state) + 4; /* "REQ_DONE" -> "DONE" */
  /* Said when the request is taken, not after the run (nor for a rejection). */
  if (st->server_ramp && !k->ramp_told && st->state != trishake_REQ_REJECTED) {
    fprintf(stderr, "%strishake %s: the server applied its default ramp of %g s\n",
            k->progress ? "\r" : "", cmd, st->ramp_s);
    k->ramp_told = true;
  }
  if (k->progress)
    fprintf(stderr, "\r%s: %llu/%llu samples  %-12s", cmd, (unsigned long long)k->rows,
            (unsigned long long)k->total, k->state);
}

/* Reports the end and returns the exit status. `written`: where the CSV
 * went, NULL when none was kept. */
static int report(tsdc_outcome oc, const tsdc_submit_result *res, const sink *k, const char *err,
                  const char *written, double rate_hz) {
  if (k->progress) fputc('\n', stderr);
  if (written && k->rows > 0) {
    fprintf(stderr, "trishake %s: %s: %llu samples written to %s\n", cmd, res->request_id,
            (unsigned long long)k->rows, written);
    (void)tsc_summary_print(stderr, &k->summary, &k->limits, rate_hz);
  }
  switch (oc) {
  case TSDC_OK:
    if (res->message[0])
      fprintf(stderr, "trishake %s: %s: %s\n", cmd, res->request_id, res->message);
    return res->n_violations > 0 ? TSC_EXIT_LIMIT : TSC_EXIT_OK;
  case TSDC_REJECTED:
  case TSDC_ABORTED:
    if (!res->request_id[0]) { /* refused before anything was sent: err says why */
      tsc_cli_error(cmd, "%s", err);
      return tsc_dds_exit(oc);
    }
    tsc_cli_error(cmd, "%s %s (%s): %s", res->request_id, tsw_state_name(res->state) + 4,
                  tsw_reason_name(res->reason) + 7, res->message);
    if (res->reason == trishake_REASON_NO_TABLE)
      tsc_cli_error(cmd, "nothing was sent: start trishake-table for the bench (trishake status "
                         "lists the tables), or run the daemon with --table none");
    return tsc_dds_exit(oc);
  case TSDC_TIMEOUT:
  case TSDC_ERROR:
    tsc_cli_error(cmd, "%s: %s", res->request_id[0] ? res->request_id : "request",
                  k->io_error ? "writing the output failed" : err);
    break;
  }
  return tsc_dds_exit(oc);
}

/* Fits `disp` to the daemon's robot (taking it over) and binds it to v. */
static int bind_record(const opts *o, tsr_record *disp, tsc_profile_view *v,
                       tsc_record_motion *m, const tsc_replay_server *server) {
  char err[512];
  tsk_model model;
  tsk_diag diag = {{0}};
  int st = TSC_EXIT_OK;
  if (tsk_model_init(&model, &server->robot, &diag) != TSK_OK) {
    tsc_cli_error(cmd, "%s", diag.msg);
    tsr_record_free(disp);
    return TSC_EXIT_ERROR;
  }
  st = tsc_record_motion_bind(m, &o->record, disp, &model, v, err, sizeof err);
  if (st != TSC_EXIT_OK) {
    tsc_cli_error(cmd, "%s", err);
    return st;
  }
  tsc_record_describe_scale(m, err, sizeof err);
  fprintf(stderr, "trishake %s: %s: %s\n", cmd, o->record.path, err);
  return TSC_EXIT_OK;
}

/* Says where the samples of an interrupted request went; returns its exit
 * status (6, or 1 when even that failed). */
static int keep_partial(tsc_sample_file *out, const sink *k, const tsdc_submit_result *res,
                        const char *why) {
  if (k->progress) fputc('\n', stderr);
  const char *sig = tsc_cli_signal_name(tsc_cli_stop_signal());
  char end[256];
  if (res->final_seen)
    (void)snprintf(end, sizeof end, "%s (%s)", tsw_state_name(res->state) + 4,
                   tsw_reason_name(res->reason) + 7);
  else
    (void)snprintf(end, sizeof end, "%s", why);
  if (k->rows == 0) {
    tsc_sample_file_discard(out);
    tsc_cli_error(cmd, "%s: interrupted by %s: %s; no samples received, no file written",
                  res->request_id[0] ? res->request_id : "request", sig, end);
    return TSC_EXIT_ABORTED;
  }
  char kept[4200], err[512];
  if (tsc_sample_file_keep_partial(out, &k->summary, kept, sizeof kept, err, sizeof err) !=
      TSC_EXIT_OK) {
    tsc_cli_error(cmd, "%s", err);
    return TSC_EXIT_ERROR;
  }
  tsc_cli_error(cmd, "%s: interrupted by %s: %s; the %llu samples received are in %s",
                res->request_id, sig, end, (unsigned long long)k->rows, kept);
  return TSC_EXIT_ABORTED;
}

/* --measured: writes what still waits, says what was written and what
 * was missing, keeps the file when the table executed anything. Returns
 * 0, or -1 when the file could not be written (said). */
static int finish_measured(sink *k, const tsdc_submit_result *res) {
  tsc_measured_stats st;
  char err[512];
  int rc = tsc_measured_finish(k->measured, &st, err, sizeof err);
  if (rc != 0 || k->measured_failed || st.rows == 0) {
    tsc_measured_free(k->measured); /* removes the file */
    k->measured = NULL;
    if (rc != 0) say(k, "--measured", err);
    if (rc == 0 && !k->measured_failed)
      say(k, res->request_id,
          "no feedback from a table (none on the bench, or the daemon runs --table none): no "
          "measured file written");
    return rc != 0 || k->measured_failed ? -1 : 0;
  }
  char where[1024];
  snprintf(where, sizeof where, "%s", tsc_measured_name(k->measured));
  rc = tsc_measured_commit(k->measured, err, sizeof err);
  tsc_measured_free(k->measured);
  k->measured = NULL;
  if (rc != TSC_EXIT_OK) {
    say(k, "--measured", err);
    return -1;
  }
  char text[1400];
  snprintf(text, sizeof text, "%llu measured samples written to %s", (unsigned long long)st.rows,
           where);
  say(k, res->request_id, text);
  if (st.gap_blocks > 0) {
    snprintf(text, sizeof text, "%llu feedback blocks (%llu samples) never came: not in %s",
             (unsigned long long)st.gap_blocks, (unsigned long long)st.gap_samples, where);
    say(k, "--measured", text);
  }
  if (st.from_error > 0) {
    snprintf(text, sizeof text, "%llu samples had no command of theirs: rho_cmd is rho + err",
             (unsigned long long)st.from_error);
    say(k, "--measured", text);
  }
  if (!st.last_seen) {
    snprintf(text, sizeof text,
             "the table's last feedback block never came (it stopped, or it was lost): %s "
             "ends at sample %llu",
             where, (unsigned long long)(st.next_sample ? st.next_sample - 1 : 0));
    say(k, "--measured", text);
  }
  return 0;
}

static int submit(opts *o, tsc_profile_view *v, tsr_record *disp) {
  tsdc_session s;
  int st = tsc_dds_open(cmd, &o->target,
                        TSDC_USE_SUBMIT | TSDC_USE_CONTROL |
                            (o->measured_path ? TSDC_USE_FEEDBACK : 0),
                        &s);
  if (st != TSC_EXIT_OK) {
    tsr_record_free(disp);
    return st;
  }
  double timeout = o->timeout_s >= 0 ? o->timeout_s : 30.0 + v->profile.duration_s;
  double t0 = tsdc_now_s();
  char err[1536] = "";
  tsdc_server_info info;
  tsdc_outcome oc = tsdc_wait_server(&s, timeout < 10 ? timeout : 10, &info, err, sizeof err);
  if (oc != TSDC_OK) {
    tsc_cli_error(cmd, "%s", err);
    tsdc_session_close(&s);
    tsr_record_free(disp);
    return tsc_dds_exit(oc);
  }
  /* The table's feedback is volatile: subscribed before the table moves, or
   * its first blocks are lost (seen: block 0 of a run, when the table
   * answered before this reader had matched it). No table: the run goes
   * on, and the end says no feedback came. */
  if (o->measured_path && !tsdc_wait_feedback(&s, timeout < 3 ? timeout : 3))
    tsc_cli_error(cmd, "--measured: no table's feedback writer matched; submitting anyway");
  tsc_record_motion motion = {0};
  tsc_replay_server server;
  if (tsc_replay_server_info(&s, &server, err, sizeof err) != 0) {
    tsc_cli_error(cmd, "%s", err);
    tsdc_session_close(&s);
    tsr_record_free(disp);
    return TSC_EXIT_ERROR;
  }
  if (disp && (st = bind_record(o, disp, v, &motion, &server)) != TSC_EXIT_OK) {
    tsdc_session_close(&s);
    return st;
  }
  char request_id[TSDC_ID_MAX];
  if (o->request_id)
    (void)snprintf(request_id, sizeof request_id, "%s", o->request_id);
  else
    tsdc_make_id(&s, request_id, sizeof request_id);
  char robot_json[4096];
  tsc_cli_robot_json(&server.robot, robot_json, sizeof robot_json);
  const tsc_file_meta meta = {.program = "trishake submit",
                              .version = TRISHAKE_VERSION,
                              .robot_json = robot_json,
                              .limits = &info.limits,
                              .request_id = request_id,
                              .request = o->command_line,
                              .rate_hz = v->rate_hz,
                              .n_samples = v->n_samples};
  tsc_sample_file out;
  st = tsc_sample_file_open(&out, o->out_path, tsc_format_for(&o->format, o->out_path),
                            o->format.compress, &meta, err, sizeof err);
  if (st != TSC_EXIT_OK) {
    tsc_cli_error(cmd, "%s", err);
    tsdc_session_close(&s);
    tsc_record_motion_free(&motion);
    return st;
  }
  tsc_cli_doomed_file(out.out.tmp_path);
  sink k = {.out = &out,
            .progress = isatty(STDERR_FILENO) != 0,
            .state = "SUBMITTED",
            .limits = info.limits};
  tsk_summary_init(&k.summary);
  if (o->measured_path) {
    st = tsc_measured_open_file(&k.measured, o->measured_path,
                                tsc_format_for(&o->format, o->measured_path),
                                o->format.compress, &meta, v->rate_hz, err, sizeof err);
    if (st != TSC_EXIT_OK) {
      tsc_cli_error(cmd, "--measured: %s", err);
      tsc_sample_file_discard(&out);
      tsc_cli_doomed_file(NULL);
      tsdc_session_close(&s);
      tsc_record_motion_free(&motion);
      return st;
    }
  }
  tsc_replay_server bench;
  k.have_model = tsc_replay_server_info(&s, &bench, err, sizeof err) == 0 &&
                 tsk_model_init(&k.model, &bench.robot, NULL) == TSK_OK;
  tsdc_callbacks cb = {.rows = on_rows, .status = on_status,
                       .feedback = o->measured_path ? on_feedback : NULL, .ctx = &k};
  /* Stopping: the abort ramp, the samples already published ahead of the
   * bench (the lead) and a margin for the last blocks and the status. */
  tsdc_submit_opts so = {.mode = o->mode,
                         .profile = &v->profile,
                         .rate_hz = v->rate_hz,
                         .timeout_s = timeout - (tsdc_now_s() - t0),
                         .request_id = request_id,
                         .stop = &tsc_cli_stop,
                         .stop_wait_s = info.abort_ramp_s + info.lead_time_s + 1.0,
                         /* The daemon takes a second of feedback silence as the
                          * table lost: no later block can follow. */
                         .feedback_wait_s = 1.0};
  tsdc_submit_result res;
  oc = motion.disp ? tsc_replay_submit(&s, &server, &so, v, motion.disp, &cb, &res, err,
                                        sizeof err)
                   : tsdc_submit(&s, &so, &cb, &res, err, sizeof err);
  tsdc_session_close(&s);
  tsc_record_motion_free(&motion);
  /* What the table measured is kept whatever the end: a fault's feedback,
   * up to the stop, is what the engineer needs to see. */
  const bool measured_bad = k.measured && finish_measured(&k, &res) != 0;
  if ((o->measured_path || res.summary.measured_samples > 0) && !measured_bad)
    (void)tsc_tracking_print(stderr, "", &(tsc_tracking){
        .measured_samples = res.summary.measured_samples,
        .rms_m = {res.summary.tracking_rms_m[0], res.summary.tracking_rms_m[1],
                  res.summary.tracking_rms_m[2]},
        .peak_m = {res.summary.tracking_peak_m[0], res.summary.tracking_peak_m[1],
                   res.summary.tracking_peak_m[2]},
        .force_peak_N = {res.summary.peak_force_applied_N[0], res.summary.peak_force_applied_N[1],
                         res.summary.peak_force_applied_N[2]},
        .accel_peak_mps2 = res.summary.peak_accel_achieved_mps2});
  if (res.interrupted && oc != TSDC_OK) {
    st = keep_partial(&out, &k, &res, err);
    tsc_cli_doomed_file(NULL);
    return st;
  }
  /* Only a complete answer becomes the output file: anything else would
   * look like a result and is not one. An aborted run that ramped down is
   * complete: its rows are what the bench did, down to rest. */
  const bool keep = oc == TSDC_OK || (oc == TSDC_ABORTED && res.complete);
  if (keep) {
    st = tsc_sample_file_commit(&out, &k.summary, err, sizeof err);
    tsc_cli_doomed_file(NULL);
    if (st != TSC_EXIT_OK) {
      tsc_cli_error(cmd, "%s", err);
      return st;
    }
  } else {
    tsc_sample_file_discard(&out);
    tsc_cli_doomed_file(NULL);
  }
  const char *where = !o->out_path || strcmp(o->out_path, "-") == 0 ? "stdout" : o->out_path;
  st = report(oc, &res, &k, err, keep ? where : NULL, v->rate_hz);
  return measured_bad && st == TSC_EXIT_OK ? TSC_EXIT_ERROR : st;
}

int tsc_cmd_submit(int argc, char **argv) {
  opts o = {.mode = trishake_MODE_PREDICT, .timeout_s = -1};
  tsc_profile_args_init(&o.profile);
  tsc_record_args_init(&o.record);
  tsc_dds_target_init(&o.target);
  int st = parse(&o, argc, argv);
  tsc_cli_command_line(argc, argv, o.command_line, sizeof o.command_line);
  tsc_cli_catch_signals();
  if (st == TSC_EXIT_OK && o.help) {
    st = fputs(help, stdout) < 0 ? TSC_EXIT_ERROR : TSC_EXIT_OK;
  } else if (st == TSC_EXIT_OK) {
    tsc_profile_view view;
    char err[512];
    tsr_record *disp = NULL; /* submit takes it over */
    if (o.record.path)
      st = tsc_record_load(&o.record, o.record.path, &disp, err, sizeof err);
    if (st == TSC_EXIT_OK)
      st = tsc_record_view(&o.profile, disp, &view, err, sizeof err);
    if (st != TSC_EXIT_OK) {
      tsc_cli_error(cmd, "%s", err);
      tsr_record_free(disp);
    } else {
      st = submit(&o, &view, disp);
    }
  }
  tsc_profile_args_free(&o.profile);
  return st;
}
