/*
 * trishake client library, records part (prefix tsc_record_): the record
 * options every command that plays an earthquake record shares (`predict`,
 * `submit`, `replay`), and the one way to turn them into a motion:
 *
 *   --record FILE -> tsr_load_motion (acceleration processed to displacement)
 *   -> tsr_record_similitude (--lambda) -> scale (--scale auto: tsr_fit with
 *   --margin; or a factor) -> the scaled samples -> spline -> profile.source
 *
 * The scaled samples are what a daemon receives in ProfileRequest.record, and
 * the spline is built from them at gain 1 exactly as the daemon builds it, so a
 * local prediction and the daemon's agree value for value.
 *
 * Errors as in trishake/client.h: `char *err, size_t err_size`, one line.
 */
#ifndef TRISHAKE_CLIENT_RECORD_H
#define TRISHAKE_CLIENT_RECORD_H

#include <stdbool.h>
#include <stddef.h>

#include "trishake/client.h"
#include "trishake/records.h"

#ifdef __cplusplus
extern "C" {
#endif

/* getopt_long ids of the record options: after the profile options, below
 * the DDS options (clients/trishake/dds_cli.h starts at PROFILE_END + 0x40). */
enum {
  TSC_OPT_RECORD = TSC_OPT_PROFILE_END + 0x20,
  TSC_OPT_RECORD_AXIS,
  TSC_OPT_CORNER_HZ,
  TSC_OPT_LAMBDA,
  TSC_OPT_SCALE,
  TSC_OPT_MARGIN,
  TSC_OPT_RECORD_END
};

// clang-format off
#define TSC_RECORD_LONG_OPTIONS                                 \
  {"record", required_argument, NULL, TSC_OPT_RECORD},         \
  {"record-axis", required_argument, NULL, TSC_OPT_RECORD_AXIS}, \
  {"corner-hz", required_argument, NULL, TSC_OPT_CORNER_HZ},   \
  {"lambda", required_argument, NULL, TSC_OPT_LAMBDA},         \
  {"scale", required_argument, NULL, TSC_OPT_SCALE},           \
  {"margin", required_argument, NULL, TSC_OPT_MARGIN}
// clang-format on

/* Help text for the record options except --record itself (replay takes
 * its records as arguments). */
#define TSC_RECORD_OPTIONS_HELP                                                                    \
  "  --record-axis A   axis of a one-channel AT2 record: x (default), y or theta\n"                \
  "  --corner-hz F     high-pass corner of the acceleration processing (default 0.1)\n"            \
  "  --lambda L        similitude length factor: lengths x L, time x sqrt(L) (default 1)\n"        \
  "  --scale auto|K    amplitude factor of the record after similitude; auto\n"                    \
  "                    (default) = the largest that keeps stroke, speed and force\n"               \
  "                    within (1 - margin) of the robot's limits\n"                                \
  "  --margin M        margin of --scale auto, 0 <= M < 1 (default 0.1)\n"

#define TSC_RECORD_HELP                                                                            \
  "Record (an earthquake ground motion, added to any harmonics):\n"                                \
  "  --record FILE     PEER .AT2/.DT2 or CSV (trishake/records.h); acceleration is\n"              \
  "                    processed to a displacement at rest at both ends; --duration\n"             \
  "                    then defaults to the record's length (after --lambda)\n"                    \
  TSC_RECORD_OPTIONS_HELP

#define TSC_DEFAULT_MARGIN 0.1
#define TSC_DEFAULT_CORNER_HZ 0.1

/* The record options of one command line (no allocation). */
typedef struct tsc_record_args {
  const char *path;  /* --record (argv memory), NULL: none */
  int axis;          /* TSK_AXIS_X unless --record-axis */
  double corner_hz;  /* TSC_DEFAULT_CORNER_HZ */
  double lambda;     /* 1 */
  bool scale_auto;   /* true unless --scale K */
  double scale;      /* K when !scale_auto */
  double margin;     /* TSC_DEFAULT_MARGIN */
} tsc_record_args;

void tsc_record_args_init(tsc_record_args *a);
/* True when `opt_id` is one of the TSC_OPT_RECORD* ids. */
bool tsc_record_is_opt(int opt_id);
/* Applies one record option; TSC_EXIT_OK or TSC_EXIT_USAGE with err
 * ("--lambda: must be finite and > 0, got '0'"). */
int tsc_record_opt(tsc_record_args *a, int opt_id, const char *arg, char *err, size_t err_size);

/* A finite number for option `opt` ("--pga", named without the dashes):
 * > 0, or >= 0 with zero_ok; the same checks as --rate. For commands with
 * number options of their own (synth). TSC_EXIT_OK or TSC_EXIT_USAGE. */
int tsc_number_opt(const char *opt, const char *arg, bool zero_ok, double *out, char *err,
                   size_t err_size);

/* Reads `path`, processes an acceleration with the options' corner and
 * applies the similitude: a displacement record in *disp (caller frees with
 * tsr_record_free). Returns TSC_EXIT_OK, TSC_EXIT_ERROR (cannot open or
 * read, no memory) or TSC_EXIT_USAGE (malformed: the reader's
 * "FILE:LINE: what"; bad option for this record) with err. */
int tsc_record_load(const tsc_record_args *a, const char *path, tsr_record **disp, char *err,
                    size_t err_size);

/* The profile view of the profile options plus a record: like
 * tsc_profile_args_view, but a record alone is motion enough and --duration
 * defaults to the record's duration when not given. `disp` NULL: exactly
 * tsc_profile_args_view. The view's source is still empty (see
 * tsc_record_motion_bind). */
int tsc_record_view(const tsc_profile_args *pa, const tsr_record *disp, tsc_profile_view *v,
                    char *err, size_t err_size);

/* A record scaled and ready to play. */
typedef struct tsc_record_motion {
  tsr_record *disp;   /* the samples as played: processed, similitude, scaled (owned) */
  tsr_spline *spline; /* of disp, gain 1 */
  tsr_evaluator *ev;
  double scale;       /* the amplitude factor applied to the loaded record */
  bool fitted;        /* the factor came from tsr_fit */
  tsr_fit_result fit; /* when fitted */
  double margin;      /* when fitted */
} tsc_record_motion;

/* Scales `disp` (taking it over, freed on failure too) by --scale: auto
 * fits it with tsr_fit against `model` on the view's profile (harmonics,
 * duration, ramp) at the view's rate; then builds the spline of the scaled
 * samples and sets v->profile.source. Returns TSC_EXIT_OK, TSC_EXIT_USAGE
 * (no positive scale fits: the harmonics alone break a limit),
 * TSC_EXIT_WORKSPACE (no scale keeps the motion in the workspace or away
 * from singularities) or TSC_EXIT_ERROR, with err. */
int tsc_record_motion_bind(tsc_record_motion *m, const tsc_record_args *a, tsr_record *disp,
                           const tsk_model *model, tsc_profile_view *v, char *err,
                           size_t err_size);
/* Frees what bind made; a zeroed motion is a no-op. */
void tsc_record_motion_free(tsc_record_motion *m);

/* One line describing the scale, e.g. "scale 0.0528 (auto, margin 0.1;
 * bounded by stroke of actuator 2 at 0.9 of its limit)" or
 * "scale 1 (given)". */
void tsc_record_describe_scale(const tsc_record_motion *m, char *buf, size_t size);

#ifdef __cplusplus
}
#endif

#endif /* TRISHAKE_CLIENT_RECORD_H */
