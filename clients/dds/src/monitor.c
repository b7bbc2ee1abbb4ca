/* Watching a bench: its state stream, every request status, and the
 * server description (transient-local, so a late joiner gets it too). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

enum { TAKE_MAX = 32 };

bool tsdc_bench_matches(const char *pattern, const char *bench_id) {
  return strcmp(pattern, TSDC_ANY_BENCH) == 0 || strcmp(pattern, bench_id) == 0;
}

/* ServerInfo samples are read, not taken (they are few: one per daemon
 * start), so that tsdc_server_gone can still read the monitor rate;
 * tsdc_request_status reads statuses the same way. */
#define NOT_READ (DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ANY_INSTANCE_STATE)

/* The statuses of one wait, in the order the daemon wrote them: a
 * monitor that joins late gets the durable ones instance by instance. */
enum { STATUS_BATCH = 1024 };

typedef struct timed {
  int64_t wall_ns;
  uint32_t status_seq;
  int i;
} timed;

static int by_time(const void *a, const void *b) {
  const timed *x = a, *y = b;
  if (x->wall_ns != y->wall_ns) return x->wall_ns < y->wall_ns ? -1 : 1;
  if (x->status_seq != y->status_seq) return x->status_seq < y->status_seq ? -1 : 1;
  return x->i - y->i;
}

typedef struct status_batch {
  void *samples[STATUS_BATCH];
  dds_sample_info_t infos[STATUS_BATCH];
  timed order[STATUS_BATCH];
} status_batch;

static void drain_statuses(tsdc_session *s, status_batch *b, const tsdc_monitor_callbacks *cb) {
  void **samples = b->samples;
  dds_sample_info_t *infos = b->infos;
  timed *order = b->order;
  for (;;) {
    memset(b->samples, 0, sizeof b->samples);
    dds_return_t n = dds_take(s->rd_status, samples, infos, STATUS_BATCH, STATUS_BATCH);
    if (n <= 0) return;
    int m = 0;
    for (dds_return_t i = 0; i < n; i++) {
      const trishake_RequestStatus *st = samples[i];
      if (infos[i].valid_data && tsdc_bench_matches(s->bench_id, st->bench_id))
        order[m++] = (timed){infos[i].source_timestamp, st->status_seq, (int)i};
    }
    qsort(order, (size_t)m, sizeof *order, by_time);
    for (int k = 0; k < m && cb->status; k++)
      cb->status(cb->ctx, samples[order[k].i], order[k].wall_ns);
    dds_return_loan(s->rd_status, samples, n);
  }
}

/* Returns whether a ServerInfo of the session's bench was delivered. */
static bool drain(tsdc_session *s, dds_entity_t rd, bool infos_not_states,
                  const tsdc_monitor_callbacks *cb) {
  void *samples[TAKE_MAX] = {NULL};
  dds_sample_info_t infos[TAKE_MAX];
  bool info_seen = false;
  for (;;) {
    dds_return_t n = infos_not_states
                         ? dds_read_mask(rd, samples, infos, TAKE_MAX, TAKE_MAX, NOT_READ)
                         : dds_take(rd, samples, infos, TAKE_MAX, TAKE_MAX);
    if (n <= 0)
      return info_seen;
    for (dds_return_t i = 0; i < n; i++) {
      if (!infos[i].valid_data)
        continue;
      if (!infos_not_states) {
        const trishake_BenchState *st = samples[i];
        tsdc_note_state(s, st);
        if (tsdc_bench_matches(s->bench_id, st->bench_id) && cb->state)
          cb->state(cb->ctx, st, infos[i].source_timestamp);
      } else {
        const trishake_ServerInfo *w = samples[i];
        info_seen = info_seen || strcmp(s->bench_id, w->bench_id) == 0;
        if (tsdc_bench_matches(s->bench_id, w->bench_id) && cb->info) {
          tsdc_server_info info;
          tsdc_server_info_from_wire(w, &info);
          cb->info(cb->ctx, &info, infos[i].source_timestamp);
        }
      }
    }
    dds_return_loan(rd, samples, n);
  }
}

/* Every TableState of the session's bench, in arrival order (one instance
 * per bench: the durable last one first, then the live ones). */
static void drain_tables(tsdc_session *s, const tsdc_monitor_callbacks *cb) {
  void *samples[TAKE_MAX] = {NULL};
  dds_sample_info_t infos[TAKE_MAX];
  dds_return_t n;
  while (s->rd_table > 0 && (n = dds_take(s->rd_table, samples, infos, TAKE_MAX, TAKE_MAX)) > 0) {
    for (dds_return_t i = 0; i < n; i++) {
      const trishake_TableState *t = samples[i];
      if (infos[i].valid_data && tsdc_bench_matches(s->bench_id, t->bench_id) && cb->table)
        cb->table(cb->ctx, t, infos[i].source_timestamp);
    }
    dds_return_loan(s->rd_table, samples, n);
  }
}

tsdc_outcome tsdc_monitor(tsdc_session *s, double duration_s, const volatile sig_atomic_t *stop,
                          const tsdc_monitor_callbacks *cb, char *err, size_t err_size) {
  dds_entity_t ws = dds_create_waitset(s->pp);
  dds_entity_t readers[4] = {s->rd_state, s->rd_status, s->rd_info, s->rd_table};
  dds_entity_t conds[4] = {0, 0, 0, 0};
  dds_return_t rc = ws;
  for (int i = 0; i < 4 && rc >= 0; i++) {
    if (readers[i] == 0) continue; /* no TableState reader (see tsdc_session_open) */
    conds[i] = rc = dds_create_readcondition(readers[i], i == 2 ? NOT_READ : DDS_ANY_STATE);
    if (rc >= 0)
      rc = dds_waitset_attach(ws, conds[i], i);
  }
  tsdc_outcome out = TSDC_OK;
  status_batch *batch = calloc(1, sizeof *batch);
  if (rc < 0) {
    tsdc_fail(err, err_size, "waitset: %s", dds_strretcode(rc));
    out = TSDC_ERROR;
  } else if (!batch) {
    tsdc_fail(err, err_size, "out of memory");
    out = TSDC_ERROR;
  }
  const double start = tsdc_now_s();
  double end = duration_s > 0 ? start + duration_s : 0;
  bool told = false;
  /* A monitor of one bench ends (TSDC_TIMEOUT) when that bench's server,
   * once seen, goes; `--bench '*'` watches servers come and go. */
  const bool one_bench = strcmp(s->bench_id, TSDC_ANY_BENCH) != 0;
  bool server_known = false;
  while (out == TSDC_OK && !(stop && *stop) && (end == 0 || tsdc_now_s() < end)) {
    rc = dds_waitset_wait(ws, NULL, 0, DDS_MSECS(100));
    if (rc < 0) {
      tsdc_fail(err, err_size, "waitset: %s", dds_strretcode(rc));
      out = TSDC_ERROR;
      break;
    }
    server_known = drain(s, s->rd_info, true, cb) || server_known;
    drain_statuses(s, batch, cb);
    drain_tables(s, cb);
    drain(s, s->rd_state, false, cb);
    if (one_bench && server_known && tsdc_server_gone(s)) {
      tsdc_fail(err, err_size,
                "the server of bench \"%s\" went away (its bench state stopped: it died or "
                "stopped)",
                s->bench_id);
      out = TSDC_TIMEOUT;
    }
    if (one_bench && !server_known && !told && cb->no_server &&
        tsdc_now_s() - start >= TSDC_MONITOR_NO_SERVER_S) {
      char hint[768], why[1024];
      tsdc_discovery_hint(s, hint, sizeof hint);
      snprintf(why, sizeof why, "no trishake server for bench \"%s\" after %g s %s; still waiting",
               s->bench_id, TSDC_MONITOR_NO_SERVER_S, hint);
      cb->no_server(cb->ctx, why);
      told = true;
    }
  }
  /* A bounded monitor that never saw its server did not monitor it. */
  if (out == TSDC_OK && one_bench && !server_known && end != 0 && !(stop && *stop)) {
    char hint[768];
    tsdc_discovery_hint(s, hint, sizeof hint);
    tsdc_fail(err, err_size, "no trishake server for bench \"%s\" within %g s %s", s->bench_id,
              duration_s, hint);
    out = TSDC_TIMEOUT;
  }
  free(batch);
  for (int i = 0; i < 4; i++)
    if (conds[i] > 0)
      dds_delete(conds[i]);
  if (ws > 0)
    dds_delete(ws);
  return out;
}

int tsdc_bench_modes(tsdc_session *s, double wait_s, int n, const char *const *bench_ids,
                     int *modes) {
  for (int i = 0; i < n; i++)
    modes[i] = -1;
  if (!s->rd_state)
    return 0;
  int known = 0;
  double deadline = tsdc_now_s() + wait_s;
  for (;;) {
    void *samples[TAKE_MAX] = {NULL};
    dds_sample_info_t infos[TAKE_MAX];
    dds_return_t got = dds_read(s->rd_state, samples, infos, TAKE_MAX, TAKE_MAX);
    for (dds_return_t k = 0; k < got; k++) {
      const trishake_BenchState *st = samples[k];
      for (int i = 0; infos[k].valid_data && i < n; i++)
        if (modes[i] < 0 && strcmp(st->bench_id, bench_ids[i]) == 0) {
          modes[i] = (int)st->mode;
          known++;
        }
    }
    if (got > 0)
      dds_return_loan(s->rd_state, samples, got);
    if (known == n || tsdc_now_s() > deadline)
      return known;
    dds_sleepfor(DDS_MSECS(10));
  }
}

bool tsdc_state_final(trishake_RequestState st) {
  return st == trishake_REQ_REJECTED || st == trishake_REQ_DONE || st == trishake_REQ_ABORTED ||
         st == trishake_REQ_FAILED;
}

/* Calls fn for every status of the session's bench not read before (read,
 * not taken: the durable statuses stay for later looks). */
static void each_new_status(tsdc_session *s, void (*fn)(void *, const trishake_RequestStatus *),
                            void *ctx) {
  void *samples[TAKE_MAX] = {NULL};
  dds_sample_info_t infos[TAKE_MAX];
  dds_return_t n;
  while ((n = dds_read_mask(s->rd_status, samples, infos, TAKE_MAX, TAKE_MAX, NOT_READ)) > 0) {
    for (dds_return_t i = 0; i < n; i++) {
      const trishake_RequestStatus *st = samples[i];
      if (infos[i].valid_data && strcmp(st->bench_id, s->bench_id) == 0) fn(ctx, st);
    }
    dds_return_loan(s->rd_status, samples, n);
  }
}

typedef struct one_request {
  const char *request_id;
  bool found;
  tsdc_request_state *out;
} one_request;

static void note_request(void *ctx, const trishake_RequestStatus *st) {
  one_request *q = ctx;
  if (strcmp(st->request_id, q->request_id) != 0 ||
      (q->found && st->status_seq <= q->out->status_seq))
    return;
  q->found = true;
  tsdc_request_state *out = q->out;
  out->state = st->state;
  out->reason = st->reason;
  out->status_seq = st->status_seq;
  out->samples_done = st->samples_done;
  out->samples_total = st->samples_total;
  snprintf(out->client_name, sizeof out->client_name, "%s", st->client_name);
  snprintf(out->message, sizeof out->message, "%s", st->message);
  const trishake_RequestSummary *m = &st->summary;
  out->tracking.measured_samples = m->measured_samples;
  out->tracking.accel_peak_mps2 = m->peak_accel_achieved_mps2;
  for (int j = 0; j < 3; j++) {
    out->tracking.rms_m[j] = m->tracking_rms_m[j];
    out->tracking.peak_m[j] = m->tracking_peak_m[j];
    out->tracking.force_peak_N[j] = m->peak_force_applied_N[j];
  }
}

tsdc_outcome tsdc_request_status(tsdc_session *s, const char *request_id, double wait_s,
                                 tsdc_request_state *out, char *err, size_t err_size) {
  memset(out, 0, sizeof *out);
  one_request q = {.request_id = request_id, .found = false, .out = out};
  double deadline = tsdc_now_s() + wait_s;
  do {
    each_new_status(s, note_request, &q);
    if (q.found && tsdc_state_final(out->state))
      return TSDC_OK;
    dds_sleepfor(DDS_MSECS(10));
  } while (tsdc_now_s() < deadline);
  if (q.found)
    return TSDC_OK;
  tsdc_fail(err, err_size, "no status of request \"%s\" on bench \"%s\" within %g s", request_id,
            s->bench_id, wait_s);
  return TSDC_TIMEOUT;
}

/* Running (and accepted predictions) before queued; the queue in order. */
int tsdc_live_request_cmp(const void *a, const void *b) {
  const tsdc_live_request *x = a, *y = b;
  const uint32_t qx = x->queue_position, qy = y->queue_position;
  if ((qx == 0) != (qy == 0)) return qx == 0 ? -1 : 1;
  if (qx != qy) return qx < qy ? -1 : 1;
  return strcmp(x->request_id, y->request_id);
}

enum { LIVE_KEEP = 512 }; /* the daemon keeps 256 finished ones besides the live */

typedef struct seen_request {
  tsdc_live_request r;
  uint32_t seq;
  bool final;
} seen_request;

typedef struct seen_set {
  seen_request *v;
  int n;
} seen_set;

static void note_live(void *ctx, const trishake_RequestStatus *st) {
  seen_set *set = ctx;
  int k = 0;
  while (k < set->n && strcmp(set->v[k].r.request_id, st->request_id) != 0) k++;
  if (k == set->n) {
    if (set->n == LIVE_KEEP) return;
    set->n++;
  } else if (st->status_seq <= set->v[k].seq) {
    return;
  }
  seen_request *e = &set->v[k];
  e->seq = st->status_seq;
  e->final = tsdc_state_final(st->state);
  tsdc_live_request_from_status(st, &e->r);
}

void tsdc_live_request_from_status(const trishake_RequestStatus *st, tsdc_live_request *r) {
  snprintf(r->request_id, sizeof r->request_id, "%s", st->request_id);
  snprintf(r->client_name, sizeof r->client_name, "%s", st->client_name);
  r->mode = st->mode;
  r->state = st->state;
  r->queue_position = st->state == trishake_REQ_QUEUED ? st->queue_position : 0;
  r->samples_done = st->samples_done;
  r->samples_total = st->samples_total;
}

int tsdc_live_requests(tsdc_session *s, double settle_s, tsdc_live_request *out, int max) {
  seen_set set = {.v = calloc(LIVE_KEEP, sizeof *set.v), .n = 0};
  if (!set.v || !s->rd_status) {
    free(set.v);
    return 0;
  }
  const double deadline = tsdc_now_s() + settle_s;
  do {
    each_new_status(s, note_live, &set);
    dds_sleepfor(DDS_MSECS(10));
  } while (tsdc_now_s() < deadline);
  int live = 0;
  for (int k = 0; k < set.n; k++)
    if (!set.v[k].final) set.v[live++] = set.v[k];
  tsdc_live_request *all = calloc((size_t)(live ? live : 1), sizeof *all);
  if (all) {
    for (int k = 0; k < live; k++) all[k] = set.v[k].r;
    qsort(all, (size_t)live, sizeof *all, tsdc_live_request_cmp);
    for (int k = 0; k < live && k < max; k++) out[k] = all[k];
  }
  free(all);
  free(set.v);
  return live;
}
