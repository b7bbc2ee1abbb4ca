/* The prediction pass of a predict request, spread over the predict worker
 * and the pass helper threads, and the block layout its kept samples are
 * stored in so that delivery writes them without copying.
 *
 * Nothing is sent before the whole pass has run (a prediction that leaves
 * the workspace is rejected and nothing of it is sent): the helpers only
 * shorten the pass. Its verdict, summary and message are exactly those of
 * the sequential pass (tsd_prediction_pass): the per-thread summaries are
 * merged with the model's own rules (strict comparisons: the earliest
 * sample wins a tie), and a rejected request's summary and message are
 * recomputed sequentially up to the failing sample. */
#ifndef TSD_PASS_H
#define TSD_PASS_H

#include "server.h"
#include "validate.h"

/* Blocks of a prediction: block 0 has `first` samples (the run block size,
 * so the first block is as quick to send as ever), every other block
 * `rest` (the last one what is left). */
typedef struct tsd_plan {
  uint64_t n;
  uint32_t first, rest;
} tsd_plan;

void tsd_plan_init(tsd_plan *p, uint64_t n, uint32_t first, uint32_t rest);
uint64_t tsd_plan_blocks(const tsd_plan *p);
uint64_t tsd_plan_start(const tsd_plan *p, uint64_t block);
uint32_t tsd_plan_count(const tsd_plan *p, uint64_t block);

/* Kept samples, packed by block as the wire carries them: block b
 * (samples start .. start + count - 1) is 15 * count doubles at
 * packed + 15 * start: pose, rho_m, rhodot_mps, rhoddot_mps2, tau_N, each
 * 3 * count doubles, sample-major. */
enum { TSD_PACKED_DOUBLES = 15 };

/* The five arrays of the packed block of `count` samples at `block`. */
tsk_columns tsd_packed_columns(double *block, uint32_t count);

/* Starts `n` pass helper threads (0: none). Returns 0 or -1. */
int tsd_pass_pool_start(tsd_server *srv, uint32_t n);
void tsd_pass_pool_stop(tsd_server *srv);

/* The memory of one pass at a time (the per-thread summaries): one per
 * predict worker, reused by its every pass. Allocated
 * once because a malloc of it per request cost a 10-sample prediction's
 * pass 25-30 us (median, test VM) of its ~40. NULL: out of memory. */
typedef struct tsd_pass_job tsd_pass_job;
tsd_pass_job *tsd_pass_job_new(void);
void tsd_pass_job_free(tsd_pass_job *job); /* NULL: no-op */

/* The pass of predict request r (verdict as tsd_prediction_pass) in `job`,
 * keeping every sample in `packed` laid out by `plan` (NULL: nothing
 * kept); shared with the pass helpers from TSD_PASS_SHARED_MIN samples on,
 * below on the calling worker alone (where waking a helper and waiting for
 * its last chunk cost more than its half: server/README.md, "Performance").
 * Returns 0, -1 (v filled) or -2 (stopped: tsd_pass_stopped). */
enum { TSD_PASS_CHUNK_MAX = 256 };
#ifndef TSD_PASS_SHARED_MIN /* bench-pass builds pass.c with 1: always shared */
#define TSD_PASS_SHARED_MIN 16000
#endif
int tsd_predict_pass(tsd_server *srv, tsd_request *r, const tsd_plan *plan, double *packed,
                     tsd_pass_job *job, tsd_verdict *v);

#endif
