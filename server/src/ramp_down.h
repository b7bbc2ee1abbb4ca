/* The ramp-down of an abort or a shutdown: from sample k_a on, the bench
 * follows p(t) = p_profile(t) * w(t), w a quintic from 1 to 0 over n_down
 * samples, so position, velocity and acceleration stay continuous (w' and
 * w'' are 0 at both ends) and the last sample is at rest at the reference
 * posture. */
#ifndef TSD_RAMP_DOWN_H
#define TSD_RAMP_DOWN_H

#include <stdint.h>

#include "trishake/model.h"

typedef struct tsd_ramp_down {
  uint64_t k_a;    /* first sample of the ramp-down */
  uint64_t n_down; /* its last sample is k_a + n_down (w = 0) */
} tsd_ramp_down;

/* Computes samples k0 .. k0+count-1 (all >= k_a) into out and adds them to
 * summary. Returns as tsk_inverse_dynamics. */
int tsd_ramp_down_block(const tsk_model *model, const tsk_profile *profile, double rate_hz,
                        const tsd_ramp_down *rd, uint64_t k0, size_t count, tsk_sample *out,
                        tsk_summary *summary, tsk_diag *diag);

#endif
