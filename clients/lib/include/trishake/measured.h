/* What a table measured, as CSV or HDF5 (`trishake submit --mode run
 * --measured FILE`, a replay's measured file): one row per executed sample, in sample order, from the run's
 * FeedbackBlocks, with the command of the same sample beside it (from the
 * CommandBlocks the submitter receives anyway). Every double as the
 * shortest decimal strtod reads back to the same bits (tsc_csv_double),
 * SI, t_s = sample / rate_hz as `trishake predict` computes it. As HDF5:
 * one dataset per quantity named as the CSV's columns grouped by actuator
 * (t_s, sample, rho_cmd_m [n,3], rho_m, err_m, force_N, tau_ff_N,
 * rhodot_mps, xddot_mps2, yddot_mps2, thetaddot_radps2, x_m, y_m,
 * theta_rad, late_us), the same doubles, the stats as file attributes.
 *
 * Blocks are numbered (block_seq 0, 1, ...): a block that never came is a
 * gap, said in a note and counted, never dropped in silence; a block that
 * comes again or out of order is said and left out. */
#ifndef TRISHAKE_MEASURED_H
#define TRISHAKE_MEASURED_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "trishake/client.h"
#include "trishake/model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TSC_MEASURED_CSV_HEADER                                                                   \
  "t_s,rho_cmd1_m,rho_cmd2_m,rho_cmd3_m,rho1_m,rho2_m,rho3_m,err1_m,err2_m,err3_m,"              \
  "force1_N,force2_N,force3_N,tau_ff1_N,tau_ff2_N,tau_ff3_N,xddot_mps2,yddot_mps2,"              \
  "thetaddot_radps2,sample,rhodot1_mps,rhodot2_mps,rhodot3_mps,x_m,y_m,theta_rad,late_us\n"

/* One FeedbackBlock, borrowed: arrays of count * 3 (sample-major, as on the
 * wire; pose [theta, x, y], accel [thetaddot, xddot, yddot]) and late_us
 * of count. */
typedef struct tsc_feedback_view {
  uint32_t block_seq;
  bool last;
  uint64_t first_sample;
  uint32_t count;
  const double *rho_m, *rhodot_mps, *force_N, *tau_ff_N, *error_m, *pose, *accel, *late_us;
  /* The lengths the block's sequences came with (checked against count). */
  uint32_t n_rho, n_rhodot, n_force, n_tau_ff, n_error, n_pose, n_accel, n_late;
} tsc_feedback_view;

typedef struct tsc_measured tsc_measured;

/* What was written and what was missing. */
typedef struct tsc_measured_stats {
  uint64_t rows;            /* samples written */
  uint64_t gap_blocks;      /* blocks that never came (block_seq skipped) */
  uint64_t gap_samples;     /* their samples */
  uint64_t from_error;      /* rows whose rho_cmd is rho + err: no command of theirs arrived */
  uint64_t ignored_blocks;  /* came again or out of order */
  bool last_seen;           /* the block marked last arrived */
  uint64_t next_sample;     /* the sample after the last one written or skipped */
  /* Over the rows written (0 when none): */
  double err_rms_m[3];      /* RMS of err per actuator */
  double err_peak_m[3];     /* peak |err| */
  double accel_peak_mps2;   /* peak |(xddot, yddot)|: the platform's horizontal acceleration */
} tsc_measured_stats;

/* CSV into a stream: writes the header to `f` (not NULL, kept open and
 * closed by the caller; commit does nothing). Returns NULL with `err` on a
 * write error or out of memory; rate_hz > 0. */
tsc_measured *tsc_measured_open(FILE *f, double rate_hz, char *err, size_t err_size);

/* A file the writer owns, atomic as tsc_output: written into PATH.tmp,
 * renamed to PATH by tsc_measured_commit, removed by tsc_measured_free
 * without a commit. `path` "-" is stdout (CSV only). HDF5 takes `meta` (may
 * be NULL) as the samples' file does, and `compress`. Returns TSC_EXIT_OK
 * with *m, TSC_EXIT_USAGE (hdf5 to stdout or a device) or TSC_EXIT_ERROR,
 * with err, *m NULL. */
int tsc_measured_open_file(tsc_measured **m, const char *path, tsc_format format,
                           bool compress, const tsc_file_meta *meta, double rate_hz, char *err,
                           size_t err_size);

/* The commands of the next n samples, in sample order from sample 0 (what
 * tsdc_callbacks.rows delivers). Returns 0, or -1 with err (a write error,
 * out of memory). */
int tsc_measured_commands(tsc_measured *m, const tsk_sample *s, size_t n, char *err,
                          size_t err_size);

/* One FeedbackBlock, in arrival order. Returns 0; 1 when something is to
 * be said (a gap before it, or the block is a repeat or out of order and
 * left out): one line in `note`; -1 with `note` on a malformed block
 * (sequence lengths not count * 3), a write error or out of memory. */
int tsc_measured_feedback(tsc_measured *m, const tsc_feedback_view *b, char *note,
                          size_t note_size);

/* Writes what still waits for its commands (rho_cmd = rho + err then,
 * counted in from_error) and fills *st. Returns 0, or -1 with err on a
 * write error. A stream is the caller's to close. */
int tsc_measured_finish(tsc_measured *m, tsc_measured_stats *st, char *err, size_t err_size);

/* After finish, a file of tsc_measured_open_file: HDF5 gets the stats as
 * attributes (gap_blocks, gap_samples, from_error, ignored_blocks,
 * last_seen, err_rms_m, err_peak_m, accel_peak_mps2), n_samples and
 * complete (1: the last block came and none was missing); then PATH.tmp
 * becomes PATH. Returns TSC_EXIT_OK, or TSC_EXIT_ERROR with err (the file
 * removed). */
int tsc_measured_commit(tsc_measured *m, char *err, size_t err_size);

/* "stdout" or PATH of tsc_measured_open_file ("the stream" otherwise). */
const char *tsc_measured_name(const tsc_measured *m);

/* Releases m; an uncommitted file is removed. */
void tsc_measured_free(tsc_measured *m);

#ifdef __cplusplus
}
#endif

#endif
