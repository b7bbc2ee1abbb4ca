/* trishake predict: inverse dynamics of a profile with the local model,
 * CSV on --out (or stdout), summary on stderr. */
#include "commands.h"
#include "trishake/client_record.h"

#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const tsc__predict_cmd = "predict";

/* Samples per tsk_predict_block call and per write: large enough to
 * amortise the call and give the CSV writer's two threads 16 blocks to
 * share (its worker idles while the model runs), small enough to keep
 * memory bounded (4096 * 168 B). */
enum { TSC__CHUNK = 4096 };

enum { TSC__OPT_ROBOT = TSC_OPT_PROFILE_END };

static const char tsc__predict_help[] =
    "usage: trishake predict [--profile NAME] [--x SPEC]... [--y SPEC]... [--theta SPEC]...\n"
    "                        [--rate HZ] [--duration S] [--ramp S] [--robot FILE]\n"
    "                        [--record FILE [record options]] [--out FILE|-]\n"
    "                        [--format csv|hdf5] [--compress]\n"
    "\n"
    "Predicts actuator displacements, rates, accelerations and forces of a platform\n"
    "motion with the local dynamics model. Writes one CSV row per sample (all SI) to\n"
    "--out (default stdout) and a summary of peaks, margins and broken limits to\n"
    "stderr.\n"
    "\n" TSC_PROFILE_HELP "\n" TSC_RECORD_HELP "\n"
    "Other options:\n"
    "  --robot FILE      robot description (JSON; default: the paper's robot)\n"
    "  -o, --out FILE    write the samples to FILE (a regular file is written as\n"
    "                    FILE.tmp and renamed when complete); '-' = stdout (default)\n"
    TSC_FORMAT_HELP
    "  -h, --help        this help\n"
    "\n"
    "SIGINT or SIGTERM stops the prediction: what was written is kept as FILE.partial\n"
    "(named on stderr) and the exit status is 130 or 143; a second signal exits at\n"
    "once and removes FILE.tmp.\n"
    "\n"
    "Exit status: 0 done, 1 I/O error, 2 bad input, 3 written but a limit broken,\n"
    "4 out of the workspace or singular (no usable output), 130/143 interrupted.\n";

typedef struct tsc__predict_opts {
  tsc_profile_args profile;
  tsc_record_args record;
  const char *robot_path; /* NULL: the paper's robot */
  const char *out_path;   /* NULL or "-": stdout */
  tsc_format_args format;
  int help;
} tsc__predict_opts;

/* Parses argv into *o; prints the error itself. Returns a tsc_exit. */
static int tsc__predict_parse(tsc__predict_opts *o, int argc, char **argv) {
  static const struct option opts[] = {
      TSC_PROFILE_LONG_OPTIONS,
      TSC_RECORD_LONG_OPTIONS,
      TSC_FORMAT_LONG_OPTIONS,
      {"robot", required_argument, NULL, TSC__OPT_ROBOT},
      {"out", required_argument, NULL, 'o'},
      {"help", no_argument, NULL, 'h'},
      {NULL, 0, NULL, 0},
  };
  opterr = 0; /* we print our own one-line messages */
  int c;
  while ((c = getopt_long(argc, argv, ":ho:", opts, NULL)) != -1) {
    switch (c) {
    case 'h':
      o->help = 1;
      break;
    case 'o':
      o->out_path = optarg;
      break;
    case TSC__OPT_ROBOT:
      o->robot_path = optarg;
      break;
    case '?':
    case ':':
      return tsc_cli_bad_option(tsc__predict_cmd, c, argv);
    case TSC_OPT_FORMAT:
    case TSC_OPT_COMPRESS:
      if (tsc_cli_format_opt(tsc__predict_cmd, &o->format, c, optarg) < 0) return TSC_EXIT_USAGE;
      break;
    default: {
      int st = tsc_cli_motion_opt(tsc__predict_cmd, &o->profile, &o->record, c, optarg);
      if (st != TSC_EXIT_OK) return st;
    }
    }
  }
  if (optind < argc) {
    tsc_cli_error(tsc__predict_cmd, "unexpected argument '%s'", argv[optind]);
    return TSC_EXIT_USAGE;
  }
  return TSC_EXIT_OK;
}

/* Where the output stands when a run fails, for the end of the message. */
static void tsc__output_note(const tsc_sample_file *sf, uint64_t rows_written, char *note,
                             size_t size) {
  const tsc_output *out = &sf->out;
  if (tsc_output_is_atomic(out))
    (void)snprintf(note, size, "no output file written");
  else if (rows_written == 0)
    (void)snprintf(note, size, "no CSV written");
  else
    (void)snprintf(note, size, "the CSV %s %s is incomplete",
                   tsc_output_is_stdout(out) ? "on" : "in", tsc_output_name(out));
}

/* Predicts every sample in chunks and writes them. Returns a tsc_exit; on
 * failure the error has been printed and `out` is left for the caller to
 * discard. */
static int tsc__predict_run(const tsk_model *model, const tsc_profile_view *v,
                            tsc_sample_file *out, tsk_summary *summary) {
  tsk_sample *buf = malloc(TSC__CHUNK * sizeof *buf);
  if (!buf) {
    tsc_cli_error(tsc__predict_cmd, "out of memory");
    return TSC_EXIT_ERROR;
  }
  int st = TSC_EXIT_OK;
  uint64_t done = 0;
  while (st == TSC_EXIT_OK && done < v->n_samples && !tsc_cli_stop) {
    const uint64_t left = v->n_samples - done;
    const size_t n = left < TSC__CHUNK ? (size_t)left : TSC__CHUNK;
    tsk_diag diag;
    int rc = tsk_predict_block(model, &v->profile, v->rate_hz, done, n, buf, summary, &diag);
    if (rc != TSK_OK) {
      /* The diag names the time; the model's codes say which kind. */
      const int ws = rc == TSK_EWORKSPACE || rc == TSK_ESINGULAR;
      char note[128];
      tsc__output_note(out, done, note, sizeof note);
      tsc_cli_error(tsc__predict_cmd, "%s: %s; %s", tsk_strerror(rc), diag.msg, note);
      st = ws ? TSC_EXIT_WORKSPACE
              : (rc == TSK_ERANGE || rc == TSK_EINVAL) ? TSC_EXIT_USAGE : TSC_EXIT_ERROR;
      break;
    }
    /* The CSV header waits for the first good chunk, so that a motion out
     * of the workspace from t = 0 writes nothing at all to stdout. */
    if (tsc_sample_file_write(out, buf, n) != 0) {
      const int e = errno;
      char note[128];
      tsc__output_note(out, 1, note, sizeof note);
      tsc_cli_error(tsc__predict_cmd, "writing %s failed%s%s; %s", tsc_sample_file_name(out),
                    e ? ": " : "", e ? strerror(e) : "", note);
      st = TSC_EXIT_ERROR;
      break;
    }
    done += n;
  }
  free(buf);
  return st;
}

int tsc_cmd_predict(int argc, char **argv) {
  tsc__predict_opts o = {.robot_path = NULL, .out_path = NULL, .help = 0};
  tsc_profile_args_init(&o.profile);
  tsc_record_args_init(&o.record);
  int st = tsc__predict_parse(&o, argc, argv);
  if (st == TSC_EXIT_OK && o.help) {
    st = fputs(tsc__predict_help, stdout) < 0 ? TSC_EXIT_ERROR : TSC_EXIT_OK;
    tsc_profile_args_free(&o.profile);
    return st;
  }

  tsc_profile_view view;
  char err[256];
  tsr_record *disp = NULL; /* the record, until the motion takes it over */
  if (st == TSC_EXIT_OK && o.record.path) {
    st = tsc_record_load(&o.record, o.record.path, &disp, err, sizeof err);
    if (st != TSC_EXIT_OK) tsc_cli_error(tsc__predict_cmd, "%s", err);
  }
  if (st == TSC_EXIT_OK) {
    st = tsc_record_view(&o.profile, disp, &view, err, sizeof err);
    if (st != TSC_EXIT_OK) tsc_cli_error(tsc__predict_cmd, "%s", err);
  }
  tsk_model model;
  if (st == TSC_EXIT_OK) st = tsc_cli_load_model(tsc__predict_cmd, o.robot_path, &model);
  tsc_record_motion motion = {0};
  if (st == TSC_EXIT_OK && disp) {
    st = tsc_record_motion_bind(&motion, &o.record, disp, &model, &view, err, sizeof err);
    disp = NULL;
    if (st != TSC_EXIT_OK) tsc_cli_error(tsc__predict_cmd, "%s", err);
  }
  tsr_record_free(disp);
  if (st == TSC_EXIT_OK && motion.disp) {
    char line[256];
    tsc_record_describe_scale(&motion, line, sizeof line);
    (void)fprintf(stderr, "trishake predict: %s: %s\n", o.record.path, line);
  }

  char command_line[2048], robot_json[4096];
  tsc_cli_command_line(argc, argv, command_line, sizeof command_line);
  if (st == TSC_EXIT_OK) tsc_cli_robot_json(&model.robot, robot_json, sizeof robot_json);
  const tsc_file_meta meta = {.program = "trishake predict",
                              .version = TRISHAKE_VERSION,
                              .robot_json = robot_json,
                              .limits = &model.robot.limits,
                              .request = command_line,
                              .rate_hz = view.rate_hz,
                              .n_samples = view.n_samples};
  tsc_sample_file out;
  if (st == TSC_EXIT_OK) {
    st = tsc_sample_file_open(&out, o.out_path, tsc_format_for(&o.format, o.out_path),
                              o.format.compress, &meta, err, sizeof err);
    if (st != TSC_EXIT_OK) tsc_cli_error(tsc__predict_cmd, "%s", err);
  }
  if (st != TSC_EXIT_OK) {
    tsc_record_motion_free(&motion);
    tsc_profile_args_free(&o.profile);
    return st;
  }

  tsc_cli_catch_signals();
  tsc_cli_doomed_file(out.out.tmp_path);
  tsk_summary summary;
  tsk_summary_init(&summary);
  st = tsc__predict_run(&model, &view, &out, &summary);
  if (st == TSC_EXIT_OK && tsc_cli_stop) {
    char kept[4200];
    const int sig = tsc_cli_stop_signal();
    st = tsc_sample_file_keep_partial(&out, &summary, kept, sizeof kept, err, sizeof err);
    if (st != TSC_EXIT_OK)
      tsc_cli_error(tsc__predict_cmd, "%s", err);
    else
      tsc_cli_error(tsc__predict_cmd, "interrupted by %s: the %llu samples predicted are in %s",
                    tsc_cli_signal_name(sig), (unsigned long long)summary.n_samples, kept);
    tsc_cli_doomed_file(NULL);
    tsc_record_motion_free(&motion);
    tsc_profile_args_free(&o.profile);
    return st != TSC_EXIT_OK ? st : 128 + sig;
  }
  if (st == TSC_EXIT_OK) {
    const bool atomic = tsc_output_is_atomic(&out.out); /* commit releases `out` */
    st = tsc_sample_file_commit(&out, &summary, err, sizeof err);
    if (st != TSC_EXIT_OK)
      tsc_cli_error(tsc__predict_cmd, "%s%s", err, atomic ? "; no output file written" : "");
  } else {
    tsc_sample_file_discard(&out);
  }
  tsc_cli_doomed_file(NULL);
  if (st == TSC_EXIT_OK) {
    if (tsc_summary_print(stderr, &summary, &model.robot.limits, view.rate_hz) != 0)
      st = TSC_EXIT_ERROR;
    else if (summary.n_violated > 0)
      st = TSC_EXIT_LIMIT;
  }
  tsc_record_motion_free(&motion);
  tsc_profile_args_free(&o.profile);
  return st;
}
