/* Zero-phase Butterworth high-pass and double integration in one GSL FFT. */
#include "internal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <math.h>
#include <string.h>

/* Displacement per acceleration at frequency f: the high-pass magnitude of a
 * Butterworth run forward and backward, 1 / (1 + (fc/f)^(2 order)), over
 * -omega^2. Written as 1 / (-(omega^2 + omega^2 (fc/f)^(2 order))) so it
 * stays finite down to the lowest bin. */
static double tsr__disp_per_acc(double f_hz, double corner_hz, int order) {
  const double omega = 2.0 * TSR__PI * f_hz;
  const double ratio = pow(corner_hz / f_hz, 2.0 * order);
  return -1.0 / (omega * omega * (1.0 + ratio));
}

int tsr__highpass_double_integrate(const double *acc, size_t n, size_t pad, double dt_s,
                                   double corner_hz, int order, double *work, size_t nfft,
                                   double *disp) {
  memset(work, 0, nfft * sizeof *work);
  memcpy(work + pad, acc, n * sizeof *acc);
  if (gsl_fft_real_radix2_transform(work, 1, nfft) != GSL_SUCCESS) return TSR_EINVAL;
  /* half-complex layout: work[k] = Re_k (k <= nfft/2), work[nfft-k] = Im_k */
  const double df_hz = 1.0 / ((double)nfft * dt_s);
  work[0] = 0.0;
  for (size_t k = 1; k <= nfft / 2; k++) {
    const double h = tsr__disp_per_acc((double)k * df_hz, corner_hz, order);
    work[k] *= h;
    if (k < nfft / 2) work[nfft - k] *= h;
  }
  if (gsl_fft_halfcomplex_radix2_inverse(work, 1, nfft) != GSL_SUCCESS) return TSR_EINVAL;
  memcpy(disp, work + pad, n * sizeof *disp);
  return TSR_OK;
}
