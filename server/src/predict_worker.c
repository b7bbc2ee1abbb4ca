#include "predict_worker.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "publish.h"
#include "routes.h"
#include "validate.h"

int tsd_wait_requester(tsd_server *srv, const tsd_request *r, const tsd_sink *sink,
                       double timeout_s) {
  double deadline = tsd_now_s() + timeout_s;
  for (;;) {
    if (tsw_writer_reaches_publisher(sink->wr_cmd, srv->rd_request, r->requester) == 1 &&
        tsw_writer_reaches_publisher(sink->wr_force, srv->rd_request, r->requester) == 1)
      return 0;
    if (tsd_now_s() > deadline)
      return -1;
    dds_sleepfor(DDS_MSECS(1)); /* discovery: milliseconds on loopback */
  }
}

typedef enum { GO_ON, STOP_ABORT, STOP_SHUTDOWN, STOP_CLIENT_LOST } verdict;

static verdict should_stop(tsd_server *srv, tsd_request *r) {
  pthread_mutex_lock(&srv->lock);
  verdict v = srv->stopping ? STOP_SHUTDOWN : r->abort_requested ? STOP_ABORT : GO_ON;
  pthread_mutex_unlock(&srv->lock);
  return v;
}

/* Writes one sample to a per-client KEEP_ALL writer: a timeout means that
 * client is not taking data; retry until it does, it goes away, the
 * request is stopped, or client_timeout_s pass without progress. */
static verdict write_with_flow_control(tsd_server *srv, tsd_request *r, const tsd_sink *sink,
                                       dds_entity_t wr, const void *sample) {
  double give_up = tsd_now_s() + srv->cfg.client_timeout_s;
  for (;;) {
    dds_return_t rc = dds_write(wr, sample);
    if (rc >= 0)
      return GO_ON;
    verdict v = should_stop(srv, r);
    if (v != GO_ON)
      return v;
    if (rc != DDS_RETCODE_TIMEOUT) {
      tsd_logf(&srv->log, TSD_ERROR, "%s: writing a block: %s", r->request_id,
               dds_strretcode(rc));
      return STOP_CLIENT_LOST;
    }
    if (tsw_writer_reaches_publisher(wr, srv->rd_request, r->requester) != 1 ||
        tsd_now_s() > give_up)
      return STOP_CLIENT_LOST;
    (void)sink;
  }
}

static void finish(tsd_server *srv, tsd_request *r, verdict v, uint64_t done, const char *msg) {
  tsd_status_extra ex = {.samples_done = done, .with_summary = true};
  switch (v) {
  case GO_ON:
    tsd_status_publish(srv, r, trishake_REQ_DONE, trishake_REASON_NONE, msg, &ex);
    break;
  case STOP_ABORT:
    tsd_status_publish(srv, r, trishake_REQ_ABORTED, trishake_REASON_ABORT_REQUESTED,
                       "aborted on request", &ex);
    break;
  case STOP_SHUTDOWN:
    tsd_status_publish(srv, r, trishake_REQ_FAILED, trishake_REASON_SHUTDOWN,
                       "the server is shutting down", &ex);
    break;
  case STOP_CLIENT_LOST:
    tsd_status_publish(srv, r, trishake_REQ_FAILED, trishake_REASON_CLIENT_LOST,
                       "the client stopped taking results", &ex);
    break;
  }
}

static void serve_kept(tsd_server *srv, tsd_request *r, tsd_blockbuf *buf,
                       const tsk_sample *kept);

/* Memory for keeping a prediction between its pass and its delivery, from
 * the budget cache_mb (guarded by srv->lock); NULL when it does not fit:
 * the samples are then computed twice. */
static tsk_sample *cache_take(tsd_server *srv, uint64_t n) {
  size_t bytes = (size_t)n * sizeof(tsk_sample);
  tsk_sample *mem = NULL;
  pthread_mutex_lock(&srv->lock);
  if (bytes <= srv->cache_free_bytes && (mem = malloc(bytes)) != NULL)
    srv->cache_free_bytes -= bytes;
  pthread_mutex_unlock(&srv->lock);
  return mem;
}

static void cache_give(tsd_server *srv, tsk_sample *mem, uint64_t n) {
  if (!mem)
    return;
  free(mem);
  pthread_mutex_lock(&srv->lock);
  srv->cache_free_bytes += (size_t)n * sizeof(tsk_sample);
  pthread_mutex_unlock(&srv->lock);
}

static void serve(tsd_server *srv, tsd_request *r, tsd_blockbuf *buf) {
  verdict early = should_stop(srv, r); /* aborted while it waited */
  if (early != GO_ON) {
    finish(srv, r, early, 0, NULL);
    return;
  }
  tsk_sample *kept = cache_take(srv, r->n_samples);
  serve_kept(srv, r, buf, kept);
  cache_give(srv, kept, r->n_samples);
}

static void serve_kept(tsd_server *srv, tsd_request *r, tsd_blockbuf *buf, const tsk_sample *kept) {
  tsd_verdict vd;
  if (tsd_prediction_pass_keep(srv, r, &vd, (tsk_sample *)kept) < 0) {
    tsd_status_publish(srv, r, trishake_REQ_REJECTED, vd.reason, vd.message,
                       &(tsd_status_extra){.with_summary = true});
    return;
  }
  tsd_sink sink;
  tsd_sink_acquire(srv, r, true, &sink);
  if (tsd_wait_requester(srv, r, &sink, 5.0) < 0) {
    finish(srv, r, STOP_CLIENT_LOST, 0, NULL);
    tsd_sink_release(srv, &sink);
    return;
  }
  tsd_status_publish(srv, r, trishake_REQ_ACCEPTED, trishake_REASON_NONE, vd.message,
                     &(tsd_status_extra){.with_summary = true});
  const uint32_t bs = srv->cfg.block_size;
  verdict v = GO_ON;
  uint64_t k = 0;
  double next_progress = tsd_now_s() + 1.0;
  tsk_diag diag = {{0}};
  for (uint32_t seq = 0; k < r->n_samples && v == GO_ON; seq++) {
    uint32_t count = (uint32_t)(r->n_samples - k < bs ? r->n_samples - k : bs);
    if (kept) {
      memcpy(buf->samples, kept + k, count * sizeof *kept);
    } else if (tsk_predict_block(&srv->model, &r->profile, r->rate_hz, k, count, buf->samples,
                                 NULL, &diag) < 0) {
      /* The pass accepted every sample, so this cannot happen; say so
       * rather than send a partial block. */
      tsd_logf(&srv->log, TSD_ERROR, "%s: %s", r->request_id, diag.msg);
      tsd_status_publish(srv, r, trishake_REQ_FAILED, trishake_REASON_INTERNAL, diag.msg,
                         &(tsd_status_extra){.samples_done = k});
      tsd_sink_release(srv, &sink);
      return;
    }
    tsd_blockbuf_prepare(buf, r, seq, k, count, k + count == r->n_samples);
    v = write_with_flow_control(srv, r, &sink, sink.wr_cmd, &buf->cmd);
    if (v == GO_ON)
      v = write_with_flow_control(srv, r, &sink, sink.wr_force, &buf->force);
    if (v == GO_ON)
      k += count;
    if (v == GO_ON && k < r->n_samples && tsd_now_s() > next_progress) {
      next_progress += 1.0;
      tsd_status_publish(srv, r, trishake_REQ_RUNNING, trishake_REASON_NONE, NULL,
                         &(tsd_status_extra){.samples_done = k});
    }
    if (v == GO_ON)
      v = should_stop(srv, r);
  }
  finish(srv, r, v, k, vd.message);
  tsd_sink_release(srv, &sink);
}

static void set_live(tsd_server *srv, tsd_request *r, tsd_request *value) {
  size_t n = sizeof srv->live_predicts / sizeof srv->live_predicts[0];
  for (size_t i = 0; i < n; i++)
    if (srv->live_predicts[i] == (value ? NULL : r)) {
      srv->live_predicts[i] = value;
      return;
    }
}

void *tsd_predict_worker_main(void *arg) {
  tsd_server *srv = arg;
  tsd_blockbuf buf;
  if (tsd_blockbuf_init(&buf, srv->cfg.block_size) < 0) {
    tsd_logf(&srv->log, TSD_ERROR, "predict worker: out of memory");
    return NULL;
  }
  pthread_mutex_lock(&srv->lock);
  while (!srv->stopping) {
    tsd_request *r = tsd_queue_pop(&srv->predict_q);
    if (!r) {
      tsd_cond_wait_s(srv, 1.0);
      continue;
    }
    set_live(srv, r, r);
    pthread_mutex_unlock(&srv->lock);
    serve(srv, r, &buf);
    pthread_mutex_lock(&srv->lock);
    set_live(srv, r, NULL);
    pthread_mutex_unlock(&srv->lock);
    tsd_request_free(r);
    pthread_mutex_lock(&srv->lock);
  }
  pthread_mutex_unlock(&srv->lock);
  tsd_blockbuf_fini(&buf);
  return NULL;
}
