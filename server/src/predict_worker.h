/* Prediction workers: each takes a validated-fields predict request from
 * srv->predict_q, runs its prediction pass, and delivers every block to the
 * requesting client, as fast as that client takes them. */
#ifndef TSD_PREDICT_WORKER_H
#define TSD_PREDICT_WORKER_H

#include "server.h"

void *tsd_predict_worker_main(void *arg); /* arg: tsd_server * */

/* Waits (bounded) until both result writers of the sink have matched a
 * reader of the participant that wrote r. Returns 0, or -1 on timeout. */
struct tsd_sink;
int tsd_wait_requester(tsd_server *srv, const tsd_request *r, const struct tsd_sink *sink,
                       double timeout_s);

#endif
