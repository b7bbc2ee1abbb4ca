/* Internals of the trishake client library (prefix tsc__). Not installed. */
#ifndef TRISHAKE_CLIENT_INTERNAL_H
#define TRISHAKE_CLIENT_INTERNAL_H

#define TSC_PI 3.14159265358979323846

#include "trishake/client.h"

/* Appends harmonic *h (SI) and adds `offset` to axis `ax`. Returns
 * TSC_EXIT_OK, TSC_EXIT_USAGE (more than TSK_MAX_HARMONICS) or
 * TSC_EXIT_ERROR (out of memory), with `err`. */
int tsc__axis_add(tsc_axis_args *ax, const tsk_harmonic *h, double offset, char *err,
                  size_t err_size);

/* A positive (or, with zero_ok, non-negative) finite number for option
 * --`opt`, with the same full checking as a SPEC field. Returns
 * TSC_EXIT_OK or TSC_EXIT_USAGE with `err`. */
int tsc__scalar(const char *opt, const char *arg, bool zero_ok, double *out, char *err,
                size_t err_size);

/* tsc_profile_args_view, with the "no motion" check only when need_motion
 * (a record is motion enough). */
int tsc__profile_view(const tsc_profile_args *a, bool need_motion, tsc_profile_view *v, char *err,
                      size_t err_size);

/* HDF5 samples (hdf5_file.c). Create returns NULL on failure (nothing
 * left open; the caller removes the file). Write: 0 or -1. Close completes
 * the file (summary may be NULL; attribute complete = 0 or 1), releases
 * `h` and returns 0 or -1 (a write that failed on the way, or at close). */
struct tsc__h5;
struct tsc__h5 *tsc__h5_create(const char *path, bool compress, const tsc_file_meta *meta);
int tsc__h5_write(struct tsc__h5 *h, const tsk_sample *s, size_t n);
int tsc__h5_close(struct tsc__h5 *h, const tsk_summary *summary, bool complete);

/* Reads datasets names[0 .. n-1] of the HDF5 file at `path` as doubles,
 * each of the same number of rows and widths[i] (1 or 3) to a row, into
 * out[i] (malloc'ed; the caller frees them) and *rows. Returns 0, or -1
 * with err (no such file or dataset, another shape), out[] all NULL. */
int tsc__h5_read_columns(const char *path, const char *const *names, const size_t *widths,
                         int n, double **out, size_t *rows, char *err, size_t err_size);

/* The measured layout (measured.c): its datasets by index, filled a row at
 * a time through tsc__h5_cell (width doubles of the row being gathered;
 * _u64 for `sample`) and tsc__h5_row_done (0, or -1 when a chunk's write
 * failed). Create as tsc__h5_create; closed with a NULL summary. */
enum tsc__h5_measured_ds {
  TSC__H5_M_T, TSC__H5_M_SAMPLE, TSC__H5_M_RHO_CMD, TSC__H5_M_RHO, TSC__H5_M_ERR,
  TSC__H5_M_FORCE, TSC__H5_M_TAU_FF, TSC__H5_M_RHODOT, TSC__H5_M_XDDOT, TSC__H5_M_YDDOT,
  TSC__H5_M_THETADDOT, TSC__H5_M_X, TSC__H5_M_Y, TSC__H5_M_THETA, TSC__H5_M_LATE,
  TSC__H5_M_COUNT
};
struct tsc__h5 *tsc__h5_create_measured(const char *path, bool compress,
                                        const tsc_file_meta *meta);
double *tsc__h5_cell(struct tsc__h5 *h, int ds);
uint64_t *tsc__h5_cell_u64(struct tsc__h5 *h, int ds);
int tsc__h5_row_done(struct tsc__h5 *h);
/* An attribute of the file: 0, or -1 (and every later call fails). */
int tsc__h5_attr_doubles(struct tsc__h5 *h, const char *name, const double *v, size_t n);
int tsc__h5_attr_u64(struct tsc__h5 *h, const char *name, uint64_t v);

/* A sample's 16 values in the CSV's column order (TSC_CSV_HEADER). */
static inline void tsc__sample_columns(const tsk_sample *x, double v[16]) {
  v[0] = x->t_s;
  v[1] = x->p[TSK_AXIS_X];
  v[2] = x->p[TSK_AXIS_Y];
  v[3] = x->p[TSK_AXIS_THETA];
  for (int a = 0; a < 3; a++) {
    v[4 + a] = x->rho_m[a];
    v[7 + a] = x->rhodot_mps[a];
    v[10 + a] = x->rhoddot_mps2[a];
    v[13 + a] = x->tau_N[a];
  }
}

/* The shortest decimal that strtod reads back as exactly `v` ("0.1",
 * "-0", "1e-07", "inf", "nan"; at most 24 bytes), written to buf (at least
 * TSC__SHORTEST_MAX bytes: it writes past its text) and NUL-terminated;
 * returns its length. shortest.cpp: Dragonbox's
 * digits laid out as std::to_chars lays them out; _reference is
 * std::to_chars itself (libstdc++'s Ryu), the same text, slower. */
enum { TSC__SHORTEST_MAX = 64 };
/* Bytes of buffer tsc__csv_rows needs a sample (a row is at most 16 * 25). */
enum { TSC__CSV_ROW_MAX = 512 };
#ifdef __cplusplus
extern "C" {
#endif
size_t tsc__shortest(double v, char *buf);
size_t tsc__shortest_reference(double v, char *buf);
/* n samples as CSV rows (no NUL) into buf (at least n * TSC__CSV_ROW_MAX
 * bytes); returns the bytes written. csv_rows.cpp. */
size_t tsc__csv_rows(const tsk_sample *s, size_t n, char *buf);
/* n samples as CSV rows to f, formatted cap_rows at a time into buf (at
 * least cap_rows * TSC__CSV_ROW_MAX bytes), one fwrite each. Returns 0, or
 * -1 on a stream error (errno set). csv.c. */
int tsc__csv_write_blocks(FILE *f, const tsk_sample *s, size_t n, char *buf, size_t cap_rows);
#ifdef __cplusplus
}
#endif

#endif
