#define _DEFAULT_SOURCE /* syscall(SYS_gettid): per-thread priorities */
#include "threads.h"

#include "life_set.h"

#include <errno.h>
#include <pthread.h>
#include <sched.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

void tsd_thread_role(tsd_server *srv, tsd_role role) {
  /* On Linux, PRIO_PROCESS with a thread id sets that thread's nice. */
  const pid_t tid = (pid_t)syscall(SYS_gettid);
  if (role == TSD_ROLE_RUN && srv->cfg.realtime) {
    /* Below the table's executor (50): on one machine, the table first. */
    const struct sched_param sp = {.sched_priority = TSD_RUN_RT_PRIORITY};
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (rc == 0) {
      tsd_logf(&srv->log, TSD_INFO, "run thread at SCHED_FIFO %d (--realtime on)",
               TSD_RUN_RT_PRIORITY);
      return;
    }
    tsd_logf(&srv->log, TSD_WARN,
             "--realtime on: no real-time priority for the run thread (%s): it keeps an "
             "ordinary one, and other work on this machine can delay its blocks",
             strerror(rc));
  }
  if (role != TSD_ROLE_BATCH) {
    /* Beside Cyclone's liveliness threads where allowed; elsewhere the
     * daemon's own nice, still above its batch threads. */
    (void)tsw_thread_raise(tid);
    return;
  }
  errno = 0;
  const int base = getpriority(PRIO_PROCESS, 0);
  if (errno == 0 && setpriority(PRIO_PROCESS, (id_t)tid, base + TSD_BATCH_NICE) == 0)
    return;
  if (!atomic_exchange(&srv->nice_failed, true))
    tsd_logf(&srv->log, TSD_WARN, "lowering batch threads' priority: %s", strerror(errno));
}

/* One bin a second, four bins: the last two full seconds and this one. */
void tsd_lateness_note(tsd_server *srv, double late_s) {
  const double now = tsd_now_s();
  const long sec = (long)floor(now);
  const unsigned us = late_s > 0 ? (unsigned)fmin(late_s * 1e6, 4e9) : 0;
  tsd_lateness *l = &srv->lateness;
  unsigned i = (unsigned)(sec & 3);
  if (atomic_load(&l->bin_sec[i]) != sec) {
    atomic_store(&l->bin_us[i], 0);
    atomic_store(&l->bin_sec[i], sec);
  }
  if (us > atomic_load(&l->bin_us[i]))
    atomic_store(&l->bin_us[i], us);
}

double tsd_lateness_recent_s(tsd_server *srv) {
  const long sec = (long)floor(tsd_now_s());
  tsd_lateness *l = &srv->lateness;
  unsigned worst = 0;
  for (unsigned i = 0; i < 4; i++) {
    long s = atomic_load(&l->bin_sec[i]);
    unsigned us = atomic_load(&l->bin_us[i]);
    if (sec - s <= 2 && us > worst)
      worst = us;
  }
  return 1e-6 * worst;
}

double tsd_starved_extra_s(tsd_server *srv) { return fmin(tsd_lateness_recent_s(srv), 0.3); }

bool tsd_client_lost(tsd_server *srv, dds_instance_handle_t requester, double *since_s) {
  return tsw_writer_lost_after(&srv->lost, requester,
                               1e-3 * TSW_LOST_GRACE_MS + tsd_starved_extra_s(srv), since_s);
}

typedef struct handles {
  dds_instance_handle_t *h;
  size_t n, cap;
  bool overflow;
} handles;

static int cmp_handle(const void *a, const void *b) {
  dds_instance_handle_t x = *(const dds_instance_handle_t *)a, y = *(const dds_instance_handle_t *)b;
  return x < y ? -1 : x > y;
}

static bool in_handles(void *ctx, dds_instance_handle_t h) {
  const handles *hs = ctx;
  return bsearch(&h, hs->h, hs->n, sizeof h, cmp_handle) != NULL;
}

static unsigned add_requester(tsd_request *r, void *ctx) {
  handles *hs = ctx;
  if (hs->n < hs->cap)
    hs->h[hs->n++] = r->requester;
  else
    hs->overflow = true;
  return 1;
}

void tsd_client_lost_prune(tsd_server *srv) {
  size_t cap = tsd_life_count(srv) + 16; /* a few more may begin meanwhile */
  handles hs = {.h = malloc(cap * sizeof *hs.h), .n = 0, .cap = cap};
  if (hs.h)
    (void)tsd_life_each(srv, add_requester, &hs);
  if (!hs.h || hs.overflow) {
    free(hs.h);
    return; /* keep them all this time */
  }
  qsort(hs.h, hs.n, sizeof *hs.h, cmp_handle);
  (void)tsw_lost_prune(&srv->lost, 5.0, in_handles, &hs);
  free(hs.h);
}
