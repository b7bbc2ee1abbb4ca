/* Small helpers every thread uses: clock, queues, request lifetime. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "record_play.h"
#include "server.h"

double tsd_now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void tsd_queue_push(tsd_queue *q, tsd_request *r) {
  r->next = NULL;
  if (q->tail)
    q->tail->next = r;
  else
    q->head = r;
  q->tail = r;
  q->length++;
}

tsd_request *tsd_queue_pop(tsd_queue *q) {
  tsd_request *r = q->head;
  if (!r)
    return NULL;
  q->head = r->next;
  if (!q->head)
    q->tail = NULL;
  q->length--;
  r->next = NULL;
  return r;
}

bool tsd_queue_remove(tsd_queue *q, tsd_request *r) {
  tsd_request *prev = NULL;
  for (tsd_request *it = q->head; it; prev = it, it = it->next) {
    if (it != r)
      continue;
    if (prev)
      prev->next = it->next;
    else
      q->head = it->next;
    if (q->tail == it)
      q->tail = prev;
    q->length--;
    it->next = NULL;
    return true;
  }
  return false;
}

tsd_request *tsd_request_new(void) { return calloc(1, sizeof(tsd_request)); }

void tsd_status_link(tsd_server *srv, tsd_request *r, trishake_RequestState state,
                     trishake_Reason reason, const char *message, const tsd_status_extra *extra) {
  tsd_last_status *ls = &r->last_status;
  free(ls->message);
  ls->message = message && message[0] ? strdup(message) : NULL; /* NULL: re-sent without */
  ls->state = state;
  ls->reason = reason;
  ls->extra = extra ? *extra : (tsd_status_extra){0};
  ls->status_seq = r->status_seq;
  if (r->status_owner)
    return;
  r->status_owner = srv;
  r->active_prev = NULL;
  r->active_next = srv->active_statuses;
  if (srv->active_statuses)
    srv->active_statuses->active_prev = r;
  srv->active_statuses = r;
}

void tsd_status_unlink(tsd_request *r) {
  tsd_server *srv = r->status_owner;
  if (srv) {
    if (r->active_prev)
      r->active_prev->active_next = r->active_next;
    else
      srv->active_statuses = r->active_next;
    if (r->active_next)
      r->active_next->active_prev = r->active_prev;
    r->status_owner = NULL;
    r->active_prev = r->active_next = NULL;
  }
  free(r->last_status.message);
  r->last_status.message = NULL;
}

void tsd_request_free(tsd_request *r) {
  if (!r)
    return;
  if (r->status_owner) {
    tsd_server *srv = r->status_owner;
    pthread_mutex_lock(&srv->status_lock);
    tsd_status_unlink(r);
    pthread_mutex_unlock(&srv->status_lock);
  }
  free(r->last_status.message);
  for (int a = 0; a < 3; a++)
    free(r->harm[a]);
  tsd_record_release(r);
  free(r);
}

static void cond_wait(pthread_cond_t *cond, pthread_mutex_t *lock, double timeout_s) {
  /* The condition variables use CLOCK_MONOTONIC (set in main.c), so a
   * wall-clock step cannot stretch a wait. */
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  long long ns = (long long)(timeout_s * 1e9) + ts.tv_nsec;
  ts.tv_sec += (time_t)(ns / 1000000000LL);
  ts.tv_nsec = (long)(ns % 1000000000LL);
  int rc = pthread_cond_timedwait(cond, lock, &ts);
  (void)rc; /* ETIMEDOUT or a wakeup: callers re-check their predicate */
}

void tsd_cond_wait_s(tsd_server *srv, double timeout_s) {
  cond_wait(&srv->cond, &srv->lock, timeout_s);
}

void tsd_cond_wait_predict_s(tsd_server *srv, double timeout_s) {
  cond_wait(&srv->predict_cond, &srv->lock, timeout_s);
}
