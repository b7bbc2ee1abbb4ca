/* The abort thread and its sessions (abort.h). */
#include "abort.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lab.h" /* TSWEB_BENCHES_MAX */

/* A job, shared by the HTTP thread that waits and the abort thread: whoever
 * lets go of it last frees it (refs, under the aborter's lock). */
typedef struct job {
  bool prepare_only, done;
  int refs;
  char bench[TSDC_ID_MAX], request_id[TSDC_ID_MAX];
  double deadline_s;
  tsweb_abort_answer ans;
} job;

/* A bench's control session: `matched` once tsdc_wait_server said so. */
typedef struct control {
  char bench[TSDC_ID_MAX];
  tsdc_session s;
  bool matched;
} control;

struct tsweb_aborter {
  pthread_mutex_t lock;
  pthread_cond_t work, answered;
  pthread_t thread;
  bool stopping;
  job *queue[TSWEB_ABORT_JOBS_MAX]; /* FIFO: queue[head .. head + n) */
  unsigned head, n;
  /* The thread's own, untouched by others while it runs. */
  uint32_t domain;
  char secure[4096];
  control *ctl[TSWEB_BENCHES_MAX];
  int n_ctl;
};

static void say(tsweb_abort_answer *ans, tsweb_abort_outcome oc, const char *why) {
  ans->outcome = oc;
  snprintf(ans->err, sizeof ans->err, "%s", why);
}

/* bench's session, opened if new; NULL with ans set when it cannot be. */
static control *control_of(tsweb_aborter *a, const char *bench, tsweb_abort_answer *ans) {
  for (int i = 0; i < a->n_ctl; i++)
    if (strcmp(a->ctl[i]->bench, bench) == 0) return a->ctl[i];
  if (a->n_ctl >= TSWEB_BENCHES_MAX) {
    say(ans, TSWEB_ABORT_ERROR, "too many benches to abort on");
    return NULL;
  }
  control *c = calloc(1, sizeof *c);
  if (!c) {
    say(ans, TSWEB_ABORT_ERROR, "out of memory");
    return NULL;
  }
  char err[1200]; /* with the bench and the hint, within ans->err */
  const int rc = tsdc_session_open(&c->s, a->domain, bench, "web", TSDC_USE_CONTROL,
                                   a->secure[0] ? a->secure : NULL, err, sizeof err);
  if (rc < 0) {
    free(c);
    const bool denied = rc == TSDC_DENIED;
    snprintf(ans->err, sizeof ans->err, "bench \"%s\": %s%s", bench, err,
             denied ? ": this identity may not publish trishake_Control in the bench's "
                      "partition (an operator's may)"
                    : "");
    ans->outcome = denied ? TSWEB_ABORT_DENIED : TSWEB_ABORT_ERROR;
    return NULL;
  }
  snprintf(c->bench, sizeof c->bench, "%s", bench);
  a->ctl[a->n_ctl++] = c;
  return c;
}

/* The DDS work of one job (the abort thread, no lock held). */
static void run_job(tsweb_aborter *a, job *j) {
  tsweb_abort_answer *ans = &j->ans;
  /* Past its deadline its HTTP client is told 504 (or has been): an abort
   * sent now would come as a surprise. */
  if (tsdc_now_s() >= j->deadline_s) {
    say(ans, TSWEB_ABORT_TIMEOUT, "waited too long behind other aborts: not sent");
    return;
  }
  control *c = control_of(a, j->bench, ans);
  if (!c) return;
  char err[1400];
  double left = j->deadline_s - tsdc_now_s();
  if (!c->matched) {
    if (tsdc_wait_server(&c->s, left > 0.001 ? left : 0.001, NULL, err, sizeof err) != TSDC_OK) {
      say(ans, TSWEB_ABORT_TIMEOUT, err);
      return;
    }
    c->matched = true;
  }
  if (j->prepare_only) {
    ans->outcome = TSWEB_ABORT_ACCEPTED;
    return;
  }
  left = j->deadline_s - tsdc_now_s();
  const tsdc_outcome oc =
      tsdc_abort(&c->s, j->request_id, left > 0.001 ? left : 0.001, &ans->res, err, sizeof err);
  if (oc == TSDC_OK)
    ans->outcome = ans->res.ok ? TSWEB_ABORT_ACCEPTED : TSWEB_ABORT_REFUSED;
  else
    say(ans, oc == TSDC_TIMEOUT ? TSWEB_ABORT_TIMEOUT : TSWEB_ABORT_ERROR, err);
}

/* Drops one reference to j (lock held). */
static void release(job *j) {
  if (--j->refs == 0) free(j);
}

static void *main_loop(void *arg) {
  tsweb_aborter *a = arg;
  pthread_mutex_lock(&a->lock);
  for (;;) {
    while (!a->stopping && a->n == 0) pthread_cond_wait(&a->work, &a->lock);
    if (a->stopping) break;
    job *j = a->queue[a->head];
    a->head = (a->head + 1) % TSWEB_ABORT_JOBS_MAX;
    a->n--;
    pthread_mutex_unlock(&a->lock);
    run_job(a, j);
    pthread_mutex_lock(&a->lock);
    j->done = true;
    pthread_cond_broadcast(&a->answered);
    release(j);
  }
  /* Stopping: who still waits is told so. */
  for (; a->n; a->n--, a->head = (a->head + 1) % TSWEB_ABORT_JOBS_MAX) {
    job *j = a->queue[a->head];
    say(&j->ans, TSWEB_ABORT_ERROR, "the gateway is stopping");
    j->done = true;
    release(j);
  }
  pthread_cond_broadcast(&a->answered);
  pthread_mutex_unlock(&a->lock);
  return NULL;
}

tsweb_aborter *tsweb_aborter_start(uint32_t domain, const char *secure_dir, char *err,
                                   size_t err_size) {
  tsweb_aborter *a = calloc(1, sizeof *a);
  if (!a) {
    snprintf(err, err_size, "out of memory");
    return NULL;
  }
  a->domain = domain;
  snprintf(a->secure, sizeof a->secure, "%s", secure_dir ? secure_dir : "");
  pthread_condattr_t ca;
  bool ok = pthread_condattr_init(&ca) == 0;
  ok = ok && pthread_condattr_setclock(&ca, CLOCK_MONOTONIC) == 0;
  ok = ok && pthread_mutex_init(&a->lock, NULL) == 0;
  ok = ok && pthread_cond_init(&a->work, NULL) == 0;
  ok = ok && pthread_cond_init(&a->answered, &ca) == 0;
  (void)pthread_condattr_destroy(&ca);
  ok = ok && pthread_create(&a->thread, NULL, main_loop, a) == 0;
  if (!ok) {
    snprintf(err, err_size, "starting the abort thread failed");
    free(a);
    return NULL;
  }
  return a;
}

/* Queues a job and waits for it until its deadline and a margin (the
 * thread may be finishing another job first). */
static tsweb_abort_outcome submit(tsweb_aborter *a, bool prepare_only, const char *bench,
                                  const char *request_id, double timeout_s,
                                  tsweb_abort_answer *ans) {
  memset(ans, 0, sizeof *ans);
  job *j = calloc(1, sizeof *j);
  if (!j) {
    say(ans, TSWEB_ABORT_ERROR, "out of memory");
    return ans->outcome;
  }
  j->prepare_only = prepare_only;
  snprintf(j->bench, sizeof j->bench, "%s", bench);
  snprintf(j->request_id, sizeof j->request_id, "%s", request_id ? request_id : "");
  j->deadline_s = tsdc_now_s() + timeout_s;
  j->refs = 2;
  struct timespec until;
  clock_gettime(CLOCK_MONOTONIC, &until);
  const long long ns = until.tv_nsec + (long long)((timeout_s + 1.0) * 1e9);
  until.tv_sec += (time_t)(ns / 1000000000LL);
  until.tv_nsec = (long)(ns % 1000000000LL);
  pthread_mutex_lock(&a->lock);
  if (a->stopping || a->n >= TSWEB_ABORT_JOBS_MAX) {
    const bool stopping = a->stopping;
    pthread_mutex_unlock(&a->lock);
    free(j);
    if (stopping)
      say(ans, TSWEB_ABORT_ERROR, "the gateway is stopping");
    else
      say(ans, TSWEB_ABORT_BUSY, "too many aborts waiting: try again");
    return ans->outcome;
  }
  a->queue[(a->head + a->n++) % TSWEB_ABORT_JOBS_MAX] = j;
  pthread_cond_signal(&a->work);
  while (!j->done)
    if (pthread_cond_timedwait(&a->answered, &a->lock, &until) != 0) break;
  if (j->done)
    *ans = j->ans;
  else
    say(ans, TSWEB_ABORT_TIMEOUT,
        "no answer in time (an abort already sent may still take effect: see the request's "
        "status)");
  release(j);
  pthread_mutex_unlock(&a->lock);
  return ans->outcome;
}

tsweb_abort_outcome tsweb_aborter_prepare(tsweb_aborter *a, const char *bench, double timeout_s,
                                          tsweb_abort_answer *ans) {
  return submit(a, true, bench, NULL, timeout_s, ans);
}

tsweb_abort_outcome tsweb_aborter_abort(tsweb_aborter *a, const char *bench,
                                        const char *request_id, double timeout_s,
                                        tsweb_abort_answer *ans) {
  return submit(a, false, bench, request_id, timeout_s, ans);
}

void tsweb_aborter_stop(tsweb_aborter *a) {
  if (!a) return;
  pthread_mutex_lock(&a->lock);
  a->stopping = true;
  pthread_cond_broadcast(&a->work);
  pthread_mutex_unlock(&a->lock);
  pthread_join(a->thread, NULL);
  for (int i = 0; i < a->n_ctl; i++) {
    tsdc_session_close(&a->ctl[i]->s);
    free(a->ctl[i]);
  }
  pthread_cond_destroy(&a->answered);
  pthread_cond_destroy(&a->work);
  pthread_mutex_destroy(&a->lock);
  free(a);
}
