/* trishake replay: earthquake records through the daemon, one after the
 * other, each fitted to the bench; a report at the end. */
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "replay.h"

static const char *const tsc__replay_cmd = "replay";

static char tsc__foreign[4200]; /* tsc__prepare_out: the first entry not of a report */

enum { TSC__RP_MODE = TSC_DDS_OPT_FIRST_FREE, TSC__RP_TIMEOUT };

static const char tsc__replay_help[] =
    "usage: trishake replay [--mode predict|run] [--out DIR] [--domain N] [--bench ID]\n"
    "                       [--secure DIR] [record options] [profile options] FILE_OR_DIR...\n"
    "\n"
    "Replays earthquake records through the trishake daemon serving --bench. Each\n"
    "FILE is a PEER .AT2/.DT2 or CSV record; each DIR stands for its *.AT2, *.DT2\n"
    "and *.csv files in name order. For every record: read it, process an acceleration to a\n"
    "displacement at rest, apply --lambda, fit its amplitude to the bench's robot and\n"
    "limits as the daemon describes them (--scale auto), submit it (--mode predict,\n"
    "the default, or run to drive the bench), check what comes back (complete, every\n"
    "limit kept, at rest at both ends), and draw it. A record that fails is reported\n"
    "and the campaign goes on. Progress on stderr when it is a terminal.\n"
    "\n"
    "The report, in DIR (default ./" TSC_REPLAY_DEFAULT_DIR "): report.csv and report.json, one\n"
    "row or object per record (record, scale, bound_by, peak_rho_m, peak_rhodot_mps,\n"
    "peak_tau_N, pass, reason, ...), and per record a directory NN-NAME with\n"
    "results.csv (as `trishake predict --record FILE --scale <scale>` writes it;\n"
    "results.h5 with --format hdf5), ground.png, rho.png and tau.png, and\n"
    "spectrum.png: a prediction's 5 %-damped response spectrum (0.02-2 s) of what it\n"
    "commands against the scaled record's (psa_cmd_over_record_min and _max), a run's\n"
    "of what its table achieved against what it commanded (psa_ratio_min and _max).\n"
    "A run adds measured.csv (measured.h5 with --format hdf5: as `trishake submit\n"
    "--measured` writes it) and tracking.png (drawn from either).\n"
    "\n"
    "Record options:\n"
    "  --record FILE     one more record (like a FILE argument)\n" TSC_RECORD_OPTIONS_HELP
    "\n" TSC_PROFILE_HELP "  (--duration defaults to each record's length; a run without\n"
    "  --ramp gets the daemon's default ramp, used by the fit too)\n"
    "\n"
    "Other options:\n"
    "  --mode MODE       predict or run (default predict)\n" TSC_DDS_HELP
    "  --timeout S       per record (default: 30 + its duration)\n"
    "  -o, --out DIR     the report's directory (created; default ./" TSC_REPLAY_DEFAULT_DIR "); a\n"
    "                    previous report there is replaced whole, other files refuse it\n"
    "  --format F        csv (default) or hdf5: each record's results file and a\n"
    "                    run's measured file\n"
    "  --compress        HDF5: deflate the datasets\n"
    "  -h, --help        this help\n"
    "\n"
    "SIGINT or SIGTERM aborts the record being played on the server, keeps what it\n"
    "received as results.csv.partial, lists the records left as not replayed, writes\n"
    "the report and exits 6; a second signal exits at once (130, 143).\n"
    "\n"
    "Exit status: 0 every record passed, 1 error (the report could not be written),\n"
    "2 bad input (no record given), 3 the report is complete but a record failed,\n"
    "6 interrupted, 7 no daemon for the bench, or it went away or shut down during the\n"
    "campaign (the report lists the records not replayed as failed).\n";

static int tsc__replay_mode(tsc_replay_opts *o, const char *arg) {
  if (strcmp(arg, "predict") == 0)
    o->mode = trishake_MODE_PREDICT;
  else if (strcmp(arg, "run") == 0)
    o->mode = trishake_MODE_RUN;
  else {
    tsc_cli_error(tsc__replay_cmd, "--mode: must be predict or run, got '%s'", arg);
    return TSC_EXIT_USAGE;
  }
  return TSC_EXIT_OK;
}

static int tsc__replay_parse(tsc_replay_opts *o, tsc_replay_inputs *in, int argc, char **argv) {
  static const struct option longopts[] = {
      TSC_PROFILE_LONG_OPTIONS,
      TSC_RECORD_LONG_OPTIONS,
      TSC_DDS_LONG_OPTIONS,
      TSC_FORMAT_LONG_OPTIONS,
      {"mode", required_argument, NULL, TSC__RP_MODE},
      {"timeout", required_argument, NULL, TSC__RP_TIMEOUT},
      {"out", required_argument, NULL, 'o'},
      {"help", no_argument, NULL, 'h'},
      {NULL, 0, NULL, 0},
  };
  int c, st = TSC_EXIT_OK;
  while (st == TSC_EXIT_OK &&
         (c = tsc_dds_getopt(&o->target, tsc__replay_cmd, argc, argv, ":ho:", longopts)) != -1) {
    if (c == TSC_DDS_OPT_BAD) {
      st = TSC_EXIT_USAGE;
    } else if (c == 'h') {
      o->help = 1;
    } else if (c == 'o') {
      o->out_dir = optarg;
    } else if (c == TSC__RP_MODE) {
      st = tsc__replay_mode(o, optarg);
    } else if (c == TSC__RP_TIMEOUT) {
      if (tsc_dds_parse_seconds(tsc__replay_cmd, "--timeout", optarg, 0.001, &o->timeout_s) < 0)
        st = TSC_EXIT_USAGE;
    } else if (c == TSC_OPT_RECORD) {
      st = tsc_replay_inputs_add(in, optarg) == 0 ? TSC_EXIT_OK : TSC_EXIT_ERROR;
    } else if (c == TSC_OPT_FORMAT || c == TSC_OPT_COMPRESS) {
      if (tsc_cli_format_opt(tsc__replay_cmd, &o->format, c, optarg) < 0) st = TSC_EXIT_USAGE;
    } else if (c == '?' || c == ':') {
      st = tsc_cli_bad_option(tsc__replay_cmd, c, argv);
    } else {
      st = tsc_cli_motion_opt(tsc__replay_cmd, &o->profile, &o->record, c, optarg);
    }
  }
  for (int i = optind; st == TSC_EXIT_OK && i < argc; i++)
    if (tsc_replay_inputs_add(in, argv[i]) != 0) st = TSC_EXIT_ERROR;
  if (st == TSC_EXIT_ERROR) tsc_cli_error(tsc__replay_cmd, "out of memory");
  if (st == TSC_EXIT_OK && !o->help && in->n == 0) {
    tsc_cli_error(tsc__replay_cmd,
                  "no records: give FILE_OR_DIR... (directories: *.AT2, *.DT2, *.csv)");
    st = TSC_EXIT_USAGE;
  }
  return st;
}

/* Connects and learns the bench: robot, limits, default ramp. */
static int tsc__replay_connect(tsc_replay_ctx *ctx, tsdc_session *s) {
  /* A run reads what its table measured (FeedbackBlock) too. */
  int st = tsc_dds_open(tsc__replay_cmd, &ctx->opts->target,
                        TSDC_USE_SUBMIT | TSDC_USE_CONTROL |
                            (ctx->opts->mode == trishake_MODE_RUN ? TSDC_USE_FEEDBACK : 0),
                        s);
  if (st != TSC_EXIT_OK) return st;
  char err[1536] = "";
  /* Discovery takes milliseconds; a daemon absent for 10 s (or --timeout)
   * is not coming. */
  const double t = ctx->opts->timeout_s;
  tsdc_server_info info;
  const tsdc_outcome oc = tsdc_wait_server(s, t >= 0 && t < 10.0 ? t : 10.0, &info, err, sizeof err);
  if (oc == TSDC_OK && tsc_replay_server_info(s, &ctx->server, err, sizeof err) != 0)
    st = TSC_EXIT_TIMEOUT;
  else if (oc != TSDC_OK)
    st = tsc_dds_exit(oc);
  ctx->server.stop_wait_s = oc == TSDC_OK ? info.abort_ramp_s + info.lead_time_s + 1.0 : 0;
  /* A run's table feedback is volatile: subscribed before the table moves
   * (tsdc_wait_feedback); with no table the report says none came. */
  if (st == TSC_EXIT_OK && ctx->opts->mode == trishake_MODE_RUN && !tsdc_wait_feedback(s, 3.0))
    tsc_cli_error(tsc__replay_cmd, "no table's feedback writer matched; replaying anyway");
  tsk_diag diag = {{0}};
  if (st == TSC_EXIT_OK && tsk_model_init(&ctx->model, &ctx->server.robot, &diag) != TSK_OK) {
    (void)snprintf(err, sizeof err, "the daemon's robot: %s", diag.msg);
    st = TSC_EXIT_ERROR;
  }
  if (st != TSC_EXIT_OK) {
    tsc_cli_error(tsc__replay_cmd, "%s", err);
    tsdc_session_close(s);
  }
  ctx->session = s;
  return st;
}

/* One line per record and a total on stderr; the exit status. */
static int tsc__replay_summary(const tsc_replay_result *res, size_t n, const char *dir) {
  size_t passed = 0;
  for (size_t i = 0; i < n; i++) {
    const tsc_replay_result *r = &res[i];
    passed += r->pass;
    if (r->pass)
      (void)fprintf(stderr, "  pass  %s: scale %.6g (bound by %s)\n", r->record, r->scale,
                    r->bound_by);
    else
      (void)fprintf(stderr, "  FAIL  %s: %s\n", r->record, r->reason);
  }
  (void)fprintf(stderr, "trishake replay: %zu of %zu records passed; report in %s/\n", passed, n,
                dir);
  return passed == n ? TSC_EXIT_OK : TSC_EXIT_LIMIT;
}

/* The records one after the other; the daemon's loss ends it. */
static int tsc__replay_all(tsc_replay_ctx *ctx, const tsc_replay_inputs *in,
                           tsc_replay_result *res) {
  int st = TSC_EXIT_OK;
  for (size_t i = 0; i < in->n; i++) {
    ctx->index = i;
    if (st != TSC_EXIT_OK || tsc_cli_stop) {
      const char *why = st != TSC_EXIT_OK                       ? ctx->gone
                        : tsc_cli_stop_signal() == SIGTERM ? "interrupted by SIGTERM"
                                                           : "interrupted by SIGINT";
      tsc_replay_not_replayed(ctx, i, in->paths[i], why, &res[i]);
      continue;
    }
    if (tsc_replay_record(ctx, in->paths[i], &res[i]) < 0) st = TSC_EXIT_TIMEOUT;
  }
  tsc_replay_progress_done(ctx);
  return st;
}

/* What a previous report holds: report.csv, report.json (and their .tmp),
 * and NN-NAME directories of results.csv and PNGs. */
static bool tsc__report_entry(const char *name, bool dir) {
  if (dir) return isdigit((unsigned char)name[0]) && isdigit((unsigned char)name[1]) && name[2] == '-';
  return strncmp(name, "report.", 7) == 0 || strcmp(name, "results.csv") == 0 ||
         strcmp(name, "results.csv.tmp") == 0 ||
         (strlen(name) > 4 && strcmp(name + strlen(name) - 4, ".png") == 0);
}

/* Walks DIR (a report has two levels: files, and NN-NAME directories of
 * files): with remove false, the first entry not of a report into
 * tsc__foreign (1) or 0; with remove true, removes every entry. -1 on an
 * error (errno). */
static int tsc__walk_report(const char *dir, int level, bool remove_them) {
  DIR *d = opendir(dir);
  if (!d) return -1;
  int rc = 0;
  for (struct dirent *e; rc == 0 && (e = readdir(d));) {
    if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
    char path[4200];
    (void)snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    struct stat st;
    if (lstat(path, &st) != 0) {
      rc = -1;
      break;
    }
    const bool is_dir = S_ISDIR(st.st_mode);
    if (!remove_them && (is_dir ? level > 0 || !tsc__report_entry(e->d_name, true)
                                : !S_ISREG(st.st_mode) || !tsc__report_entry(e->d_name, false))) {
      (void)snprintf(tsc__foreign, sizeof tsc__foreign, "%s", path);
      rc = 1;
    } else if (is_dir) {
      rc = tsc__walk_report(path, level + 1, remove_them);
      if (rc == 0 && remove_them && rmdir(path) != 0) rc = -1;
    } else if (remove_them && unlink(path) != 0) {
      rc = -1;
    }
  }
  closedir(d);
  return rc;
}

/* --out DIR: made when missing; a previous report there is replaced whole
 * (no stale NN-* directories beside the new one); anything else in it is
 * refused, so that replay never deletes what it did not write. */
static int tsc__prepare_out(const char *dir) {
  if (mkdir(dir, 0777) == 0) return TSC_EXIT_OK;
  struct stat st;
  if (errno != EEXIST || stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
    tsc_cli_error(tsc__replay_cmd, "%s: %s", dir, errno == EEXIST ? "not a directory" : strerror(errno));
    return errno == EEXIST ? TSC_EXIT_USAGE : TSC_EXIT_ERROR;
  }
  tsc__foreign[0] = '\0';
  if (tsc__walk_report(dir, 0, false) != 0) {
    if (tsc__foreign[0])
      tsc_cli_error(tsc__replay_cmd,
                    "--out %s holds %s, which is not part of a replay report: give a new or "
                    "empty directory (a previous report there is replaced whole)",
                    dir, tsc__foreign);
    else
      tsc_cli_error(tsc__replay_cmd, "%s: cannot be read", dir);
    return TSC_EXIT_USAGE;
  }
  if (tsc__walk_report(dir, 0, true) != 0) {
    tsc_cli_error(tsc__replay_cmd, "%s: removing the previous report: %s", dir, strerror(errno));
    return TSC_EXIT_ERROR;
  }
  return TSC_EXIT_OK;
}

static int tsc__replay_campaign(tsc_replay_opts *o, const tsc_replay_inputs *in) {
  const int prep = tsc__prepare_out(o->out_dir);
  if (prep != TSC_EXIT_OK) return prep;
  tsc_replay_ctx ctx = {.opts = o, .progress = isatty(STDERR_FILENO) != 0,
                        .count = in->n, .shown_permille = -1};
  tsc_replay_result *res = calloc(in->n, sizeof *res);
  if (!res) {
    tsc_cli_error(tsc__replay_cmd, "out of memory");
    return TSC_EXIT_ERROR;
  }
  tsdc_session s;
  int st = tsc__replay_connect(&ctx, &s);
  if (st == TSC_EXIT_OK) {
    st = tsc__replay_all(&ctx, in, res);
    tsdc_session_close(&s);
  } else if (st == TSC_EXIT_TIMEOUT) {
    /* No daemon: the report still lists every record, as not replayed. */
    char why[200];
    (void)snprintf(why, sizeof why, "no trishake server for bench \"%s\"", o->target.bench);
    for (size_t i = 0; i < in->n; i++)
      tsc_replay_not_replayed(&ctx, i, in->paths[i], why, &res[i]);
  } else {
    free(res);
    return st;
  }
  char err[512];
  if (tsc_replay_report_write(&ctx, res, in->n, err, sizeof err) != 0) {
    tsc_cli_error(tsc__replay_cmd, "%s", err);
    st = TSC_EXIT_ERROR;
  } else {
    const int sum = tsc__replay_summary(res, in->n, o->out_dir);
    if (st == TSC_EXIT_OK) st = tsc_cli_stop ? TSC_EXIT_ABORTED : sum;
  }
  free(res);
  return st;
}

int tsc_cmd_replay(int argc, char **argv) {
  tsc_replay_opts o = {.mode = trishake_MODE_PREDICT, .out_dir = TSC_REPLAY_DEFAULT_DIR,
                       .timeout_s = -1};
  tsc_profile_args_init(&o.profile);
  tsc_record_args_init(&o.record);
  tsc_dds_target_init(&o.target);
  tsc_replay_inputs in = {0};
  int st = tsc__replay_parse(&o, &in, argc, argv);
  tsc_cli_command_line(argc, argv, o.command_line, sizeof o.command_line);
  tsc_cli_catch_signals();
  if (st == TSC_EXIT_OK && o.help)
    st = fputs(tsc__replay_help, stdout) < 0 ? TSC_EXIT_ERROR : TSC_EXIT_OK;
  else if (st == TSC_EXIT_OK)
    st = tsc__replay_campaign(&o, &in);
  tsc_replay_inputs_free(&in);
  tsc_profile_args_free(&o.profile);
  return st;
}
