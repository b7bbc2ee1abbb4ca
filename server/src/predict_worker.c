#include "predict_worker.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cache.h"
#include "journal.h"
#include "life_set.h"
#include "pass.h"
#include "publish.h"
#include "routes.h"
#include "threads.h"
#include "validate.h"

int tsd_wait_requester(tsd_server *srv, const tsd_request *r, const tsd_sink *sink,
                       double timeout_s) {
  double deadline = tsd_now_s() + timeout_s;
  for (;;) {
    if (tsd_sink_reaches(srv, sink, r->requester))
      return 0;
    if (tsd_now_s() > deadline || tsd_client_lost(srv, r->requester, NULL))
      return -1;
    dds_sleepfor(DDS_MSECS(1)); /* discovery: milliseconds on loopback */
  }
}

typedef enum { GO_ON, STOP_ABORT, STOP_SHUTDOWN, STOP_CLIENT_LOST } verdict;

static verdict should_stop(tsd_server *srv, tsd_request *r) {
  return atomic_load(&srv->stopping)        ? STOP_SHUTDOWN
         : atomic_load(&r->abort_requested) ? STOP_ABORT
                                            : GO_ON;
}

/* How delivery went, for the debug log. */
typedef struct delivery_stats {
  uint32_t writes, waited; /* writes; those that took > 1 ms (flow control) */
  uint32_t timeouts;       /* writes that ran into max_blocking_time */
  double write_s, max_write_s;
} delivery_stats;

/* Writes one sample to a per-client KEEP_ALL writer: a timeout means that
 * client is not taking data; retry until it does, it goes away, the
 * request is stopped, or client_timeout_s pass without progress. */
static verdict write_with_flow_control(tsd_server *srv, tsd_request *r, dds_entity_t wr,
                                       const void *sample, delivery_stats *ds) {
  double t0 = tsd_now_s(), give_up = t0 + srv->cfg.client_timeout_s;
  verdict v = GO_ON;
  for (;;) {
    dds_return_t rc = dds_write(wr, sample);
    if (rc >= 0)
      break;
    if ((v = should_stop(srv, r)) != GO_ON)
      break;
    if (rc != DDS_RETCODE_TIMEOUT) {
      tsd_logf(&srv->log, TSD_ERROR, "%s: writing a block: %s", r->request_id,
               dds_strretcode(rc));
      v = STOP_CLIENT_LOST;
      break;
    }
    ds->timeouts++;
    /* A dead client stays matched until its participant's lease ends
     * (10 s); its request writer's liveliness says so within ~1 s. */
    if (tsd_client_lost(srv, r->requester, NULL) ||
        tsw_writer_reaches_publisher(wr, srv->rd_request, r->requester) != 1 ||
        tsd_now_s() > give_up) {
      v = STOP_CLIENT_LOST;
      break;
    }
  }
  double dt = tsd_now_s() - t0;
  ds->writes++;
  ds->write_s += dt;
  ds->waited += dt > 1e-3;
  if (dt > ds->max_write_s)
    ds->max_write_s = dt;
  return v;
}

static void finish(tsd_server *srv, tsd_request *r, verdict v, uint64_t done, const char *msg) {
  static const struct {
    tsd_event ev;
    trishake_Reason reason;
    const char *message; /* NULL: msg */
  } end[] = {
      [GO_ON] = {TSD_EV_COMPLETE, trishake_REASON_NONE, NULL},
      [STOP_ABORT] = {TSD_EV_ABORT, trishake_REASON_ABORT_REQUESTED, "aborted on request"},
      [STOP_SHUTDOWN] = {TSD_EV_SHUTDOWN, trishake_REASON_SHUTDOWN, "the server is shutting down"},
      [STOP_CLIENT_LOST] = {TSD_EV_CLIENT_LOST, trishake_REASON_CLIENT_LOST,
                            "the client stopped taking results"},
  };
  (void)tsd_life_event(srv, r, end[v].ev,
                       &(tsd_note){end[v].reason, end[v].message ? end[v].message : msg,
                                   {.samples_done = done, .with_summary = true}});
}

/* A predict worker's own memory. */
typedef struct worker {
  tsd_blockbuf buf; /* blocks computed at delivery (nothing kept) */
  tsd_pass_job *pass;
} worker;

/* Samples k .. k + count - 1 of r computed again into buf's memory, packed
 * as the wire carries them. Returns as tsk_predict_columns. */
static int predict_block(tsd_server *srv, const tsd_request *r, tsd_blockbuf *buf, uint64_t k,
                         uint32_t count, tsk_diag *diag) {
  tsk_columns cols = tsd_packed_columns(buf->mem, count);
  return tsk_predict_columns(&srv->model, &r->profile, r->rate_hz, k, count, &cols, NULL, diag);
}

/* Delivers every block of r (its pass accepted it) to the client: from
 * `packed` (the pass kept the samples) or computed again block by block. */
static void deliver(tsd_server *srv, tsd_request *r, worker *w, const tsd_sink *sink,
                    const tsd_plan *plan, double *packed, const tsd_verdict *vd, double t_pass_s) {
  tsd_blockbuf *buf = &w->buf;
  if (tsd_wait_requester(srv, r, sink, 5.0) < 0) {
    finish(srv, r, STOP_CLIENT_LOST, 0, NULL);
    return;
  }
  double t_matched = tsd_now_s(), t_first = 0, t_write0 = 0;
  verdict v = GO_ON;
  uint64_t k = 0, n_blocks = tsd_plan_blocks(plan);
  double next_progress = tsd_now_s() + 1.0;
  tsk_diag diag = {{0}};
  delivery_stats ds = {0};
  for (uint64_t b = 0; b < n_blocks && v == GO_ON; b++) {
    uint32_t count = tsd_plan_count(plan, b), seq = (uint32_t)b;
    bool last = b + 1 == n_blocks;
    if (!packed && predict_block(srv, r, buf, k, count, &diag) < 0) {
      /* The pass accepted every sample, so this cannot happen; say so
       * rather than send a partial block. */
      tsd_logf(&srv->log, TSD_ERROR, "%s: %s", r->request_id, diag.msg);
      (void)tsd_life_event(srv, r, TSD_EV_ERROR,
                           &(tsd_note){trishake_REASON_INTERNAL, diag.msg, {.samples_done = k}});
      return;
    }
    tsd_blockbuf_prepare_packed(buf, r, seq, k, count, last,
                                packed ? packed + TSD_PACKED_DOUBLES * k : buf->mem);
    if (b == 0)
      t_write0 = tsd_now_s();
    v = write_with_flow_control(srv, r, sink->wr_cmd, &buf->cmd, &ds);
    if (v == GO_ON)
      v = write_with_flow_control(srv, r, sink->wr_force, &buf->force, &ds);
    if (b == 0) {
      t_first = tsd_now_s();
      /* After the first block rather than before it: the client's first
       * data does not wait for the status write (two topics are not
       * ordered for a reader anyway; RUNNING and DONE still come after). */
      tsd_life_progress(srv, r,
                        &(tsd_note){trishake_REASON_NONE, vd->message, {.with_summary = true}});
      (void)tsd_life_event(srv, r, TSD_EV_MOVE, NULL);
    }
    if (v == GO_ON)
      k += count;
    if (v == GO_ON && k < r->n_samples && tsd_now_s() > next_progress) {
      next_progress += 1.0;
      tsd_life_progress(srv, r, &(tsd_note){.extra = {.samples_done = k}});
    }
    if (v == GO_ON)
      v = should_stop(srv, r);
  }
  double t_end = tsd_now_s();
  finish(srv, r, v, k, vd->message);
  if (sink->route && (v == GO_ON || v == STOP_ABORT) && k > 0) {
    /* Done with this request's instance (one per request) on the client's
     * own writers: unregistered, so that neither they nor the client's
     * readers keep one per past request. After the final status, so it
     * costs the client nothing; not for a client that stopped taking data
     * (the unregistration would wait for it) nor at shutdown. */
    (void)dds_unregister_instance(sink->wr_cmd, &buf->cmd);
    (void)dds_unregister_instance(sink->wr_force, &buf->force);
  }
  tsd_logf(&srv->log, TSD_DEBUG,
           "predict %s: %llu samples, %llu blocks%s; pass %.0f us, queue and match %.0f us, first "
           "block written %.0f us after the request arrived (its writes %.0f us); delivery %.1f ms, "
           "%u writes %.1f ms, %u waited > 1 ms (max %.1f ms), %u timeouts",
           r->request_id, (unsigned long long)r->n_samples, (unsigned long long)n_blocks,
           packed ? "" : " (not kept: computed twice)", 1e6 * t_pass_s,
           1e6 * (t_matched - r->received_s - t_pass_s), 1e6 * (t_first - r->received_s),
           1e6 * (t_first - t_write0),
           1e3 * (t_end - t_matched), ds.writes, 1e3 * ds.write_s, ds.waited,
           1e3 * ds.max_write_s, ds.timeouts);
}

static void serve(tsd_server *srv, tsd_request *r, worker *w) {
  tsd_journal_record(srv, r, false, 0); /* off the dispatch thread, before any final status */
  verdict early = should_stop(srv, r); /* aborted while it waited */
  if (early != GO_ON) {
    finish(srv, r, early, 0, NULL);
    return;
  }
  /* The client's own writers first (created on its first request): their
   * discovery by the client then runs alongside the pass. A block that
   * arrives before the client knows its writer is dropped by the client
   * and sent again only after a heartbeat: measured ~100 ms stalls for
   * one-shot clients when the writers were created after the pass.
   * Creating writers sends nothing of the request. */
  tsd_sink sink;
  (void)tsd_sink_acquire(srv, r, true, &sink); /* shared writers on failure (logged) */
  tsd_plan plan;
  tsd_plan_init(&plan, r->n_samples, srv->cfg.block_size, srv->cfg.predict_block_size);
  tsd_region *kept =
      tsd_cache_take(srv, (size_t)r->n_samples * TSD_PACKED_DOUBLES * sizeof(double));
  double *packed = kept ? kept->mem : NULL;
  double t0 = tsd_now_s();
  tsd_verdict vd;
  const int prc = tsd_predict_pass(srv, r, &plan, packed, w->pass, &vd);
  if (prc < 0) {
    tsd_life_pass_end(srv, r, prc, &vd);
  } else {
    (void)tsd_life_event(srv, r, TSD_EV_VALID, NULL);
    deliver(srv, r, w, &sink, &plan, packed, &vd, tsd_now_s() - t0);
  }
  tsd_sink_release(srv, &sink);
  tsd_cache_give(srv, kept);
}

static unsigned served_for(tsd_request *r, void *ctx) {
  const dds_instance_handle_t *requester = ctx;
  return !r->life.run && r->requester == *requester && r->life.phase >= TSD_VALIDATING;
}

/* Predictions of `requester` being served now (caller holds srv->lock). */
static unsigned in_service(tsd_server *srv, dds_instance_handle_t requester) {
  return tsd_life_each(srv, served_for, &requester);
}

/* The next prediction to serve: the oldest request of the client with the
 * fewest predictions in service (caller holds srv->lock). Plain FIFO let a
 * client that wrote 400 requests at once delay another's first block by
 * the whole flood (measured 0.99 s); now by about one prediction's service. */
static tsd_request *pop_fair(tsd_server *srv) {
  tsd_request *best = NULL;
  unsigned best_n = UINT_MAX, n = 0;
  dds_instance_handle_t counted = DDS_HANDLE_NIL;
  for (tsd_request *r = srv->predict_q.head; r && best_n > 0; r = r->next) {
    if (!best || r->requester != counted) { /* a flood is one client: count it once */
      counted = r->requester;
      n = in_service(srv, counted);
    }
    if (n < best_n) {
      best = r;
      best_n = n;
    }
  }
  if (best)
    tsd_queue_remove(&srv->predict_q, best);
  return best;
}

void *tsd_predict_worker_main(void *arg) {
  tsd_server *srv = arg;
  tsd_thread_role(srv, TSD_ROLE_BATCH);
  worker w;
  uint32_t cap = srv->cfg.block_size > srv->cfg.predict_block_size ? srv->cfg.block_size
                                                                    : srv->cfg.predict_block_size;
  w.pass = tsd_pass_job_new();
  if (!w.pass || tsd_blockbuf_init(&w.buf, cap) < 0) {
    tsd_logf(&srv->log, TSD_ERROR, "predict worker: out of memory");
    tsd_pass_job_free(w.pass);
    return NULL;
  }
  pthread_mutex_lock(&srv->lock);
  while (!srv->stopping) {
    tsd_request *r = pop_fair(srv);
    if (!r) {
      tsd_cond_wait_predict_s(srv, 1.0);
      if (!srv->predict_q.head && !srv->stopping) {
        /* Idle: give back kept-prediction memory nobody used for a while. */
        pthread_mutex_unlock(&srv->lock);
        tsd_cache_trim(srv, TSD_CACHE_IDLE_S);
        pthread_mutex_lock(&srv->lock);
      }
      continue;
    }
    /* In service from now on, for pop_fair. */
    (void)tsd_life_event(srv, r, TSD_EV_VALIDATE, NULL);
    pthread_mutex_unlock(&srv->lock);
    serve(srv, r, &w);
    tsd_request_free(r);
    pthread_mutex_lock(&srv->lock);
  }
  pthread_mutex_unlock(&srv->lock);
  tsd_blockbuf_fini(&w.buf);
  tsd_pass_job_free(w.pass);
  return NULL;
}
