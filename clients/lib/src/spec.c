/* SPEC = AMP:FREQ_HZ[:PHASE_DEG[:OFFSET]]: one harmonic of one axis. */
#include "trishake/client.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TSC__PI 3.14159265358979323846

enum { TSC__SPEC_MAX_FIELDS = 4 };
static const char *const tsc__field_names[TSC__SPEC_MAX_FIELDS] = {"AMP", "FREQ_HZ", "PHASE_DEG",
                                                                   "OFFSET"};

/* Reads one field starting at p, which must end at ':' or the end of the
 * SPEC. strtod alone would accept leading blanks, "nan", "inf" and stop
 * silently before junk; each of those is refused here. */
static int tsc__field(const char *p, int index, double *v, const char **end, char *err,
                      size_t err_size) {
  const char *name = tsc__field_names[index];
  size_t flen = strcspn(p, ":");
  if (flen == 0) {
    (void)snprintf(err, err_size, "%s: empty", name);
    return TSC_EXIT_USAGE;
  }
  char *stop = NULL;
  errno = 0;
  double x = isspace((unsigned char)*p) ? 0.0 : strtod(p, &stop);
  if (!stop || stop != p + flen) {
    (void)snprintf(err, err_size, "%s: not a number: '%.*s'", name, (int)flen, p);
    return TSC_EXIT_USAGE;
  }
  /* ERANGE with a finite result is underflow (1e-400 -> ~0): harmless for
   * a motion; overflow gives inf, refused with NaN here. */
  if (!isfinite(x)) {
    (void)snprintf(err, err_size, "%s: must be finite, got '%.*s'", name, (int)flen, p);
    return TSC_EXIT_USAGE;
  }
  *v = x;
  *end = stop;
  return TSC_EXIT_OK;
}

int tsc_spec_parse(int axis, const char *spec, tsk_harmonic *h, double *offset, char *err,
                   size_t err_size) {
  if (axis != TSK_AXIS_THETA && axis != TSK_AXIS_X && axis != TSK_AXIS_Y) {
    (void)snprintf(err, err_size, "no such axis %d", axis);
    return TSC_EXIT_USAGE;
  }
  if (!spec) {
    (void)snprintf(err, err_size, "missing SPEC");
    return TSC_EXIT_USAGE;
  }
  double v[TSC__SPEC_MAX_FIELDS] = {0.0, 0.0, 0.0, 0.0};
  int n_fields = 0;
  const char *p = spec;
  for (;;) {
    if (n_fields == TSC__SPEC_MAX_FIELDS) {
      (void)snprintf(err, err_size, "too many fields: at most AMP:FREQ_HZ:PHASE_DEG:OFFSET");
      return TSC_EXIT_USAGE;
    }
    const char *end;
    int st = tsc__field(p, n_fields, &v[n_fields], &end, err, err_size);
    if (st != TSC_EXIT_OK) return st;
    n_fields++;
    if (*end == '\0') break;
    p = end + 1; /* past the ':' */
  }
  if (n_fields < 2) {
    (void)snprintf(err, err_size, "needs at least AMP:FREQ_HZ");
    return TSC_EXIT_USAGE;
  }
  if (v[1] < 0.0) {
    (void)snprintf(err, err_size, "FREQ_HZ: must be >= 0, got %g", v[1]);
    return TSC_EXIT_USAGE;
  }
  /* The command line speaks mm and degrees; the model speaks m and rad. */
  const double to_si = axis == TSK_AXIS_THETA ? TSC__PI / 180.0 : 1e-3;
  h->amp = v[0] * to_si;
  h->freq_hz = v[1];
  h->phase_rad = v[2] * (TSC__PI / 180.0);
  *offset = v[3] * to_si;
  return TSC_EXIT_OK;
}
