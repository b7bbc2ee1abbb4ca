/* Watching a bench: its state stream, every request status, and the
 * server description (transient-local, so a late joiner gets it too). */
#include <string.h>

#include "internal.h"

enum { TAKE_MAX = 32 };

bool tsdc_bench_matches(const char *pattern, const char *bench_id) {
  return strcmp(pattern, TSDC_ANY_BENCH) == 0 || strcmp(pattern, bench_id) == 0;
}

static void drain(tsdc_session *s, dds_entity_t rd, int kind, const tsdc_monitor_callbacks *cb) {
  void *samples[TAKE_MAX] = {NULL};
  dds_sample_info_t infos[TAKE_MAX];
  for (;;) {
    dds_return_t n = dds_take(rd, samples, infos, TAKE_MAX, TAKE_MAX);
    if (n <= 0)
      return;
    for (dds_return_t i = 0; i < n; i++) {
      if (!infos[i].valid_data)
        continue;
      if (kind == 0) {
        const trishake_BenchState *st = samples[i];
        if (tsdc_bench_matches(s->bench_id, st->bench_id) && cb->state)
          cb->state(cb->ctx, st);
      } else if (kind == 1) {
        const trishake_RequestStatus *st = samples[i];
        if (tsdc_bench_matches(s->bench_id, st->bench_id) && cb->status)
          cb->status(cb->ctx, st);
      } else {
        const trishake_ServerInfo *w = samples[i];
        if (tsdc_bench_matches(s->bench_id, w->bench_id) && cb->info) {
          tsdc_server_info info;
          tsdc_server_info_from_wire(w, &info);
          cb->info(cb->ctx, &info);
        }
      }
    }
    dds_return_loan(rd, samples, n);
  }
}

tsdc_outcome tsdc_monitor(tsdc_session *s, double duration_s, const volatile sig_atomic_t *stop,
                          const tsdc_monitor_callbacks *cb, char *err, size_t err_size) {
  dds_entity_t ws = dds_create_waitset(s->pp);
  dds_entity_t readers[3] = {s->rd_state, s->rd_status, s->rd_info};
  dds_entity_t conds[3] = {0, 0, 0};
  dds_return_t rc = ws;
  for (int i = 0; i < 3 && rc >= 0; i++) {
    conds[i] = rc = dds_create_readcondition(readers[i], DDS_ANY_STATE);
    if (rc >= 0)
      rc = dds_waitset_attach(ws, conds[i], i);
  }
  tsdc_outcome out = TSDC_OK;
  if (rc < 0) {
    tsdc_fail(err, err_size, "waitset: %s", dds_strretcode(rc));
    out = TSDC_ERROR;
  }
  double end = duration_s > 0 ? tsdc_now_s() + duration_s : 0;
  while (out == TSDC_OK && !(stop && *stop) && (end == 0 || tsdc_now_s() < end)) {
    rc = dds_waitset_wait(ws, NULL, 0, DDS_MSECS(100));
    if (rc < 0) {
      tsdc_fail(err, err_size, "waitset: %s", dds_strretcode(rc));
      out = TSDC_ERROR;
      break;
    }
    drain(s, s->rd_info, 2, cb);
    drain(s, s->rd_status, 1, cb);
    drain(s, s->rd_state, 0, cb);
  }
  for (int i = 0; i < 3; i++)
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
