/* Internals of the plot module (prefix tsc__plot_). */
#ifndef TRISHAKE_PLOT_INTERNAL_H
#define TRISHAKE_PLOT_INTERNAL_H

#include <stdbool.h>
#include <stdio.h>

#include "trishake/plot.h"

/* Quantities per data row after t: x, y, theta, rho_1..3, tau_1..3. */
enum { TSC__PLOT_NQ = 9 };

/* Writes the data file (comma separated, no header): every sample, or the
 * extremes of each bucket when there are many (TSC_PLOT_MAX_BUCKETS).
 * Returns 0 or -1 on a stream error. */
int tsc__plot_write_data(FILE *f, const tsk_sample *s, size_t n);

/* Writes `text` as a gnuplot single-quoted string: quotes doubled, control
 * characters (a newline would end the command) shown as spaces. Returns 0
 * or -1. */
int tsc__plot_quote(FILE *f, const char *text);

/* Largest |rho_j| (m) and |tau_j| (N) over the samples. */
void tsc__plot_peaks(const tsk_sample *s, size_t n, double *rho_m, double *tau_N);

/* Writes the script that draws the three pictures into out_dir from
 * data_path; peak_rho_m and peak_tau_N decide whether the limit lines fit
 * on the same scale. Returns 0 or -1 on a stream error. */
int tsc__plot_write_script(FILE *f, const char *data_path, const char *out_dir, const char *title,
                           const tsk_limits *lim, double peak_rho_m, double peak_tau_N);

/* What every script starts with: the terminal, CSV data, grid, key, line
 * styles 1-3 (actuators, axes) and 9 (limits). */
extern const char tsc__plot_preamble[];
/* "set output '<dir>/<name>'"; "<lead>'<title>: <what>'". Return 0 or -1. */
int tsc__plot_output(FILE *f, const char *dir, const char *name);
int tsc__plot_title(FILE *f, const char *lead, const char *title, const char *what);

/* The scripts of a measured run's pictures (plot_measured.c). The
 * tracking picture's data: the measured CSV itself (binary false), or
 * rows of 10 doubles, t_s, rho_cmd_m[3], rho_m[3], err_m[3] (binary). */
int tsc__plot_tracking_script(FILE *f, const char *data_path, bool binary, const char *out_dir,
                              const char *title);
int tsc__plot_spectrum_data(FILE *f, const tsc_plot_spectra *sp);
int tsc__plot_spectrum_script(FILE *f, const char *data_path, const char *out_dir,
                              const char *title, const tsc_plot_spectra *sp);

#endif
