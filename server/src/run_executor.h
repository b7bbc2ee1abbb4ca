/* Runs: a validator thread gives each run request its prediction pass (so
 * that a run waiting behind another is refused at once if it would break a
 * limit), then the run thread executes validated runs one at a time, paced
 * by CLOCK_MONOTONIC at the sample rate. */
#ifndef TSD_RUN_EXECUTOR_H
#define TSD_RUN_EXECUTOR_H

#include "server.h"

void *tsd_run_validator_main(void *arg); /* arg: tsd_server * */
void *tsd_run_thread_main(void *arg);    /* arg: tsd_server * */

/* Republishes REQ_QUEUED with the current positions of every waiting run
 * (caller holds srv->lock). */
void tsd_run_queue_renumber(tsd_server *srv);

#endif
