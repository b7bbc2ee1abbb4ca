/*
 * trishake client library, plots (prefix tsc_plot_): PNG pictures of one
 * played record, drawn by gnuplot (Debian gnuplot-nox; its pngcairo
 * terminal, or png where a build lacks cairo) run as a child process on a
 * script and a data file in a temporary directory. No shell is involved:
 * paths and titles reach gnuplot inside its own quoted strings.
 *
 *   ground.png  ground displacement: x and y (mm), theta (deg) against t (s)
 *   rho.png     actuator displacements rho_j (mm) with the +-stroke lines
 *   tau.png     actuator forces tau_j (N) with the +-peak-force lines
 *
 * and of a run its table measured:
 *
 *   tracking.png  commanded and measured rho_j (mm), the error (um) below
 *   spectrum.png  two 5 %-damped response spectra, x and y, against the
 *                 period: a run's commanded and achieved platform
 *                 acceleration, a prediction's scaled record and commanded
 */
#ifndef TRISHAKE_PLOT_H
#define TRISHAKE_PLOT_H

#include <stddef.h>

#include "trishake/client.h"
#include "trishake/model.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { TSC_PLOT_GROUND = 0, TSC_PLOT_RHO, TSC_PLOT_TAU, TSC_PLOT_COUNT };

/* File name of picture `which` ("ground.png", ...), NULL out of range. */
const char *tsc_plot_file_name(int which);

/* Most rows handed to gnuplot: longer runs keep, per time bucket, the rows
 * where any plotted quantity has its minimum or maximum, so that no peak
 * is lost from the picture. */
enum { TSC_PLOT_MAX_BUCKETS = 1500 };

/* Draws the three pictures of samples s[0 .. n-1] (n >= 2) into directory
 * `dir` (which must exist), with the limit lines of `lim` and `title`
 * (any text; shown literally) above each. Returns 0, or -1 with err (no
 * gnuplot, gnuplot failed: its first line of output, I/O). */
int tsc_plot_record(const char *dir, const char *title, const tsk_sample *s, size_t n,
                    const tsk_limits *lim, char *err, size_t err_size);

/* tracking.png from the measured writer's file at `measured_path`
 * (trishake/measured.h) in `format`, CSV or HDF5, into `dir`. Returns 0, or
 * -1 with err as above (for HDF5 also: not such a file). */
int tsc_plot_tracking(const char *dir, const char *title, const char *measured_path,
                      tsc_format format, char *err, size_t err_size);

/* Two response spectra at np periods (s), m/s^2, each [0] x, [1] y: the
 * reference (drawn dashed) and the one compared with it, with the names
 * the picture gives them ("commanded", "achieved"). */
typedef struct tsc_plot_spectra {
  size_t np;
  const double *periods_s;
  const double *reference[2], *compared[2];
  const char *reference_name, *compared_name;
} tsc_plot_spectra;

/* spectrum.png of `sp` (np >= 2, both names set) into `dir`. Returns 0, or
 * -1 with err. */
int tsc_plot_spectrum(const char *dir, const char *title, const tsc_plot_spectra *sp, char *err,
                      size_t err_size);

#ifdef __cplusplus
}
#endif

#endif /* TRISHAKE_PLOT_H */
