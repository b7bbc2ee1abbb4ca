#include "run_executor.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "journal.h"
#include "life_set.h"
#include "pacing.h"
#include "predict_worker.h"
#include "publish.h"
#include "threads.h"
#include "validate.h"

void tsd_run_queue_renumber(tsd_server *srv) {
  atomic_store(&srv->queue_length, srv->run_q.length);
  uint32_t pos = 1;
  for (tsd_request *r = srv->run_q.head; r; r = r->next, pos++)
    tsd_life_progress(srv, r,
                      &(tsd_note){.extra = {.queue_position = pos, .with_summary = true}});
}


void *tsd_run_validator_main(void *arg) {
  tsd_server *srv = arg;
  tsd_thread_role(srv, TSD_ROLE_BATCH);
  pthread_mutex_lock(&srv->lock);
  while (!srv->stopping) {
    tsd_request *r = tsd_queue_pop(&srv->validate_q);
    if (!r) {
      tsd_cond_wait_s(srv, 1.0);
      continue;
    }
    (void)tsd_life_event(srv, r, TSD_EV_VALIDATE, NULL);
    pthread_mutex_unlock(&srv->lock);
    /* Recorded here, not by the thread that takes requests (an fsync there
     * held up the aborts behind it), and before this thread can publish its
     * final status, which removes the record. */
    tsd_journal_record(srv, r, false, 0);
    tsd_verdict v;
    int rc = tsd_prediction_pass(srv, r, &v);
    if (rc == 0 && (atomic_load(&r->abort_requested) || atomic_load(&srv->stopping)))
      rc = tsd_pass_stopped(srv, r, &v); /* asked just as the pass ended */
    pthread_mutex_lock(&srv->lock);
    if (rc < 0) {
      srv->runs_pending--;
      tsd_life_pass_end(srv, r, rc, &v);
      tsd_request_free(r);
    } else {
      bool busy = srv->running || srv->run_q.length > 0;
      tsd_queue_push(&srv->run_q, r);
      atomic_store(&srv->queue_length, srv->run_q.length);
      (void)tsd_life_event(srv, r, TSD_EV_VALID,
                           busy ? &(tsd_note){.extra = {.queue_position = srv->run_q.length,
                                                        .with_summary = true}}
                                : NULL);
      pthread_cond_broadcast(&srv->cond);
    }
  }
  pthread_mutex_unlock(&srv->lock);
  return NULL;
}

static void sleep_until(double t_s) {
  struct timespec ts;
  ts.tv_sec = (time_t)t_s;
  ts.tv_nsec = (long)((t_s - (double)ts.tv_sec) * 1e9);
  if (ts.tv_nsec >= 1000000000L) {
    ts.tv_sec++;
    ts.tv_nsec -= 1000000000L;
  }
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
  }
}

typedef enum { END_DONE, END_ABORT, END_SHUTDOWN, END_CLIENT_LOST, END_FAULT, END_TABLE } run_end;

/* State of the run being executed. */
typedef struct run_ctx {
  tsd_server *srv;
  tsd_request *r;
  tsd_blockbuf buf;
  /* The ramp-down of an abort, a shutdown or a lost client: from sample
   * down_k on, the run's profile stopped over down_n samples (the last,
   * down_k + down_n, at rest). */
  uint64_t down_k, down_n;
  tsk_profile down_profile;
  bool ramping;
  run_end end;
  uint64_t n_end; /* samples this run will send */
  tsk_summary down_summary;
  tsd_pacing pacing;
  bool client_lost;    /* noticed (and logged) once */
  double lost_seen_s;  /* monotonic: when the liveliness listener noticed it */
  double lost_acted_s; /* monotonic: when this thread acted on it */
  bool table;          /* a table executes the run (--table required) */
  bool table_end;      /* the table stopped it, went off, died or fell silent */
  trishake_Reason table_reason;
  double t_start;      /* monotonic: sample 0 is due */
  uint64_t k_sent;     /* samples published */
  char message[512];
} run_ctx;

static void bench_store(run_ctx *c, uint64_t k0, uint32_t count) {
  tsd_bench *b = &c->srv->bench;
  pthread_mutex_lock(&c->srv->bench_lock);
  for (uint32_t i = 0; i < count; i++)
    b->ring[(k0 + i) % b->ring_size] = c->buf.samples[i];
  b->k_hi = k0 + count;
  if (b->k_hi > b->ring_size)
    b->k_lo = b->k_hi - b->ring_size;
  b->samples_total = c->n_end;
  b->mode = c->ramping ? trishake_BENCH_RAMPING_DOWN : trishake_BENCH_RUNNING;
  pthread_mutex_unlock(&c->srv->bench_lock);
}

/* Whether the run's client is gone, logged the first time; with the
 * abort policy that stops the run like an abort. */
static bool client_lost(run_ctx *c, uint64_t k) {
  tsd_server *srv = c->srv;
  if (c->client_lost || !tsd_client_lost(srv, c->r->requester, &c->lost_seen_s))
    return c->client_lost && srv->cfg.client_lost_policy == TSD_CLIENT_LOST_ABORT;
  c->client_lost = true;
  c->lost_acted_s = tsd_now_s();
  const bool abort = srv->cfg.client_lost_policy == TSD_CLIENT_LOST_ABORT;
  tsd_logf(&srv->log, abort ? TSD_WARN : TSD_INFO,
           "%s: client %s lost at t = %.4f s (liveliness noticed %.0f ms before this block); "
           "policy %s",
           c->r->request_id, c->r->client_name, (double)k / c->r->rate_hz,
           1e3 * (c->lost_acted_s - c->lost_seen_s),
           abort ? "abort: ramping down" : "continue: the run goes on");
  return abort;
}

/* Looks at abort, shutdown and a lost client before each block; starts the
 * ramp-down at the first sample not yet published (published commands are
 * the bench's). */
static void check_stop(run_ctx *c, uint64_t k) {
  tsd_server *srv = c->srv;
  bool lost = client_lost(c, k);
  pthread_mutex_lock(&srv->lock);
  bool stop = srv->stopping || c->r->abort_requested || lost;
  if (stop && !c->ramping)
    c->end = srv->stopping ? END_SHUTDOWN : c->r->abort_requested ? END_ABORT : END_CLIENT_LOST;
  pthread_mutex_unlock(&srv->lock);
  if (!stop || c->ramping)
    return;
  c->ramping = true;
  static const tsd_event stop_event[] = {[END_SHUTDOWN] = TSD_EV_SHUTDOWN,
                                         [END_ABORT] = TSD_EV_ABORT,
                                         [END_CLIENT_LOST] = TSD_EV_CLIENT_LOST};
  (void)tsd_life_event(srv, c->r, stop_event[c->end], NULL);
  const double rate = c->r->rate_hz;
  c->down_k = k;
  c->down_n = (uint64_t)llround(fmax(srv->cfg.abort_ramp_s, tsk_ramp_min_s(rate)) * rate);
  c->down_profile = tsk_profile_stopped(&c->r->profile, (double)k / rate, (double)c->down_n / rate);
  if (k + c->down_n + 1 < c->n_end)
    c->n_end = k + c->down_n + 1;
  static const char *const why[] = {[END_SHUTDOWN] = "shutdown", [END_ABORT] = "abort",
                                    [END_CLIENT_LOST] = "client lost"};
  tsd_logf(&srv->log, TSD_INFO, "%s: %s at t = %.4f s, ramping down over %.3f s",
           c->r->request_id, why[c->end],
           (double)k / c->r->rate_hz, (double)c->down_n / c->r->rate_hz);
}

static const double lease_s = 1e-3 * TSW_TABLE_LEASE_MS; /* the table's */

/* Whether feedback is overdue: the next block the table owes (numbered
 * like the commands) was due to have executed more than a lease and the
 * table's lag (TSD_TABLE_LAG_S) ago. A dead table is told sooner, by its
 * liveliness; this is for one alive but silent. */
static bool feedback_silent(const run_ctx *c, const tsd_measured *m, double now) {
  const uint64_t bs = c->srv->cfg.block_size;
  const uint64_t owed = m->k_end + bs < c->k_sent ? m->k_end + bs : c->k_sent;
  return owed > m->k_end && now > c->t_start + (double)owed / c->r->rate_hz + lease_s +
                                      TSD_TABLE_LAG_S + tsd_starved_extra_s(c->srv);
}

/* Whether the run's table stopped it itself, went off, died (its
 * liveliness) or fell silent; the first time, its reason and message are
 * kept and logged. Not during a shutdown: the main thread no longer takes
 * the table's samples then. */
static bool table_stopped(run_ctx *c) {
  if (!c->table || c->table_end)
    return c->table_end;
  tsd_server *srv = c->srv;
  if (atomic_load(&srv->stopping))
    return false;
  tsd_table_view v;
  tsd_measured m;
  tsd_table_get(srv, &v, &m);
  const double now = tsd_now_s(), rate = c->r->rate_hz;
  const double t_meas = m.k_end ? (double)(m.k_end - 1) / rate : 0.0;
  trishake_Reason why = trishake_REASON_NONE;
  double since = now;
  const int judged = tsd_table_judge(&v, c->r->request_id, &why);
  if (judged == 1)
    snprintf(c->message, sizeof c->message, "the table stopped the run itself (%s): %s",
             tsd_table_mode_name(v.mode), v.message[0] ? v.message : "no message");
  else if (judged == 2)
    snprintf(c->message, sizeof c->message,
             "the table switched off during the run; the last feedback covered t = %.4f s",
             t_meas);
  else if (tsd_table_lost(srv, &v, &since))
    snprintf(c->message, sizeof c->message,
             "the table was lost (its writers lapsed or left %.0f ms ago: it died, stopped or "
             "lost its network); the last feedback covered t = %.4f s",
             1e3 * (now - since), t_meas);
  else if (feedback_silent(c, &m, now))
    snprintf(c->message, sizeof c->message,
             "no feedback from the table for more than its lease and lag (%.1f s) with samples "
             "due; the last covered t = %.4f s",
             lease_s + TSD_TABLE_LAG_S, t_meas);
  else
    return false;
  c->table_end = true;
  c->table_reason = judged ? why : trishake_REASON_TABLE_LOST;
  tsd_logf(&srv->log, TSD_WARN, "%s: %s (%s); no more commands", c->r->request_id, c->message,
           tsw_reason_name(c->table_reason));
  return true;
}

/* Sleeps until a block is due for publication, looking at abort,
 * shutdown and the client's liveliness every 50 ms meanwhile: a stop is
 * then acted on within 50 ms, not a block period (0.2 s at 1 kHz) later.
 * The ramp-down's first block then goes out early, which its lead allows. */
static void wait_for_block(run_ctx *c, double publish_at, uint64_t k) {
  const double poll_s = 0.05;
  for (;;) {
    const double now = tsd_now_s();
    if (now >= publish_at || c->ramping)
      break;
    sleep_until(now + poll_s < publish_at ? now + poll_s : publish_at);
    if (atomic_load(&c->srv->stopping) || atomic_load(&c->r->abort_requested) ||
        client_lost(c, k) || table_stopped(c))
      break;
  }
  if (c->ramping)
    sleep_until(publish_at);
}

static int compute_block(run_ctx *c, uint64_t k, uint32_t count) {
  tsk_diag diag = {{0}};
  int rc = tsk_predict_block(&c->srv->model, c->ramping ? &c->down_profile : &c->r->profile,
                             c->r->rate_hz, k, count, c->buf.samples,
                             c->ramping ? &c->down_summary : NULL, &diag);
  if (rc < 0) {
    snprintf(c->message, sizeof c->message, "fault at sample %llu: %s", (unsigned long long)k,
             diag.msg);
    tsd_logf(&c->srv->log, TSD_ERROR, "%s: %s", c->r->request_id, c->message);
  }
  return rc;
}

/* Waits for the table's feedback of the run's samples up to k (its last
 * block), so that the final summary has all of it: at most a lease and the
 * table's lag after k is due, less when the table is lost meanwhile.
 * Returns what came. */
static tsd_measured wait_feedback(run_ctx *c, uint64_t k) {
  tsd_server *srv = c->srv;
  tsd_measured m;
  const double until = c->t_start + (double)k / c->r->rate_hz + lease_s + TSD_TABLE_LAG_S;
  for (;;) {
    tsd_table_view v;
    tsd_table_get(srv, &v, &m);
    if (m.last || m.k_end >= k || atomic_load(&srv->stopping) || tsd_table_lost(srv, &v, NULL))
      break;
    const double now = tsd_now_s();
    if (now >= until) {
      tsd_logf(&srv->log, TSD_WARN,
               "%s: the table's feedback covers %llu of %llu samples a lease after the last was "
               "due; the summary has those",
               c->r->request_id, (unsigned long long)m.k_end, (unsigned long long)k);
      break;
    }
    sleep_until(now + 0.02 < until ? now + 0.02 : until);
  }
  return m;
}

/* The table stopped the run itself (it comes to rest along its own path)
 * or is gone: nothing more is sent, the request ramps down with the table
 * (life: fault) and fails with the table's reason once the table says it
 * is at rest (its rest_ramp_s, and a lease for the word to come). */
static void end_by_table(run_ctx *c) {
  tsd_server *srv = c->srv;
  tsd_request *r = c->r;
  (void)tsd_life_event(srv, r, TSD_EV_FAULT, NULL);
  pthread_mutex_lock(&srv->bench_lock);
  srv->bench.mode = trishake_BENCH_FAULT;
  pthread_mutex_unlock(&srv->bench_lock);
  tsd_table_view v;
  tsd_measured m;
  tsd_table_get(srv, &v, &m);
  const char *rest = "";
  if (c->table_reason != trishake_REASON_TABLE_LOST) {
    /* Its word is waited for 10 s at most, whatever rest_ramp_s it gives. */
    const double ramp_s = isfinite(v.rest_ramp_s) ? fmin(fmax(v.rest_ramp_s, 0.0), 10.0) : 0.0;
    const double until = tsd_now_s() + ramp_s + lease_s;
    rest = "; the table did not report rest in time";
    while (tsd_now_s() < until && !atomic_load(&srv->stopping)) {
      tsd_table_get(srv, &v, &m);
      if (tsd_table_at_rest(&v)) {
        rest = "; the table came to rest by itself";
        break;
      }
      if (tsd_table_lost(srv, &v, NULL)) {
        rest = "; the table was lost before it reported rest";
        break;
      }
      sleep_until(tsd_now_s() + 0.02);
    }
    tsd_table_get(srv, NULL, &m);
  }
  char msg[1024];
  snprintf(msg, sizeof msg, "%s%s", c->message, rest);
  tsd_status_extra ex = {.samples_done = m.k_end, .samples_total = c->n_end,
                         .with_summary = true, .measured = &m};
  (void)tsd_life_event(srv, r, TSD_EV_AT_REST, &(tsd_note){c->table_reason, msg, ex});
}

static void publish_end(run_ctx *c, uint64_t done) {
  tsd_server *srv = c->srv;
  tsd_request *r = c->r;
  tsd_measured m;
  if (c->table && c->end != END_FAULT)
    m = wait_feedback(c, done);
  tsd_status_extra ex = {.samples_done = done, .samples_total = c->n_end, .with_summary = true,
                         .measured = c->table && c->end != END_FAULT ? &m : NULL};
  char msg[1024];
  char down[512] = "";
  if (c->ramping && c->down_summary.n_violated > 0) {
    tsd_describe_violations(&c->down_summary, down, sizeof down);
    tsd_logf(&srv->log, TSD_WARN, "%s: the ramp-down broke limits: %s", r->request_id, down);
  }
  switch (c->end) {
  case END_DONE:
    if (c->client_lost && !c->message[0]) /* the continue policy */
      snprintf(c->message, sizeof c->message,
               "completed without its client (%s, lost during the run)", r->client_name);
    (void)tsd_life_event(srv, r, TSD_EV_COMPLETE, &(tsd_note){trishake_REASON_NONE, c->message, ex});
    return;
  case END_ABORT:
  case END_SHUTDOWN:
    snprintf(msg, sizeof msg, "%s at t = %.4f s; ramped down to rest by t = %.4f s%s%s",
             c->end == END_ABORT ? "aborted" : "server shutting down",
             (double)c->down_k / r->rate_hz, (double)(c->n_end - 1) / r->rate_hz,
             down[0] ? "; ramp-down limits: " : "", down);
    (void)tsd_life_event(srv, r, TSD_EV_AT_REST,
                         &(tsd_note){c->end == END_ABORT ? trishake_REASON_ABORT_REQUESTED
                                                         : trishake_REASON_SHUTDOWN,
                                     msg, ex});
    return;
  case END_CLIENT_LOST:
    snprintf(msg, sizeof msg,
             "client %s lost (its liveliness lapsed or it left) at t = %.4f s; ramped down to "
             "rest by t = %.4f s%s%s",
             r->client_name, (double)c->down_k / r->rate_hz, (double)(c->n_end - 1) / r->rate_hz,
             down[0] ? "; ramp-down limits: " : "", down);
    (void)tsd_life_event(srv, r, TSD_EV_AT_REST,
                         &(tsd_note){trishake_REASON_CLIENT_LOST, msg, ex});
    return;
  case END_FAULT:
    (void)tsd_life_event(srv, r, TSD_EV_ERROR,
                         &(tsd_note){trishake_REASON_INTERNAL, c->message, ex});
    return;
  case END_TABLE: /* end_by_table */
    return;
  }
}

/* Why no table took the run, for its final message. */
static void no_table_why(tsd_server *srv, const tsd_table_view *v, char *out, size_t n) {
  if (!v->seen)
    snprintf(out, n, "no table seen on %s", srv->cfg.bench_id);
  else if (!v->alive || tsd_table_lost(srv, v, NULL))
    snprintf(out, n, "its table is gone (last %s)", tsd_table_mode_name(v->mode));
  else
    snprintf(out, n, "its table is %s%s%s", tsd_table_mode_name(v->mode),
             v->message[0] ? ": " : "", v->message);
}

/* A run with --table required waits here, before it is accepted, for a
 * ready table on its bench, looking at abort and shutdown every 50 ms.
 * Returns 0 when one is ready, -1 when the request ended here (no table in
 * table_wait_s, an abort, a shutdown); nothing was sent then. */
static int wait_for_table(run_ctx *c) {
  tsd_server *srv = c->srv;
  tsd_request *r = c->r;
  const double wait_s = srv->cfg.table_wait_s, until = tsd_now_s() + wait_s;
  char msg[768];
  tsd_table_view v;
  for (bool said = false;; said = true) {
    tsd_table_get(srv, &v, NULL);
    if (tsd_table_ready(&v) && !tsd_table_lost(srv, &v, NULL))
      return 0;
    if (!said) {
      snprintf(msg, sizeof msg, "waiting for a ready table on %s (up to %g s)", srv->cfg.bench_id,
               wait_s);
      tsd_logf(&srv->log, TSD_INFO, "%s: %s", r->request_id, msg);
      tsd_life_progress(srv, r, &(tsd_note){.message = msg, .extra = {.with_summary = true}});
    }
    if (srv->cfg.client_lost_policy == TSD_CLIENT_LOST_ABORT &&
        tsd_client_lost(srv, r->requester, NULL)) {
      (void)tsd_life_event(srv, r, TSD_EV_CLIENT_LOST,
                           &(tsd_note){trishake_REASON_CLIENT_LOST,
                                       "the client was lost while this run waited for its table; "
                                       "the bench did not move",
                                       {.with_summary = true}});
      return -1;
    }
    const bool shut = atomic_load(&srv->stopping);
    if (shut || atomic_load(&r->abort_requested)) {
      (void)tsd_life_event(
          srv, r, shut ? TSD_EV_SHUTDOWN : TSD_EV_ABORT,
          &(tsd_note){shut ? trishake_REASON_SHUTDOWN : trishake_REASON_ABORT_REQUESTED,
                      shut ? "the server is shutting down; the run was waiting for its table "
                             "and never moved the bench"
                           : "aborted while waiting for a ready table; the bench did not move",
                      {.with_summary = true}});
      return -1;
    }
    const double now = tsd_now_s();
    if (now >= until)
      break;
    sleep_until(now + 0.05 < until ? now + 0.05 : until);
  }
  char why[384];
  no_table_why(srv, &v, why, sizeof why);
  snprintf(msg, sizeof msg, "no ready table on %s within %g s (%s); nothing was sent",
           srv->cfg.bench_id, wait_s, why);
  tsd_logf(&srv->log, TSD_WARN, "%s: %s", r->request_id, msg);
  (void)tsd_life_event(srv, r, TSD_EV_NO_TABLE,
                       &(tsd_note){trishake_REASON_NO_TABLE, msg, {.with_summary = true}});
  return -1;
}

static void execute(run_ctx *c) {
  tsd_server *srv = c->srv;
  tsd_request *r = c->r;
  const uint32_t bs = srv->cfg.block_size;
  const double lead = srv->cfg.lead_time_s;
  tsd_sink sink = {.wr_cmd = srv->wr_cmd, .wr_force = srv->wr_force, .route = NULL};

  if (srv->cfg.client_lost_policy == TSD_CLIENT_LOST_ABORT &&
      tsd_client_lost(srv, r->requester, NULL)) {
    (void)tsd_life_event(
        srv, r, TSD_EV_CLIENT_LOST,
        &(tsd_note){trishake_REASON_CLIENT_LOST,
                    "the client was lost while this run was queued; the bench did not move",
                    {.with_summary = true}});
    return;
  }
  if (tsd_wait_requester(srv, r, &sink, 5.0) < 0) {
    (void)tsd_life_event(
        srv, r, TSD_EV_CLIENT_LOST,
        &(tsd_note){trishake_REASON_CLIENT_LOST,
                    "no reader of the requesting client matched; the bench did not move",
                    {.with_summary = true}});
    return;
  }
  if (c->table && wait_for_table(c) < 0)
    return;
  const tsd_note summary = {.extra = {.with_summary = true}};
  tsd_table_follow(srv, r->request_id); /* before its first command */
  (void)tsd_life_event(srv, r, TSD_EV_START, &summary);
  (void)tsd_life_event(srv, r, TSD_EV_MOVE, &summary);
  tsd_journal_record(srv, r, true, 0);
  /* The first block goes out now, due `lead` from now. */
  const double t_start = tsd_now_s() + lead;
  c->t_start = t_start;
  pthread_mutex_lock(&srv->bench_lock);
  srv->bench.t_start_s = t_start;
  srv->bench.rate_hz = r->rate_hz;
  srv->bench.k_lo = srv->bench.k_hi = 0;
  snprintf(srv->bench.request_id, sizeof srv->bench.request_id, "%s", r->request_id);
  pthread_mutex_unlock(&srv->bench_lock);

  uint64_t k = 0;
  double next_progress = tsd_now_s() + 1.0;
  for (uint32_t seq = 0; k < c->n_end; seq++) {
    const double publish_at = t_start + (double)k / r->rate_hz - lead;
    wait_for_block(c, publish_at, k);
    const double woke = tsd_now_s();
    if (table_stopped(c)) {
      if (!c->ramping) /* else the stop under way keeps its end (life: the first stop) */
        c->end = END_TABLE;
      break;
    }
    check_stop(c, k);
    uint32_t count = (uint32_t)(c->n_end - k < bs ? c->n_end - k : bs);
    if (compute_block(c, k, count) < 0) {
      c->end = END_FAULT;
      break;
    }
    tsd_blockbuf_prepare(&c->buf, r, seq, k, count, k + count == c->n_end);
    const double computed = tsd_now_s();
    /* Shared KEEP_LAST writers: never block on a slow reader. */
    dds_return_t rc1 = dds_write(sink.wr_cmd, &c->buf.cmd);
    dds_return_t rc2 = dds_write(sink.wr_force, &c->buf.force);
    const double written = tsd_now_s();
    tsd_pacing_add(&c->pacing, written > publish_at ? written - publish_at : 0); /* early: a ramp-down */
    tsd_logf(&srv->log, TSD_DEBUG, "%s block %u: woke +%.0f us, computed %.0f us, written %.0f us",
             r->request_id, seq, 1e6 * (woke - publish_at), 1e6 * (computed - woke),
             1e6 * (written - computed));
    if (rc1 < 0 || rc2 < 0)
      tsd_logf(&srv->log, TSD_ERROR, "%s: writing block %u: %s", r->request_id, seq,
               dds_strretcode(rc1 < 0 ? rc1 : rc2));
    bench_store(c, k, count);
    k += count;
    c->k_sent = k;
    if (k < c->n_end && tsd_now_s() > next_progress) {
      next_progress += 1.0;
      /* Progress as played on the bench clock (as BenchState has it): the
       * block just written is not due for another `lead`. */
      const double due = floor((tsd_now_s() - t_start) * r->rate_hz) + 1;
      const uint64_t played = due <= 0 ? 0 : due >= (double)k ? k : (uint64_t)due;
      tsd_life_progress(srv, r,
                        &(tsd_note){.extra = {.samples_done = played, .samples_total = c->n_end}});
      tsd_journal_record(srv, r, true, k);
    }
  }
  if (c->end == END_TABLE) {
    end_by_table(c);
    return;
  }
  /* The status follows the last sample's due time, when the bench is at
   * rest, not its publication `lead` earlier. */
  sleep_until(t_start + (double)k / r->rate_hz);
  publish_end(c, k);
}

static void run_one(tsd_server *srv, tsd_request *r) {
  run_ctx c;
  memset(&c, 0, sizeof c);
  c.srv = srv;
  c.r = r;
  c.end = END_DONE;
  c.n_end = r->n_samples;
  c.table = srv->cfg.table == TSD_TABLE_REQUIRED;
  tsk_summary_init(&c.down_summary);
  snprintf(c.message, sizeof c.message, "%s", "");
  const uint32_t bs = srv->cfg.block_size;
  uint32_t ring = bs * ((uint32_t)ceil(srv->cfg.lead_time_s * r->rate_hz / bs) + 3);
  tsk_sample *ring_mem = calloc(ring, sizeof *ring_mem);
  if (tsd_blockbuf_init(&c.buf, bs) < 0 || !ring_mem ||
      tsd_pacing_init(&c.pacing, r->n_samples / bs + 2) < 0) {
    (void)tsd_life_event(srv, r, TSD_EV_ERROR,
                         &(tsd_note){trishake_REASON_INTERNAL, "out of memory", {0}});
  } else {
    pthread_mutex_lock(&srv->bench_lock);
    srv->bench.ring = ring_mem;
    srv->bench.ring_size = ring;
    pthread_mutex_unlock(&srv->bench_lock);
    execute(&c);
    tsd_pacing_log(&c.pacing, &srv->log, r->request_id, r->rate_hz);
  }
  tsd_table_follow(srv, ""); /* first: no late feedback reaches the bench below */
  pthread_mutex_lock(&srv->bench_lock);
  srv->bench.measured = false;
  srv->bench.ring = NULL;
  srv->bench.ring_size = 0;
  srv->bench.k_lo = srv->bench.k_hi = 0;
  srv->bench.mode = trishake_BENCH_IDLE;
  srv->bench.request_id[0] = 0;
  srv->bench.samples_total = 0;
  memset(&srv->bench.last, 0, sizeof srv->bench.last);
  pthread_mutex_unlock(&srv->bench_lock);
  free(ring_mem);
  tsd_blockbuf_fini(&c.buf);
  tsd_pacing_fini(&c.pacing);
}

void *tsd_run_thread_main(void *arg) {
  tsd_server *srv = arg;
  tsd_thread_role(srv, TSD_ROLE_RUN);
  pthread_mutex_lock(&srv->lock);
  while (!srv->stopping) {
    tsd_request *r = tsd_queue_pop(&srv->run_q);
    if (!r) {
      tsd_cond_wait_s(srv, 1.0);
      continue;
    }
    srv->runs_pending--;
    srv->running = r;
    tsd_run_queue_renumber(srv);
    pthread_mutex_unlock(&srv->lock);
    run_one(srv, r);
    pthread_mutex_lock(&srv->lock);
    srv->running = NULL;
    pthread_mutex_unlock(&srv->lock);
    tsd_request_free(r);
    pthread_mutex_lock(&srv->lock);
  }
  pthread_mutex_unlock(&srv->lock);
  return NULL;
}
