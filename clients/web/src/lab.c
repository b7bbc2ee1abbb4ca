/* The lab's state and event stream (lab.h). */
#include "lab.h"

#include <jansson.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "trishake/ddsjson.h"

/* A bench's latest state, as plain values. */
typedef struct live {
  uint64_t seq, samples_done, samples_total;
  double time_s, run_t_s;
  trishake_BenchMode mode;
  uint32_t queue_length;
  char request_id[TSDC_ID_MAX];
  double pose[3], rho_m[3], rhodot_mps[3], tau_N[3];
  bool measured;
  double rho_measured_m[3], error_m[3], force_applied_N[3], accel_measured[3];
} live;

/* One request, from its newest status. */
typedef struct request {
  tsdc_live_request r;
  trishake_Reason reason;
  uint32_t status_seq;
  char message[512];
  int64_t first_ns, last_ns;
  trishake_RequestSummary summary; /* violations not kept: their count is */
  uint32_t n_violations;
} request;

typedef struct bench {
  char id[TSDC_ID_MAX];
  bool have_info, have_state, have_table;
  tsdc_server_info info;
  live state;
  int64_t state_wall_ns;
  double state_at_s, streamed_at_s; /* our clock: arrival, last sent to the stream */
  tsdc_table_info table;
  double table_at_s; /* our clock: the table's newest TableState */
  request *req; /* a ring of `history`, req[head] the newest */
  unsigned n_req, head;
} bench;

struct tsweb_lab {
  pthread_mutex_t lock;
  pthread_cond_t cond;
  bool closed;
  unsigned history;
  bench *b[TSWEB_BENCHES_MAX];
  int n_benches;
  unsigned long long benches_dropped;
  char *ev[TSWEB_EVENTS_MAX]; /* event seq s is ev[s % MAX] */
  uint64_t ev_next;          /* the seq of the next event (1 is the first) */
};

double tsweb_now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

tsweb_lab *tsweb_lab_new(unsigned history) {
  tsweb_lab *lab = calloc(1, sizeof *lab);
  if (!lab) return NULL;
  pthread_condattr_t ca;
  bool ok = pthread_condattr_init(&ca) == 0;
  ok = ok && pthread_condattr_setclock(&ca, CLOCK_MONOTONIC) == 0;
  ok = ok && pthread_mutex_init(&lab->lock, NULL) == 0;
  ok = ok && pthread_cond_init(&lab->cond, &ca) == 0;
  (void)pthread_condattr_destroy(&ca);
  if (!ok) {
    free(lab);
    return NULL;
  }
  lab->history = history ? history : 1;
  lab->ev_next = 1;
  return lab;
}

void tsweb_lab_free(tsweb_lab *lab) {
  if (!lab) return;
  for (int i = 0; i < lab->n_benches; i++) {
    free(lab->b[i]->req);
    free(lab->b[i]);
  }
  for (int i = 0; i < TSWEB_EVENTS_MAX; i++) free(lab->ev[i]);
  pthread_cond_destroy(&lab->cond);
  pthread_mutex_destroy(&lab->lock);
  free(lab);
}

/* The bench `id`, added if new (lock held; allocates, never blocks).
 * NULL: the lab is full or no memory. */
static bench *bench_of(tsweb_lab *lab, const char *id) {
  for (int i = 0; i < lab->n_benches; i++)
    if (strcmp(lab->b[i]->id, id) == 0) return lab->b[i];
  bench *b = NULL;
  if (lab->n_benches < TSWEB_BENCHES_MAX && (b = calloc(1, sizeof *b)) &&
      !(b->req = calloc(lab->history, sizeof *b->req))) {
    free(b);
    b = NULL;
  }
  if (!b) {
    lab->benches_dropped++;
    return NULL;
  }
  snprintf(b->id, sizeof b->id, "%s", id);
  lab->b[lab->n_benches++] = b;
  return b;
}

/* Appends an event (lock held); returns the one it pushed out, to be freed
 * once the lock is let go. */
static char *push_event(tsweb_lab *lab, char *text) {
  char **slot = &lab->ev[lab->ev_next % TSWEB_EVENTS_MAX];
  char *old = *slot;
  *slot = text;
  lab->ev_next++;
  pthread_cond_broadcast(&lab->cond);
  return old;
}

/* "event: NAME\ndata: JSON\n\n" of o (which it releases); NULL: no memory. */
static char *sse(const char *name, json_t *o) {
  char *data = o ? json_dumps(o, JSON_COMPACT | JSON_REAL_PRECISION(17)) : NULL;
  json_decref(o);
  if (!data) return NULL;
  const size_t n = strlen(name) + strlen(data) + 20;
  char *text = malloc(n);
  if (text) snprintf(text, n, "event: %s\ndata: %s\n\n", name, data);
  free(data);
  return text;
}

static json_t *vec3(const double v[3]) { return json_pack("[f,f,f]", v[0], v[1], v[2]); }

static json_t *live_json(const live *l) {
  return json_pack("{s:I, s:f, s:f, s:s, s:s, s:I, s:I, s:I, s:o, s:o, s:o, s:o, s:b, s:o, s:o, "
                   "s:o, s:o}",
                   "seq", (json_int_t)l->seq, "time_s", l->time_s, "run_t_s", l->run_t_s, "mode",
                   tsdc_bench_mode_word(l->mode), "request_id", l->request_id, "samples_done",
                   (json_int_t)l->samples_done, "samples_total", (json_int_t)l->samples_total,
                   "queue_length", (json_int_t)l->queue_length, "pose", vec3(l->pose), "rho_m",
                   vec3(l->rho_m), "rhodot_mps", vec3(l->rhodot_mps), "tau_N", vec3(l->tau_N),
                   "measured", (int)l->measured, "rho_measured_m", vec3(l->rho_measured_m),
                   "error_m", vec3(l->error_m), "force_applied_N", vec3(l->force_applied_N),
                   "accel_measured", vec3(l->accel_measured));
}

static json_t *summary_json(const request *q) {
  const trishake_RequestSummary *s = &q->summary;
  if (s->n_samples == 0) return json_null();
  json_t *o = json_pack("{s:I, s:o, s:o, s:o, s:f, s:f, s:I, s:I}", "n_samples",
                        (json_int_t)s->n_samples, "peak_rho_m", vec3(s->peak_rho_m),
                        "peak_rhodot_mps", vec3(s->peak_rhodot_mps), "peak_tau_N",
                        vec3(s->peak_tau_N), "min_cos_phi_a", s->min_cos_phi_a, "max_cond_h",
                        s->max_cond_h, "n_violations", (json_int_t)q->n_violations,
                        "measured_samples", (json_int_t)s->measured_samples);
  if (o && s->measured_samples > 0)
    json_object_set_new(o, "tracking",
                        json_pack("{s:o, s:o, s:o, s:f}", "rms_m", vec3(s->tracking_rms_m),
                                  "peak_m", vec3(s->tracking_peak_m), "peak_force_applied_N",
                                  vec3(s->peak_force_applied_N), "peak_accel_achieved_mps2",
                                  s->peak_accel_achieved_mps2));
  return o;
}

static json_t *request_json(const request *q) {
  json_t *o = tsdc_live_request_json(&q->r);
  if (!o) return NULL;
  json_object_set_new(o, "reason", json_string(tsdc_reason_word(q->reason)));
  json_object_set_new(o, "message", json_string(q->message));
  json_object_set_new(o, "status_seq", json_integer(q->status_seq));
  json_object_set_new(o, "first_ms", json_real(1e-6 * (double)q->first_ns));
  json_object_set_new(o, "last_ms", json_real(1e-6 * (double)q->last_ns));
  json_object_set_new(o, "final", json_boolean(tsdc_state_final(q->r.state)));
  json_object_set_new(o, "summary", summary_json(q));
  return o;
}

/* A stream heard last at at_s (seen: ever) that publishes at rate_hz is
 * silent after tsc_server_silence_s: the server's and the table's rule. */
static bool quiet(bool seen, double at_s, double rate_hz, double now_s) {
  return !seen || now_s - at_s > tsc_server_silence_s(rate_hz);
}

static bool silent(const bench *b, double now_s) {
  return quiet(b->have_state, b->state_at_s, b->have_info ? b->info.monitor_rate_hz : 0, now_s);
}

/* A table never seen is none, not a silent one. */
static bool table_silent(const bench *b, double now_s) {
  return b->have_table && quiet(true, b->table_at_s, TSWEB_TABLE_STATE_HZ, now_s);
}

/* Requests of b newest first: k = 0 .. n_req - 1. */
static request *nth(const bench *b, unsigned history, unsigned k) {
  return &b->req[(b->head + history - k) % history];
}

/* status --json --long's object for b, and what only the page needs (lock held). */
static json_t *bench_json(const tsweb_lab *lab, const bench *b, double now_s) {
  json_t *o = tsdc_server_json(&b->info);
  if (!o) return NULL;
  tsdc_live_request lr[64];
  int n = 0;
  for (unsigned k = 0; k < b->n_req && n < 64; k++) {
    const request *q = nth(b, lab->history, k);
    if (!tsdc_state_final(q->r.state)) lr[n++] = q->r;
  }
  qsort(lr, (size_t)n, sizeof *lr, tsdc_live_request_cmp);
  json_t *reqs = json_array();
  for (int k = 0; reqs && k < n; k++) json_array_append_new(reqs, tsdc_live_request_json(&lr[k]));
  json_object_set_new(o, "state", b->have_state ? json_string(tsdc_bench_mode_word(b->state.mode))
                                                : json_null());
  json_object_set_new(o, "robot", tsdc_robot_json(&b->info.robot));
  json_object_set_new(o, "requests", reqs ? reqs : json_null());
  if (b->have_table) json_object_set_new(o, "table", tsdc_table_json(&b->table));
  json_object_set_new(o, "monitor_rate_hz", json_real(b->info.monitor_rate_hz));
  json_object_set_new(o, "server_silent", json_boolean(silent(b, now_s)));
  json_object_set_new(o, "table_silent", json_boolean(table_silent(b, now_s)));
  json_object_set_new(o, "table_age_s",
                      b->have_table ? json_real(now_s - b->table_at_s) : json_null());
  json_object_set_new(o, "state_age_s",
                      b->have_state ? json_real(now_s - b->state_at_s) : json_null());
  json_object_set_new(o, "live", b->have_state ? live_json(&b->state) : json_null());
  json_object_set_new(o, "history_size", json_integer(b->n_req));
  return o;
}

/* A "bench" event of b (lock held). */
static char *bench_event(const tsweb_lab *lab, const bench *b) {
  return sse("bench", bench_json(lab, b, tsweb_now_s()));
}

void tsweb_lab_info(tsweb_lab *lab, const tsdc_server_info *info, int64_t wall_ns) {
  (void)wall_ns;
  char *old = NULL;
  pthread_mutex_lock(&lab->lock);
  bench *b = bench_of(lab, info->bench_id);
  if (b) {
    b->info = *info;
    b->have_info = true;
    char *ev = bench_event(lab, b);
    if (ev) old = push_event(lab, ev);
  }
  pthread_mutex_unlock(&lab->lock);
  free(old);
}

void tsweb_lab_table(tsweb_lab *lab, const tsdc_table_info *t, int64_t wall_ns) {
  (void)wall_ns;
  char *old = NULL;
  pthread_mutex_lock(&lab->lock);
  bench *b = bench_of(lab, t->bench_id);
  if (b) {
    b->table = *t;
    b->have_table = true;
    b->table_at_s = tsweb_now_s();
    char *ev = b->have_info ? bench_event(lab, b) : NULL;
    if (ev) old = push_event(lab, ev);
  }
  pthread_mutex_unlock(&lab->lock);
  free(old);
}

static void copy3(double d[3], const double s[3]) { memcpy(d, s, 3 * sizeof *d); }

void tsweb_lab_state(tsweb_lab *lab, const trishake_BenchState *st, int64_t wall_ns) {
  live l = {.seq = st->seq, .samples_done = st->samples_done, .samples_total = st->samples_total,
            .time_s = st->time_s, .run_t_s = st->run_t_s, .mode = st->mode,
            .queue_length = st->queue_length, .measured = st->measured};
  snprintf(l.request_id, sizeof l.request_id, "%s", st->request_id ? st->request_id : "");
  copy3(l.pose, st->pose);
  copy3(l.rho_m, st->rho_m);
  copy3(l.rhodot_mps, st->rhodot_mps);
  copy3(l.tau_N, st->tau_N);
  copy3(l.rho_measured_m, st->rho_measured_m);
  copy3(l.error_m, st->error_m);
  copy3(l.force_applied_N, st->force_applied_N);
  copy3(l.accel_measured, st->accel_measured);
  const double now = tsweb_now_s();
  /* The event is formatted before the lock: the states are most of them. */
  json_t *o = live_json(&l);
  if (o) {
    json_object_set_new(o, "bench", json_string(st->bench_id));
    json_object_set_new(o, "wall_ms", json_real(1e-6 * (double)wall_ns));
  }
  char *ev = sse("state", o), *old = NULL;
  pthread_mutex_lock(&lab->lock);
  bench *b = bench_of(lab, st->bench_id);
  if (b) {
    b->state = l;
    b->have_state = true;
    b->state_wall_ns = wall_ns;
    b->state_at_s = now;
    if (ev && b->have_info && now - b->streamed_at_s >= 0.95 / TSWEB_STATE_HZ_MAX) {
      b->streamed_at_s = now;
      old = push_event(lab, ev);
      ev = NULL;
    }
  }
  pthread_mutex_unlock(&lab->lock);
  free(ev);
  free(old);
}

void tsweb_lab_status(tsweb_lab *lab, const trishake_RequestStatus *st, int64_t wall_ns) {
  char *old = NULL, *old2 = NULL;
  pthread_mutex_lock(&lab->lock);
  bench *b = bench_of(lab, st->bench_id);
  request *q = NULL;
  for (unsigned k = 0; b && k < b->n_req && !q; k++)
    if (strcmp(nth(b, lab->history, k)->r.request_id, st->request_id) == 0)
      q = nth(b, lab->history, k);
  if (q && st->status_seq <= q->status_seq) { /* old news */
    q = NULL;
    b = NULL;
  }
  if (b && !q) {
    b->head = (b->head + 1) % lab->history;
    if (b->n_req < lab->history) b->n_req++;
    q = &b->req[b->head];
    memset(q, 0, sizeof *q);
    q->first_ns = wall_ns;
  }
  if (q) {
    tsdc_live_request_from_status(st, &q->r);
    q->reason = st->reason;
    q->status_seq = st->status_seq;
    snprintf(q->message, sizeof q->message, "%s", st->message ? st->message : "");
    q->last_ns = wall_ns;
    q->summary = st->summary;
    q->summary.violations = (dds_sequence_trishake_Violation){0}; /* not ours to keep */
    q->n_violations = st->summary.violations._length;
    json_t *o = request_json(q);
    if (o) json_object_set_new(o, "bench", json_string(b->id));
    char *ev = sse("request", o);
    if (ev) old = push_event(lab, ev);
    /* The card's queue and running request change with it. */
    char *bev = b->have_info ? bench_event(lab, b) : NULL;
    if (bev) old2 = push_event(lab, bev);
  }
  pthread_mutex_unlock(&lab->lock);
  free(old);
  free(old2);
}

static char *dump_free(json_t *o) {
  char *s = o ? json_dumps(o, JSON_INDENT(2) | JSON_REAL_PRECISION(17)) : NULL;
  json_decref(o);
  return s;
}

char *tsweb_lab_benches_json(tsweb_lab *lab) {
  json_t *all = json_array();
  const double now = tsweb_now_s();
  pthread_mutex_lock(&lab->lock);
  for (int i = 0; all && i < lab->n_benches; i++)
    if (lab->b[i]->have_info) json_array_append_new(all, bench_json(lab, lab->b[i], now));
  pthread_mutex_unlock(&lab->lock);
  return dump_free(all);
}

char *tsweb_lab_requests_json(tsweb_lab *lab, const char *id, bool *known) {
  json_t *all = json_array();
  *known = false;
  pthread_mutex_lock(&lab->lock);
  for (int i = 0; all && i < lab->n_benches; i++) {
    const bench *b = lab->b[i];
    if (strcmp(b->id, id) != 0) continue;
    *known = true;
    for (unsigned k = 0; k < b->n_req; k++)
      json_array_append_new(all, request_json(nth(b, lab->history, k)));
  }
  pthread_mutex_unlock(&lab->lock);
  if (!*known) {
    json_decref(all);
    return NULL;
  }
  return dump_free(all);
}

char *tsweb_lab_tick(tsweb_lab *lab) {
  json_t *ids = json_array(), *tables = json_array();
  const double now = tsweb_now_s();
  pthread_mutex_lock(&lab->lock);
  for (int i = 0; ids && tables && i < lab->n_benches; i++) {
    const bench *b = lab->b[i];
    if (!b->have_info) continue;
    if (silent(b, now)) json_array_append_new(ids, json_string(b->id));
    if (table_silent(b, now)) json_array_append_new(tables, json_string(b->id));
  }
  const unsigned long long dropped = lab->benches_dropped;
  pthread_mutex_unlock(&lab->lock);
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return sse("tick", json_pack("{s:f, s:o, s:o, s:I}", "wall_ms",
                               1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec, "silent",
                               ids ? ids : json_array(), "table_silent",
                               tables ? tables : json_array(), "benches_dropped",
                               (json_int_t)dropped));
}

int tsweb_lab_request_state(tsweb_lab *lab, const char *id, const char *request_id,
                            trishake_RequestState *state, double *stop_s) {
  int rc = -1;
  pthread_mutex_lock(&lab->lock);
  for (int i = 0; i < lab->n_benches && rc < 0; i++) {
    const bench *b = lab->b[i];
    if (strcmp(b->id, id) != 0 || !b->have_info) continue;
    rc = 0;
    *stop_s = b->info.lead_time_s + b->info.abort_ramp_s;
    for (unsigned k = 0; k < b->n_req && rc == 0; k++) {
      const request *q = nth(b, lab->history, k);
      if (strcmp(q->r.request_id, request_id) != 0) continue;
      *state = q->r.state;
      rc = 1;
    }
  }
  pthread_mutex_unlock(&lab->lock);
  return rc;
}

int tsweb_lab_next_event(tsweb_lab *lab, uint64_t *next, double wait_s, char **text) {
  struct timespec until;
  clock_gettime(CLOCK_MONOTONIC, &until);
  const long long ns = until.tv_nsec + (long long)(wait_s * 1e9);
  until.tv_sec += (time_t)(ns / 1000000000LL);
  until.tv_nsec = (long)(ns % 1000000000LL);
  int rc = 0;
  *text = NULL;
  pthread_mutex_lock(&lab->lock);
  if (*next == 0) *next = lab->ev_next;
  while (!lab->closed && *next >= lab->ev_next)
    if (pthread_cond_timedwait(&lab->cond, &lab->lock, &until) != 0) break;
  const uint64_t oldest = lab->ev_next > TSWEB_EVENTS_MAX ? lab->ev_next - TSWEB_EVENTS_MAX : 1;
  if (lab->closed) {
    rc = -1;
  } else if (*next < oldest) {
    *next = oldest;
    rc = 2; /* resync, told below */
  } else if (*next < lab->ev_next) {
    *text = strdup(lab->ev[*next % TSWEB_EVENTS_MAX]);
    rc = *text ? 1 : 0;
    if (*text) ++*next;
  }
  pthread_mutex_unlock(&lab->lock);
  if (rc == 2) {
    *text = strdup("event: resync\ndata: {}\n\n");
    rc = *text ? 1 : 0;
  }
  return rc;
}

void tsweb_lab_close(tsweb_lab *lab) {
  pthread_mutex_lock(&lab->lock);
  lab->closed = true;
  pthread_cond_broadcast(&lab->cond);
  pthread_mutex_unlock(&lab->lock);
}
