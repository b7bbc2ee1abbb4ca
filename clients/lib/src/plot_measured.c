/* The scripts of a measured run's pictures: tracking.png straight from
 * measured.csv (its columns, trishake/measured.h) or from measured.h5's
 * datasets as binary rows, spectrum.png from a data file of the spectra. */
#include <stdio.h>

#include "plot_internal.h"

/* The preamble, `data`, the output and its title. Returns 0 or -1. */
static int begin(FILE *f, const char *data_path, const char *out_dir, const char *name,
                 const char *lead, const char *title, const char *what) {
  int bad = fputs(tsc__plot_preamble, f) == EOF;
  bad |= fputs("data = ", f) == EOF || tsc__plot_quote(f, data_path) != 0 || fputc('\n', f) == EOF;
  bad |= tsc__plot_output(f, out_dir, name) != 0;
  bad |= tsc__plot_title(f, lead, title, what) != 0;
  return bad ? -1 : 0;
}

int tsc__plot_tracking_script(FILE *f, const char *data_path, bool binary, const char *out_dir,
                              const char *title) {
  int bad = begin(f, data_path, out_dir, "tracking.png", "set multiplot layout 2,1 title ",
                  title, "commanded (dashed) and measured rho, tracking error") != 0;
  /* rho_cmd j in column 1 + j, rho j in 4 + j, err j in 7 + j (SI), in
   * both forms of the data. */
  const char *src = binary ? "binary format='%10double'" : "skip 1";
  bad |= fputs("set lmargin 10\n"
               "unset xlabel\n"
               "set ylabel 'ρ (mm)'\n",
               f) == EOF;
  bad |= fprintf(f,
                 "plot data %s using 1:($2*1e3) with lines ls 1 dt 2 notitle, "
                 "'' %s using 1:($5*1e3) with lines ls 1 title 'ρ1', "
                 "'' %s using 1:($3*1e3) with lines ls 2 dt 2 notitle, "
                 "'' %s using 1:($6*1e3) with lines ls 2 title 'ρ2', "
                 "'' %s using 1:($4*1e3) with lines ls 3 dt 2 notitle, "
                 "'' %s using 1:($7*1e3) with lines ls 3 title 'ρ3'\n"
                 "set xlabel 't (s)'\n"
                 "set ylabel 'error (µm)'\n"
                 /* a constant error would lie on the frame */
                 "set offsets 0, 0, graph 0.05, graph 0.05\n"
                 "plot data %s using 1:($8*1e6) with lines ls 1 title 'err1', "
                 "'' %s using 1:($9*1e6) with lines ls 2 title 'err2', "
                 "'' %s using 1:($10*1e6) with lines ls 3 title 'err3'\n"
                 "unset multiplot\n"
                 "set output\n",
                 src, src, src, src, src, src, src, src, src) < 0;
  return bad ? -1 : 0;
}

int tsc__plot_spectrum_data(FILE *f, const tsc_plot_spectra *sp) {
  for (size_t j = 0; j < sp->np; j++)
    if (fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g\n", sp->periods_s[j], sp->reference[0][j],
                sp->compared[0][j], sp->reference[1][j], sp->compared[1][j]) < 0)
      return -1;
  return 0;
}

int tsc__plot_spectrum_script(FILE *f, const char *data_path, const char *out_dir,
                              const char *title, const tsc_plot_spectra *sp) {
  char what[160];
  (void)snprintf(what, sizeof what, "5 %%-damped PSA, %s (dashed) and %s", sp->reference_name,
                 sp->compared_name);
  int bad = begin(f, data_path, out_dir, "spectrum.png", "set title ", title, what) != 0;
  bad |= fputs("set logscale x\n"
               "set xlabel 'period (s)'\n"
               "set ylabel 'PSA (m/s²)'\n"
               "plot data using 1:2 with lines ls 1 dt 2 notitle, "
               "'' using 1:3 with lines ls 1 title 'x', "
               "'' using 1:4 with lines ls 2 dt 2 notitle, "
               "'' using 1:5 with lines ls 2 title 'y'\n"
               "set output\n",
               f) == EOF;
  return bad ? -1 : 0;
}
