/*
 * trishake client library (prefix tsc_): what every trishake command shares,
 * so `predict` (local model) and `submit` (over DDS) read the same options,
 * write the same CSV and print the same summary.
 *
 *   - exit statuses (the one table; the README copies it)
 *   - profile options: --profile, --x/--y/--theta SPEC, --rate, --duration,
 *     --ramp, parsed into a tsk_profile
 *   - the CSV writer for predicted or received samples, and RFC 4180 rows
 *   - the human-readable summary of a tsk_summary
 *   - an output file that only appears under its name once complete
 *
 * Error reporting: functions that can fail on user input take `char *err,
 * size_t err_size` and write one line without a trailing newline and
 * without the program prefix (the command adds "trishake predict: ").
 */
#ifndef TRISHAKE_CLIENT_H
#define TRISHAKE_CLIENT_H

#include <getopt.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "trishake/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------ */
/* Exit statuses of every trishake command                                  */

typedef enum tsc_exit {
  TSC_EXIT_OK = 0,        /* done; the prediction respects every limit */
  TSC_EXIT_ERROR = 1,     /* I/O or internal error (unreadable file, full disk, no memory) */
  TSC_EXIT_USAGE = 2,     /* bad input: unknown flag, malformed SPEC, bad value or robot file */
  TSC_EXIT_LIMIT = 3,     /* prediction written in full, but a limit was broken */
  TSC_EXIT_WORKSPACE = 4, /* a pose out of the workspace or singular: nothing useful written */
  TSC_EXIT_REJECTED = 5,  /* the server rejected the request */
  TSC_EXIT_ABORTED = 6,   /* aborted or failed on the server */
  TSC_EXIT_TIMEOUT = 7,   /* timed out, or the server was lost */
  TSC_EXIT_NOT_LIVE = 8,  /* abort: no such live request on the bench */
} tsc_exit;

/* One line describing exit status `status` (the comments above, for
 * --help), or NULL for a status not in the table. */
const char *tsc_exit_description(int status);

/* A daemon publishes its BenchState every 1/monitor_rate_hz (its
 * ServerInfo says at what rate) whatever its bench does, and says goodbye
 * when it stops. A client that has seen its daemon and then no BenchState
 * of its bench for tsc_server_silence_s(rate) seconds takes it as gone (it
 * died, or its host was lost) and exits TSC_EXIT_TIMEOUT: three periods,
 * at least TSC_SERVER_SILENCE_MIN_S. The one rule of every client, of
 * either vendor. Returns the floor for monitor_rate_hz <= 0 (unknown). */
#define TSC_SERVER_SILENCE_MIN_S 1.0
double tsc_server_silence_s(double monitor_rate_hz);

/* The silence of one server, judged by that rule (times: CLOCK_MONOTONIC
 * seconds). Clients look every 0.1 s; a gap between two looks longer than
 * TSC_LOOK_GAP_MAX_S is time the client itself did not run (a loaded
 * host), when the server's samples may wait unread in its socket: it is
 * not counted as silence, so a starved client does not take a live server
 * for dead, and a real death is noticed later by that much only. */
#define TSC_LOOK_GAP_MAX_S 0.25

/* After a request's final status, the blocks still in flight (reliable,
 * on other topics, from other writers) get this long after the status and
 * after the last block taken to arrive, while their server is alive,
 * before a done request's missing blocks count as lost data. Long, as a
 * starved client or a retransmission on a loaded host may take seconds
 * (seen: 2 s ran out on a client of 40 processes on 2 cores with a busy
 * loop each); a server that goes ends the wait sooner. */
#define TSC_BLOCKS_GRACE_S 10.0
typedef struct tsc_silence {
  double seen_s;   /* the last sign of life (0: none yet) */
  double looked_s; /* the previous look (0: none yet) */
} tsc_silence;
/* A sample of the server arrived at now_s. */
void tsc_silence_note(tsc_silence *w, double now_s);
/* Whether the server counts as gone at now_s: silent for
 * tsc_server_silence_s(monitor_rate_hz), counted from the last sign of life
 * or, before any, from the first look. */
bool tsc_silence_gone(tsc_silence *w, double now_s, double monitor_rate_hz);

/* A client's request writer and the daemon's reader discover each other at
 * different moments; a request written after the client has matched the
 * daemon but before the daemon has matched the client is dropped by the
 * daemon's DDS (Cyclone takes the first heartbeat it hears from a new
 * writer as its starting point) and acknowledged all the same, so no
 * retransmission comes. So a client that has had no status of its request
 * writes it again TSC_RESEND_FIRST_S after the first write, then at
 * doubling intervals of at most TSC_RESEND_MAX_S; the daemon ignores a
 * repeat from the writer of the first copy. Times: CLOCK_MONOTONIC s. */
#define TSC_RESEND_FIRST_S 1.0
#define TSC_RESEND_MAX_S 8.0
typedef struct tsc_resend {
  double next_s;  /* when to write again */
  double every_s; /* the interval after that */
} tsc_resend;
/* The request was first written at written_s. */
void tsc_resend_start(tsc_resend *r, double written_s);
/* Whether to write it again at now_s (then the next one is scheduled). */
bool tsc_resend_due(tsc_resend *r, double now_s);

/* ------------------------------------------------------------------------ */
/* Profile options                                                          */

/* getopt_long ids of the profile options; ids from TSC_OPT_PROFILE_END on
 * are free for a command's own long-only options. */
enum {
  TSC_OPT_PROFILE = 0x100,
  TSC_OPT_X,
  TSC_OPT_Y,
  TSC_OPT_THETA,
  TSC_OPT_RATE,
  TSC_OPT_DURATION,
  TSC_OPT_RAMP,
  TSC_OPT_PROFILE_END
};

/* Entries for a command's `struct option` table:
 *   static const struct option opts[] = {
 *     TSC_PROFILE_LONG_OPTIONS,
 *     {"out", required_argument, NULL, 'o'},
 *     {NULL, 0, NULL, 0}};                                                  */
// clang-format off
#define TSC_PROFILE_LONG_OPTIONS                                \
  {"profile", required_argument, NULL, TSC_OPT_PROFILE},       \
  {"x", required_argument, NULL, TSC_OPT_X},                   \
  {"y", required_argument, NULL, TSC_OPT_Y},                   \
  {"theta", required_argument, NULL, TSC_OPT_THETA},           \
  {"rate", required_argument, NULL, TSC_OPT_RATE},             \
  {"duration", required_argument, NULL, TSC_OPT_DURATION},     \
  {"ramp", required_argument, NULL, TSC_OPT_RAMP}
// clang-format on

/* Help text for those options, for a command's --help. */
#define TSC_PROFILE_HELP                                                                           \
  "Motion (at least one of --profile, --x, --y, --theta):\n"                                       \
  "  --profile NAME    the paper's trajectories: paper-1 or paper-2 (eq. 33-34)\n"                 \
  "  --x SPEC          add a harmonic to x; SPEC = AMP:FREQ_HZ[:PHASE_DEG[:OFFSET]],\n"            \
  "                    AMP and OFFSET in mm; repeat to add harmonics, offsets add\n"               \
  "  --y SPEC          the same for y (mm)\n"                                                      \
  "  --theta SPEC      the same for theta, AMP and OFFSET in degrees\n"                            \
  "                    each term is AMP sin(2 pi FREQ_HZ t + PHASE_DEG) + OFFSET\n"                \
  "  --rate HZ         sample rate (default 1000)\n"                                               \
  "  --duration S      length of the motion (default 0.6); samples k = 0 ..\n"                     \
  "                    round(S * HZ) - 1 at t = k / HZ\n"                                          \
  "  --ramp S          smooth ramp from and back to rest over S seconds at each end\n"             \
  "                    (default 0: none)\n"

#define TSC_DEFAULT_RATE_HZ 1000.0
#define TSC_DEFAULT_DURATION_S 0.6

/* One axis as the options built it: harmonics in SI (m or rad). */
typedef struct tsc_axis_args {
  tsk_harmonic *harm; /* owned (malloc'd), n_harm used of cap */
  size_t n_harm, cap;
  double offset; /* m or rad, the sum of every offset given */
} tsc_axis_args;

/* The profile options of one command line. Owns its harmonic arrays:
 * tsc_profile_args_free() releases them. */
typedef struct tsc_profile_args {
  tsc_axis_args axis[3];    /* by TSK_AXIS_THETA, TSK_AXIS_X, TSK_AXIS_Y */
  double rate_hz;           /* TSC_DEFAULT_RATE_HZ unless --rate */
  double duration_s;        /* TSC_DEFAULT_DURATION_S unless --duration */
  bool duration_given;      /* --duration was given (a record's length is the default) */
  double ramp_s;            /* 0 unless --ramp */
  const char *profile_name; /* the --profile given (static string), or NULL */
  unsigned n_specs;         /* --x, --y, --theta given */
} tsc_profile_args;

/* Sets the defaults, no motion. Cannot fail. */
void tsc_profile_args_init(tsc_profile_args *a);
/* Frees the harmonic arrays; `a` may then be initialised again. */
void tsc_profile_args_free(tsc_profile_args *a);

/* True when `opt_id` is one of the TSC_OPT_* profile options. */
bool tsc_profile_is_opt(int opt_id);

/* Applies one profile option (`opt_id` from getopt_long, `arg` = optarg).
 * Returns TSC_EXIT_OK, TSC_EXIT_USAGE with `err` saying what is wrong
 * ("--x '1:abc': FREQ_HZ: not a number: 'abc'"; "--rate: must be > 0";
 * also for an opt_id that is not a profile option), or TSC_EXIT_ERROR (out
 * of memory). A command's getopt loop hands it every id for which
 * tsc_profile_is_opt() is true:
 *
 *   default:
 *     if (!tsc_profile_is_opt(c)) ... unknown option ...
 *     if ((st = tsc_profile_opt(&pa, c, optarg, err, sizeof err)) != TSC_EXIT_OK) ...
 */
int tsc_profile_opt(tsc_profile_args *a, int opt_id, const char *arg, char *err, size_t err_size);

/* Parses one SPEC = AMP:FREQ_HZ[:PHASE_DEG[:OFFSET]] for `axis`
 * (TSK_AXIS_*): AMP and OFFSET in mm for x/y, in degrees for theta;
 * PHASE_DEG in degrees; all converted to SI. Every field must be a finite
 * decimal number with nothing around it (no empty field, no blank, no
 * trailing text, no NaN/inf), FREQ_HZ >= 0, two to four fields. Returns
 * TSC_EXIT_OK with *h and *offset (0 when not given) set, or TSC_EXIT_USAGE
 * with `err` naming the field. `err` does not include the option name. */
int tsc_spec_parse(int axis, const char *spec, tsk_harmonic *h, double *offset, char *err,
                   size_t err_size);

/* Adds the named profile `name` ("paper-1", "paper-2") to `a`. Returns
 * TSC_EXIT_OK, TSC_EXIT_USAGE (unknown name, or a profile already named) or
 * TSC_EXIT_ERROR (out of memory). tsc_profile_opt() calls it for --profile. */
int tsc_profile_add_named(tsc_profile_args *a, const char *name, char *err, size_t err_size);

/* What a command samples: a tsk_profile that borrows the args' arrays
 * (valid while the tsc_profile_args lives, unchanged), its rate and its
 * sample count. */
typedef struct tsc_profile_view {
  tsk_profile profile;
  double rate_hz;
  uint64_t n_samples; /* round(duration_s * rate_hz), 1 .. TSK_MAX_SAMPLES */
} tsc_profile_view;

/* Checks the options as a whole and builds the view: TSC_EXIT_OK, or
 * TSC_EXIT_USAGE when there is no motion (no --profile and no SPEC), the
 * profile is invalid (tsk_profile_validate: 2 ramp > duration) or the
 * sample count is out of range (tsk_sample_count: none, or > 1e8). */
int tsc_profile_args_view(const tsc_profile_args *a, tsc_profile_view *v, char *err,
                          size_t err_size);

/* ------------------------------------------------------------------------ */
/* CSV of samples                                                           */

/* The header line. Pose columns are x, y, theta (tsk_sample.p is
 * [theta, x, y]); all SI. */
#define TSC_CSV_HEADER                                                                             \
  "t_s,x_m,y_m,theta_rad,rho1_m,rho2_m,rho3_m,rhodot1_mps,rhodot2_mps,rhodot3_mps,"                \
  "rhoddot1_mps2,rhoddot2_mps2,rhoddot3_mps2,tau1_N,tau2_N,tau3_N\n"

/* Writes TSC_CSV_HEADER. Returns 0, or -1 on a stream error (errno set). */
int tsc_csv_write_header(FILE *f);

/* Writes one row per sample, every value the shortest decimal that strtod
 * reads back as the same double ("0.1", "-0", "1e-07": README.md, "Output
 * files"), on the calling thread, through a buffer of up to 1024 rows
 * allocated for the call. Returns 0, or -1 on a stream error or when out of
 * memory (errno set). */
int tsc_csv_write_samples(FILE *f, const tsk_sample *s, size_t n);

/* One row of any other table (monitor --csv), field by field: text fields
 * quoted as RFC 4180 says when they hold a comma, quote, CR or LF (a quote
 * doubled), numbers as tsc_csv_write_samples writes them. Rows end in LF.
 *   tsc_csv_row r; tsc_csv_row_begin(&r, stdout);
 *   tsc_csv_text(&r, "state"); tsc_csv_double(&r, t_s); tsc_csv_empty(&r, 3);
 *   if (tsc_csv_row_end(&r) != 0) ... stream error ...                      */
typedef struct tsc_csv_row {
  FILE *f;
  unsigned n_fields;
  bool failed; /* a stream error on the way */
} tsc_csv_row;
void tsc_csv_row_begin(tsc_csv_row *r, FILE *f);
void tsc_csv_text(tsc_csv_row *r, const char *s);
void tsc_csv_double(tsc_csv_row *r, double v);
void tsc_csv_uint(tsc_csv_row *r, uint64_t v);
void tsc_csv_empty(tsc_csv_row *r, unsigned n); /* n empty fields */
/* Ends the row. Returns 0, or -1 if a write of the row failed. */
int tsc_csv_row_end(tsc_csv_row *r);

/* ------------------------------------------------------------------------ */
/* Summary                                                                  */

/* Prints a block for a person: sample count and time span, per actuator the
 * peak |rho| (mm), |rhodot| (mm/s), |tau| (N) with their times and the
 * margins left to `lim`, the singularity margins, then every violation
 * (tsk_violation_describe), or "all limits respected". Returns 0, or -1 on
 * a stream error. */
int tsc_summary_print(FILE *f, const tsk_summary *s, const tsk_limits *lim, double rate_hz);

/* What a table measured over a run (RequestSummary's measured fields). */
typedef struct tsc_tracking {
  uint64_t measured_samples; /* 0: nothing measured (no table, --table none) */
  double rms_m[3];           /* RMS of rho_cmd - rho_measured per actuator */
  double peak_m[3];          /* peak |rho_cmd - rho_measured| */
  double force_peak_N[3];    /* peak |force| applied */
  double accel_peak_mps2;    /* peak horizontal platform acceleration */
} tsc_tracking;

/* Prints the tracking block a person reads ("tracking: N samples measured",
 * then per actuator the RMS and peak error in um, or in mm once a peak
 * reaches 1 mm, the peak force in N, and the peak acceleration); nothing
 * when measured_samples is 0. Each line starts with `indent`. Returns 0,
 * or -1 on a stream error. */
int tsc_tracking_print(FILE *f, const char *indent, const tsc_tracking *t);

/* ------------------------------------------------------------------------ */
/* Output that appears only when complete                                  */

/* A CSV destination: stdout, or a regular file written as PATH.tmp and
 * renamed to PATH by tsc_output_commit, so a failed run never leaves a PATH
 * that looks complete ("atomic"). An existing PATH that is not a regular
 * file (a device such as /dev/null, a FIFO, a symlink) is written directly:
 * renaming onto it would replace it. */
typedef struct tsc_output {
  FILE *f;        /* write here */
  char *path;     /* final name (owned), NULL for stdout */
  char *tmp_path; /* PATH.tmp (owned), NULL for stdout or a direct write */
} tsc_output;

/* Opens `path` (NULL or "-": stdout). Returns TSC_EXIT_OK, or
 * TSC_EXIT_ERROR with `err` ("out.csv.tmp: Permission denied"). */
int tsc_output_open(tsc_output *o, const char *path, char *err, size_t err_size);
/* True when `o` goes through PATH.tmp (nothing appears at PATH on failure). */
bool tsc_output_is_atomic(const tsc_output *o);
/* "stdout" or PATH, for messages ("the CSV in PATH is incomplete"). */
const char *tsc_output_name(const tsc_output *o);
/* Flushes and closes, renames PATH.tmp to PATH. Returns TSC_EXIT_OK, or
 * TSC_EXIT_ERROR with `err` (write error, e.g. disk full: the temporary file
 * is then removed). `o` is released either way. */
int tsc_output_commit(tsc_output *o, char *err, size_t err_size);
/* Closes and removes PATH.tmp (stdout: flushes; a direct write is left as
 * far as it got). `o` is released. */
void tsc_output_discard(tsc_output *o);
/* True when `o` writes to stdout. */
bool tsc_output_is_stdout(const tsc_output *o);
/* Names only, for a file a library writes itself (HDF5): o->tmp_path to
 * create, o->f NULL; commit and discard as for a stream. Refuses stdout and
 * an existing non-regular file (TSC_EXIT_USAGE with err). */
int tsc_output_open_file(tsc_output *o, const char *path, char *err, size_t err_size);
/* A run stopped early: closes and renames PATH.tmp to PATH.partial, whose
 * name it writes to `kept` (stdout and direct writes: flushed, named as
 * they are). Returns TSC_EXIT_OK, or TSC_EXIT_ERROR with err (PATH.tmp is
 * then removed). `o` is released. */
int tsc_output_keep_partial(tsc_output *o, char *kept, size_t kept_size, char *err,
                            size_t err_size);

/* ------------------------------------------------------------------------ */
/* Sample files: CSV or HDF5                                                */

typedef enum tsc_format { TSC_FORMAT_CSV, TSC_FORMAT_HDF5 } tsc_format;

/* getopt_long entries of --format and --compress, and their help. */
enum { TSC_OPT_FORMAT = TSC_OPT_PROFILE_END + 0x10, TSC_OPT_COMPRESS }; /* below the record options */
#define TSC_FORMAT_LONG_OPTIONS                                                                    \
  {"format", required_argument, NULL, TSC_OPT_FORMAT}, {                                           \
    "compress", no_argument, NULL, TSC_OPT_COMPRESS                                                \
  }
#define TSC_FORMAT_HELP                                                                            \
  "  --format F        csv (default) or hdf5 (default for an --out ending in .h5 or\n"             \
  "                    .hdf5): one dataset per quantity, units and run as attributes\n"          \
  "  --compress        HDF5: deflate the datasets (about 2x smaller, slower)\n"

/* What a command's --format and --compress said. */
typedef struct tsc_format_args {
  tsc_format format;
  bool format_given, compress;
} tsc_format_args;

/* Handles TSC_OPT_FORMAT / TSC_OPT_COMPRESS: 1 when `opt_id` was one,
 * 0 when not, -1 with err on a bad --format. */
int tsc_format_opt(tsc_format_args *a, int opt_id, const char *arg, char *err, size_t err_size);
/* The format for --out `path`: --format if given, else hdf5 for .h5 and
 * .hdf5 names, else csv. */
tsc_format tsc_format_for(const tsc_format_args *a, const char *path);

/* What an HDF5 file says about its run, as attributes of the file (the
 * CSV has no place for them). Every pointer may be NULL. */
typedef struct tsc_file_meta {
  const char *program;    /* "trishake predict" */
  const char *version;    /* the program's version */
  const char *robot_json; /* the robot description (tsio_robot_to_json) */
  const tsk_limits *limits;
  const char *request_id;
  const char *request; /* the command line */
  double rate_hz;
  uint64_t n_samples; /* expected (0: unknown): a short run gets short chunks */
} tsc_file_meta;

/* A destination of samples written as they arrive (memory bounded by one
 * chunk whatever the length), atomic as tsc_output. A CSV's rows are
 * formatted on two threads (a worker the file owns from open to commit,
 * keep_partial or discard), the same text as tsc_csv_write_samples. */
typedef struct tsc_sample_file {
  tsc_format format;
  bool compress;
  tsc_output out;
  struct tsc__h5 *h5;          /* HDF5 state, NULL for CSV */
  struct tsc__csv_writer *csv; /* CSV rows, NULL for HDF5 */
  uint64_t rows;
} tsc_sample_file;

/* Opens `path` (NULL or "-": stdout, CSV only) for `format`. Returns
 * TSC_EXIT_OK, TSC_EXIT_USAGE (hdf5 to stdout or a device) or
 * TSC_EXIT_ERROR, with err (out of memory included). `meta` is copied
 * where needed. A CSV's worker thread that cannot be created leaves one
 * thread formatting, not an error. */
int tsc_sample_file_open(tsc_sample_file *sf, const char *path, tsc_format format,
                         bool compress, const tsc_file_meta *meta, char *err, size_t err_size);
/* Appends n samples (the CSV header before the first). Returns 0 or -1
 * (a write error: the caller discards). */
int tsc_sample_file_write(tsc_sample_file *sf, const tsk_sample *s, size_t n);
/* Completes it (summary may be NULL: HDF5 attributes summary_*) and gives
 * it its name. TSC_EXIT_OK or TSC_EXIT_ERROR with err; released. */
int tsc_sample_file_commit(tsc_sample_file *sf, const tsk_summary *summary, char *err,
                           size_t err_size);
/* A run stopped early: what was written kept as PATH.partial (named in
 * `kept`; HDF5 attribute complete = 0). As tsc_output_keep_partial. */
int tsc_sample_file_keep_partial(tsc_sample_file *sf, const tsk_summary *summary, char *kept,
                                 size_t kept_size, char *err, size_t err_size);
/* Removes it (as tsc_output_discard); released. */
void tsc_sample_file_discard(tsc_sample_file *sf);
/* "stdout" or PATH. */
const char *tsc_sample_file_name(const tsc_sample_file *sf);

#ifdef __cplusplus
}
#endif

#endif /* TRISHAKE_CLIENT_H */
