/* Finding servers: ServerInfo is transient-local, so a reader created now
 * gets the description of every daemon already running. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "trishake/client.h"

/* Reads (does not take) every ServerInfo; calls `each` for those of
 * `bench` (NULL: all). Returns how many matched. */
static int scan(tsdc_session *s, const char *bench,
                void (*each)(void *ctx, const tsdc_server_info *info), void *ctx,
                tsdc_server_info *first) {
  enum { N = 32 };
  void *samples[N] = {NULL};
  dds_sample_info_t infos[N];
  dds_return_t n = dds_read(s->rd_info, samples, infos, N, N);
  if (n <= 0)
    return 0;
  int found = 0;
  for (dds_return_t i = 0; i < n; i++) {
    const trishake_ServerInfo *w = samples[i];
    if (!infos[i].valid_data || infos[i].instance_state != DDS_IST_ALIVE)
      continue;
    if (bench && strcmp(w->bench_id, bench) != 0)
      continue;
    tsdc_server_info info;
    tsdc_server_info_from_wire(w, &info);
    if (found == 0 && first)
      *first = info;
    if (each)
      each(ctx, &info);
    found++;
  }
  dds_return_loan(s->rd_info, samples, n);
  return found;
}

static bool endpoints_matched(tsdc_session *s) {
  if (s->wr_request && (!tsdc_matched(s->wr_request, true) || !tsdc_matched(s->rd_status, false) ||
                        !tsdc_matched(s->rd_cmd, false) || !tsdc_matched(s->rd_force, false)))
    return false;
  if (s->rd_state && !tsdc_matched(s->rd_state, false))
    return false;
  if (s->wr_control && (!tsdc_matched(s->wr_control, true) || !tsdc_matched(s->rd_reply, false)))
    return false;
  return true;
}

static void add_bench(void *ctx, const tsdc_server_info *info) {
  char *list = ctx;
  const size_t len = strlen(list);
  if (len < 200) snprintf(list + len, 256 - len, "%s%s", len ? ", " : "", info->bench_id);
}

/* The other participants DDS discovered on the session's domain, -1 when
 * the built-in topic cannot be read. */
static int participants_seen(tsdc_session *s) {
  dds_guid_t self;
  if (dds_get_guid(s->pp, &self) < 0) return -1;
  const dds_entity_t rd = dds_create_reader(s->pp, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, NULL, NULL);
  if (rd < 0) return -1;
  enum { N = 64 };
  int seen = 0;
  for (int round = 0; round < 64; round++) { /* bounded: 4096 participants */
    void *samples[N] = {NULL};
    dds_sample_info_t infos[N];
    const dds_return_t n = dds_take(rd, samples, infos, N, N);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; i++) {
      const dds_builtintopic_participant_t *p = samples[i];
      if (infos[i].valid_data && infos[i].instance_state == DDS_IST_ALIVE &&
          memcmp(&p->key, &self, sizeof self) != 0)
        seen++;
    }
    (void)dds_return_loan(rd, samples, n);
  }
  (void)dds_delete(rd);
  return seen;
}

void tsdc_discovery_hint(tsdc_session *s, char *buf, size_t size) {
  char others[256] = "";
  if (s->rd_info) scan(s, NULL, add_bench, others, NULL);
  /* How far discovery got: no participant (no network between them, or
   * announcements lost), participants but no ServerInfo writer matched
   * (endpoint discovery), or a matched writer whose description never
   * came (its delivery). */
  char how_far[160] = "";
  dds_subscription_matched_status_t m;
  const int pps = participants_seen(s);
  if (pps >= 0 && s->rd_info > 0 && dds_get_subscription_matched_status(s->rd_info, &m) == 0)
    snprintf(how_far, sizeof how_far,
             "; DDS discovered %d other participant%s there and matched %u ServerInfo writer%s",
             pps, pps == 1 ? "" : "s", (unsigned)m.current_count, m.current_count == 1 ? "" : "s");
  dds_domainid_t domain = 0;
  (void)dds_get_domainid(s->pp, &domain);
  const char *uri = getenv("CYCLONEDDS_URI");
  snprintf(buf, size,
           "on domain %u (benches seen there: %s)%s; CYCLONEDDS_URI %s%s; the daemon and this "
           "client need the same --domain and Cyclone DDS configuration and a network between "
           "them (one host: both with CYCLONEDDS_URI=file://.../cyclonedds-loopback.xml, "
           "server/README.md)",
           (unsigned)domain, others[0] ? others : "none", how_far, uri && uri[0] ? "is " : "is unset",
           uri && uri[0] ? uri : " (Cyclone's default: multicast on one interface it picks)");
}

tsdc_outcome tsdc_wait_server(tsdc_session *s, double timeout_s, tsdc_server_info *info,
                              char *err, size_t err_size) {
  double deadline = tsdc_now_s() + timeout_s;
  for (;;) {
    const int seen = scan(s, s->bench_id, NULL, NULL, info);
    if (seen > 0 && endpoints_matched(s))
      return TSDC_OK;
    if (tsdc_now_s() > deadline) {
      char hint[768];
      tsdc_discovery_hint(s, hint, sizeof hint);
      if (seen > 0)
        tsdc_fail(err, err_size,
                  "the server of bench \"%s\" was seen but its endpoints did not match this "
                  "client's within %g s (DDS Security permissions, or another trishake version) %s",
                  s->bench_id, timeout_s, hint);
      else
        tsdc_fail(err, err_size, "no trishake server for bench \"%s\" answered within %g s %s",
                  s->bench_id, timeout_s, hint);
      return TSDC_TIMEOUT;
    }
    dds_sleepfor(DDS_MSECS(5)); /* discovery takes milliseconds; no need to spin */
  }
}

bool tsdc_wait_feedback(tsdc_session *s, double timeout_s) {
  if (s->rd_feedback <= 0)
    return false;
  /* No table's TableState writer after 2 s of discovery: no table on the
   * domain, nothing to wait for. Half a second was too short for a loaded
   * machine (a test suite two at a time): the table's first feedback block
   * went before the match. */
  const double now = tsdc_now_s(), settle = now + 2.0, deadline = now + timeout_s;
  while (!tsdc_matched(s->rd_feedback, false)) {
    const double t = tsdc_now_s();
    if (t > deadline || (t > settle && s->rd_table > 0 && !tsdc_matched(s->rd_table, false)))
      return false;
    dds_sleepfor(DDS_MSECS(5));
  }
  return true;
}

int tsdc_list_servers(tsdc_session *s, double wait_s, double settle_s,
                      void (*each)(void *ctx, const tsdc_server_info *info), void *ctx) {
  double deadline = tsdc_now_s() + (wait_s > settle_s ? wait_s : settle_s);
  double settle_until = tsdc_now_s() + settle_s;
  for (;;) {
    int n = scan(s, NULL, NULL, NULL, NULL);
    double now = tsdc_now_s();
    if ((n > 0 && now >= settle_until) || now > deadline)
      return scan(s, NULL, each, ctx, NULL);
    dds_sleepfor(DDS_MSECS(10));
  }
}

void tsdc_note_state(tsdc_session *s, const trishake_BenchState *st) {
  if (strcmp(st->bench_id, s->bench_id) == 0)
    tsdc_note_alive(s);
}

void tsdc_note_alive(tsdc_session *s) { tsc_silence_note(&s->silence, tsdc_now_s()); }

/* The monitor rate of the session's bench's server, from its newest
 * ServerInfo (0: none seen). Read, never taken. */
static double info_rate_hz(tsdc_session *s) {
  trishake_ServerInfo key;
  memset(&key, 0, sizeof key);
  key.bench_id = s->bench_id;
  key.server_version = key.host = "";
  dds_instance_handle_t ih = dds_lookup_instance(s->rd_info, &key);
  if (ih == DDS_HANDLE_NIL)
    return 0;
  enum { N = 8 };
  void *samples[N] = {NULL};
  dds_sample_info_t infos[N];
  dds_return_t n = dds_read_instance(s->rd_info, samples, infos, N, N, ih);
  double rate = 0;
  for (dds_return_t i = 0; i < n; i++)
    if (infos[i].valid_data) /* in order: the last is the newest daemon's */
      rate = ((const trishake_ServerInfo *)samples[i])->monitor_rate_hz;
  if (n > 0)
    dds_return_loan(s->rd_info, samples, n);
  return rate;
}

/* Not the daemon's DDS liveliness: measured on two loaded cores, readers
 * saw a live daemon's writers lapse for good (Cyclone leaves an instance
 * NOT_ALIVE after a momentary lapse, and some lapses never recovered),
 * while a stream the daemon publishes at a fixed rate only stops when the
 * daemon does. Its participant's lease (10 s) would say so much later. */
bool tsdc_server_gone(tsdc_session *s) {
  if (!s->rd_state)
    return false;
  if (s->info_rate_hz <= 0 && (s->info_rate_hz = info_rate_hz(s)) <= 0)
    return false; /* no server known yet */
  enum { N = 8 };
  void *samples[N] = {NULL};
  dds_sample_info_t infos[N];
  dds_return_t n;
  while ((n = dds_take(s->rd_state, samples, infos, N, N)) > 0) {
    for (dds_return_t i = 0; i < n; i++)
      if (infos[i].valid_data)
        tsdc_note_state(s, samples[i]);
    dds_return_loan(s->rd_state, samples, n);
  }
  if (tsc_silence_gone(&s->silence, tsdc_now_s(), s->info_rate_hz))
    s->server_gone = true;
  return s->server_gone;
}
