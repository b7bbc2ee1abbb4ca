/* Sampled records in requests: ProfileRequest.record (uniformly sampled
 * displacements) checked and turned into the request's motion source, a GSL
 * cubic spline from the records library, exactly as `trishake predict
 * --record` builds it offline. */
#ifndef TSD_RECORD_PLAY_H
#define TSD_RECORD_PLAY_H

#include "server.h"
#include "validate.h"

/* Whether the request carries a record (any channel non-empty). */
bool tsd_record_present(const trishake_ProfileRequest *rq);

/* Checks rq->record (dt_s finite and > 0; every non-empty channel of the
 * same length, 2 .. max_samples; every value finite) and attaches its spline
 * and evaluator to r->profile.source. Returns 0, or -1 with v set
 * (REASON_RECORD_INVALID naming the field, or REASON_INTERNAL). r keeps
 * what it attached; tsd_request_free releases it. */
int tsd_record_attach(tsd_request *r, const trishake_ProfileRequest *rq, uint32_t max_samples,
                      tsd_verdict *v);

/* Releases what tsd_record_attach attached (no-op if nothing). */
void tsd_record_release(tsd_request *r);

#endif
