/*
 * trishake-web's abort (prefix tsweb_aborter), with --allow-abort: one
 * thread owns every DDS session that may write a Control, one per bench (a
 * control names its bench, and under --secure its writer lives in the
 * bench's partition, so the permissions are checked per bench). An HTTP
 * thread hands it a job and waits for the answer, bounded; it holds no lock
 * of the lab meanwhile, and the lab's DDS thread is never held up by it.
 */
#ifndef TRISHAKE_WEB_ABORT_H
#define TRISHAKE_WEB_ABORT_H

#include <stddef.h>
#include <stdint.h>

#include "trishake/ddsclient.h"

typedef struct tsweb_aborter tsweb_aborter;

/* How long an abort waits for the daemon's reply (its session opened and
 * matched first, the first time a bench is aborted). */
#define TSWEB_ABORT_TIMEOUT_S 5.0
/* Jobs waiting at once: more are refused (TSWEB_ABORT_BUSY). */
enum { TSWEB_ABORT_JOBS_MAX = 16 };

typedef enum tsweb_abort_outcome {
  TSWEB_ABORT_ACCEPTED, /* the daemon did it (prepare: the session may abort) */
  TSWEB_ABORT_REFUSED,  /* the daemon refused: no such live request */
  TSWEB_ABORT_TIMEOUT,  /* no server, or no reply in time */
  TSWEB_ABORT_DENIED,   /* --secure: the identity may not write the bench's Control */
  TSWEB_ABORT_BUSY,     /* TSWEB_ABORT_JOBS_MAX jobs already wait */
  TSWEB_ABORT_ERROR,    /* a DDS error, no memory, the gateway stopping */
} tsweb_abort_outcome;

typedef struct tsweb_abort_answer {
  tsweb_abort_outcome outcome;
  tsdc_abort_result res; /* ACCEPTED, REFUSED: the daemon's reply */
  char err[1536];        /* the others: why, one line */
} tsweb_abort_answer;

/* The thread, for `domain` with the identity in secure_dir (NULL: none).
 * NULL with err on failure. */
tsweb_aborter *tsweb_aborter_start(uint32_t domain, const char *secure_dir, char *err,
                                   size_t err_size);
/* Opens bench's control session now, to learn whether the identity may
 * abort there: ACCEPTED when it may, else the outcome with ans->err. Waits
 * up to timeout_s (the session's creation is not bounded by it). */
tsweb_abort_outcome tsweb_aborter_prepare(tsweb_aborter *a, const char *bench, double timeout_s,
                                          tsweb_abort_answer *ans);
/* Aborts request_id on bench (both 1 to TSDC_ID_MAX - 1 bytes), waiting up
 * to timeout_s for the daemon's reply; returns ans->outcome. */
tsweb_abort_outcome tsweb_aborter_abort(tsweb_aborter *a, const char *bench,
                                        const char *request_id, double timeout_s,
                                        tsweb_abort_answer *ans);
/* Stops the thread (waiting jobs get ERROR) and closes the sessions. */
void tsweb_aborter_stop(tsweb_aborter *a);

#endif
