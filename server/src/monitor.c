#include "monitor.h"

#include <errno.h>
#include <math.h>
#include <string.h>
#include <time.h>

#include "routes.h"
#include "server.h"

/* Fills st from the bench (caller holds srv->lock). */
static void snapshot(tsd_server *srv, trishake_BenchState *st, char *request_id, uint64_t seq) {
  tsd_bench *b = &srv->bench;
  if (b->ring && b->k_hi > b->k_lo) {
    double k_now = floor((tsd_now_s() - b->t_start_s) * b->rate_hz);
    uint64_t k = k_now <= (double)b->k_lo ? b->k_lo : (uint64_t)k_now;
    if (k >= b->k_hi)
      k = b->k_hi - 1;
    b->last = b->ring[k % b->ring_size];
  }
  st->bench_id = srv->cfg.bench_id;
  st->seq = seq;
  st->time_s = tsd_now_s();
  st->mode = b->mode;
  memcpy(request_id, b->request_id, TSD_ID_MAX);
  st->request_id = request_id;
  st->samples_done = b->samples_done;
  st->samples_total = b->samples_total;
  st->queue_length = srv->run_q.length;
  for (int j = 0; j < 3; j++) {
    st->pose[j] = b->last.p[j];
    st->rho_m[j] = b->last.rho_m[j];
    st->rhodot_mps[j] = b->last.rhodot_mps[j];
    st->tau_N[j] = b->last.tau_N[j];
  }
}

void *tsd_monitor_main(void *arg) {
  tsd_server *srv = arg;
  const double period = 1.0 / srv->cfg.monitor_rate_hz;
  struct timespec next;
  clock_gettime(CLOCK_MONOTONIC, &next);
  double last_gc = tsd_now_s();
  for (uint64_t seq = 0;; seq++) {
    trishake_BenchState st;
    char request_id[TSD_ID_MAX];
    pthread_mutex_lock(&srv->lock);
    bool stop = srv->stopping;
    if (!stop)
      snapshot(srv, &st, request_id, seq);
    pthread_mutex_unlock(&srv->lock);
    if (stop)
      break;
    dds_return_t rc = dds_write(srv->wr_state, &st);
    if (rc < 0)
      tsd_logf(&srv->log, TSD_WARN, "writing BenchState: %s", dds_strretcode(rc));
    if (tsd_now_s() - last_gc > 2.0) {
      tsd_routes_gc(srv);
      last_gc = tsd_now_s();
    }
    long long ns = next.tv_nsec + (long long)(period * 1e9);
    next.tv_sec += (time_t)(ns / 1000000000LL);
    next.tv_nsec = (long)(ns % 1000000000LL);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, NULL) == EINTR) {
    }
  }
  return NULL;
}
