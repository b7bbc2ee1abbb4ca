#include "pacing.h"

#include <stdlib.h>

int tsd_pacing_init(tsd_pacing *p, size_t expected) {
  p->n = 0;
  p->cap = expected < 16 ? 16 : expected;
  p->late_s = malloc(p->cap * sizeof *p->late_s);
  return p->late_s ? 0 : -1;
}

void tsd_pacing_fini(tsd_pacing *p) {
  free(p->late_s);
  p->late_s = NULL;
  p->n = p->cap = 0;
}

void tsd_pacing_add(tsd_pacing *p, double late_s) {
  if (p->n == p->cap) { /* a ramp-down never adds more than a few blocks */
    double *more = realloc(p->late_s, 2 * p->cap * sizeof *more);
    if (!more)
      return;
    p->late_s = more;
    p->cap *= 2;
  }
  p->late_s[p->n++] = late_s;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

void tsd_pacing_log(tsd_pacing *p, const tsd_log *log, const char *request_id, double rate_hz) {
  if (!p->late_s || p->n == 0)
    return;
  qsort(p->late_s, p->n, sizeof *p->late_s, cmp);
  size_t i99 = (size_t)((double)(p->n - 1) * 0.99);
  tsd_logf(log, TSD_INFO, "pacing %s: rate_hz=%g blocks=%zu late_us p50=%.1f p99=%.1f max=%.1f",
           request_id, rate_hz, p->n, 1e6 * p->late_s[(p->n - 1) / 2], 1e6 * p->late_s[i99],
           1e6 * p->late_s[p->n - 1]);
}
