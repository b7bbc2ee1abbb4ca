/* The CSV of samples: one writer for predicted (predict) and received
 * (submit) samples, so both files are the same format to the byte. */
#include "trishake/client.h"

#include <stdio.h>

int tsc_csv_write_header(FILE *f) { return fputs(TSC_CSV_HEADER, f) < 0 ? -1 : 0; }

int tsc_csv_write_samples(FILE *f, const tsk_sample *s, size_t n) {
  for (size_t i = 0; i < n; i++) {
    const tsk_sample *x = &s[i];
    /* One call per row: one stream lock, no intermediate buffer. %.17g
     * prints every double so that it reads back exactly. */
    int rc = fprintf(f,
                     "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                     "%.17g,%.17g,%.17g,%.17g\n",
                     x->t_s, x->p[TSK_AXIS_X], x->p[TSK_AXIS_Y], x->p[TSK_AXIS_THETA], x->rho_m[0],
                     x->rho_m[1], x->rho_m[2], x->rhodot_mps[0], x->rhodot_mps[1], x->rhodot_mps[2],
                     x->rhoddot_mps2[0], x->rhoddot_mps2[1], x->rhoddot_mps2[2], x->tau_N[0],
                     x->tau_N[1], x->tau_N[2]);
    if (rc < 0) return -1;
  }
  return 0;
}
