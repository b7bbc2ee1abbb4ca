/* Baseline and taper steps of the processing. */
#include "internal.h"

#include <math.h>

void tsr__detrend(double *x, size_t n) {
  if (n < 2) return;
  const double kc = 0.5 * (double)(n - 1); /* centred index: slope and mean decouple */
  double sy = 0.0, sky = 0.0, skk = 0.0;
  for (size_t k = 0; k < n; k++) {
    const double u = (double)k - kc;
    sy += x[k];
    sky += u * x[k];
    skk += u * u;
  }
  const double mean = sy / (double)n, slope = sky / skk;
  for (size_t k = 0; k < n; k++) x[k] -= mean + slope * ((double)k - kc);
}

/* Applies w(k / m) to x[k] and x[n-1-k], k < m. */
static void tsr__taper_ends(double *x, size_t n, size_t m, double (*w)(double)) {
  if (m > n / 2) m = n / 2;
  for (size_t k = 0; k < m; k++) {
    const double g = w((double)k / (double)m);
    x[k] *= g;
    x[n - 1 - k] *= g;
  }
}

static double tsr__half_cosine(double s) { return 0.5 * (1.0 - cos(TSR__PI * s)); }

static double tsr__quintic(double s) { return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s); }

void tsr__cosine_taper(double *x, size_t n, size_t m) {
  tsr__taper_ends(x, n, m, tsr__half_cosine);
}

void tsr__rest_taper(double *x, size_t n, size_t m) { tsr__taper_ends(x, n, m, tsr__quintic); }

size_t tsr__pow2_at_least(size_t n, size_t limit) {
  size_t p = 1;
  while (p < n) {
    if (p > limit / 2) return 0;
    p *= 2;
  }
  return p <= limit ? p : 0;
}
