/* A client's participant and its endpoints. */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "internal.h"

double tsdc_now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

uint32_t tsdc_matched(dds_entity_t e, bool is_writer) {
  if (is_writer) {
    dds_publication_matched_status_t st;
    return dds_get_publication_matched_status(e, &st) < 0 ? 0 : st.current_count;
  }
  dds_subscription_matched_status_t st;
  return dds_get_subscription_matched_status(e, &st) < 0 ? 0 : st.current_count;
}

static void host_name(char *buf, size_t size) {
  if (gethostname(buf, size - 1) != 0)
    snprintf(buf, size, "host");
  buf[size - 1] = 0;
}

void tsdc_make_id(tsdc_session *s, char *buf, size_t size) {
  char host[64];
  host_name(host, sizeof host);
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  /* Time and pid make it unique across processes; the counter within one. */
  snprintf(buf, size, "%s-%ld-%u-%lx%05lx", host, (long)getpid(), ++s->id_counter,
           (unsigned long)ts.tv_sec & 0xfffffffful, (unsigned long)(ts.tv_nsec / 10000) & 0xfffff);
}

static dds_entity_t topic(tsdc_session *s, tsw_topic t);

static dds_entity_t make_reader(tsdc_session *s, dds_entity_t parent, tsw_topic t) {
  dds_entity_t tp = topic(s, t);
  if (tp < 0)
    return tp;
  dds_qos_t *q = tsw_reader_qos(t);
  dds_entity_t r = dds_create_reader(parent, tp, q, NULL);
  dds_delete_qos(q);
  return r;
}

static dds_entity_t make_writer(tsdc_session *s, tsw_topic t) {
  dds_entity_t tp = topic(s, t);
  if (tp < 0)
    return tp;
  dds_qos_t *q = tsw_writer_qos(t, false);
  dds_entity_t w = dds_create_writer(s->pub, tp, q, NULL);
  dds_delete_qos(q);
  return w;
}

#define TRY(expr, what)                                                                           \
  do {                                                                                            \
    dds_return_t rc_ = (expr);                                                                    \
    if (rc_ < 0) {                                                                                \
      tsdc_fail(err, err_size, "%s: %s%s", what, dds_strretcode(rc_),                             \
                rc_ == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY                                        \
                    ? " (the permissions of --secure do not grant it)"                             \
                    : "");                                                                         \
      tsdc_session_close(s);                                                                      \
      return rc_ == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY ? TSDC_DENIED : -1;                       \
    }                                                                                             \
  } while (0)

/* The participant, secure when `secure_dir` is set: its own QoS, and the
 * writers of requests and controls in the bench's partition (README.md,
 * "Security"). */
static int participant(tsdc_session *s, uint32_t domain, const char *secure_dir, unsigned use,
                       char *err, size_t err_size) {
  s->pp = tsw_participant_create(domain, secure_dir, err, err_size);
  if (s->pp < 0)
    return -1;
  /* Only a session whose liveliness the daemon judges (a request or control
   * writer): raised monitors would compete, thirty at a time, with the very
   * threads the raise is for (load_soak took a live submitter for lost). Not
   * allowed here: the lease's margin is smaller. */
  if (use & (TSDC_USE_SUBMIT | TSDC_USE_CONTROL))
    (void)tsw_dds_threads_raise();
  s->pub = s->pp;
  if (secure_dir && secure_dir[0]) {
    dds_qos_t *pq = tsw_bench_partition_qos(s->bench_id);
    s->pub = dds_create_publisher(s->pp, pq, NULL);
    dds_delete_qos(pq);
    if (s->pub < 0) {
      tsdc_fail(err, err_size, "creating the bench-partition publisher: %s",
                dds_strretcode(s->pub));
      return -1;
    }
  }
  return 0;
}

/* Topic t, created on first use: a secure participant may create only the
 * topics its permissions name (a monitor has no ProfileRequest). */
static dds_entity_t topic(tsdc_session *s, tsw_topic t) {
  if (s->topics[t] <= 0)
    s->topics[t] = tsw_topic_create(s->pp, t);
  return s->topics[t];
}

int tsdc_session_open(tsdc_session *s, uint32_t domain, const char *bench_id,
                      const char *client_kind, unsigned use, const char *secure_dir, char *err,
                      size_t err_size) {
  memset(s, 0, sizeof *s);
  if (!bench_id || !bench_id[0] || strlen(bench_id) >= TSDC_ID_MAX) {
    tsdc_fail(err, err_size, "--bench: must be 1 to %d bytes", TSDC_ID_MAX - 1);
    return -1;
  }
  snprintf(s->bench_id, sizeof s->bench_id, "%s", bench_id);
  char host[64];
  host_name(host, sizeof host);
  snprintf(s->client_name, sizeof s->client_name, "trishake-%s@%s:%ld", client_kind, host,
           (long)getpid());
  if (use & TSDC_USE_SUBMIT) {
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    (void)pthread_once(&once, tsw_malloc_policy);
    char id[96];
    tsdc_make_id(s, id, sizeof id);
    snprintf(s->reply_partition, sizeof s->reply_partition, "%s%s", TSW_REPLY_PARTITION_PREFIX,
             id);
  }
  if (participant(s, domain, secure_dir, use, err, err_size) < 0) {
    tsdc_session_close(s);
    return -1;
  }
  dds_qos_t *sq = tsw_subscriber_qos(s->reply_partition);
  s->sub = dds_create_subscriber(s->pp, sq, NULL);
  dds_delete_qos(sq);
  TRY(s->sub, "creating a subscriber");
  TRY(s->rd_info = make_reader(s, s->pp, TSW_SERVER_INFO), "creating the ServerInfo reader");

  if (use & (TSDC_USE_SUBMIT | TSDC_USE_MONITOR))
    TRY(s->rd_status = make_reader(s, s->pp, TSW_STATUS), "creating the status reader");
  if (use & TSDC_USE_SUBMIT) {
    /* Results readers in our own partition too: the daemon then serves a
     * predict from writers of ours alone (see server/README.md, "QoS"). */
    TRY(s->rd_cmd = make_reader(s, s->sub, TSW_COMMAND), "creating the CommandBlock reader");
    TRY(s->rd_force = make_reader(s, s->sub, TSW_FORCE), "creating the ForceBlock reader");
    TRY(s->wr_request = make_writer(s, TSW_REQUEST), "creating the request writer");
  }
  /* A submitter watches the BenchState stream too: its silence says the
   * server has gone (tsdc_server_gone). */
  if (use & (TSDC_USE_MONITOR | TSDC_USE_SUBMIT))
    TRY(s->rd_state = make_reader(s, s->pp, TSW_BENCH_STATE), "creating the BenchState reader");
  /* The tables beside their servers: durable, so a monitor or status that
   * joins late sees each table's last state (and a feedback reader knows
   * whether there is a table to wait for: tsdc_wait_feedback). */
  if (use & (TSDC_USE_MONITOR | TSDC_USE_TABLE | TSDC_USE_FEEDBACK)) {
    /* An identity whose permissions do not grant TableState (the table's
     * own: it publishes it) still monitors and lists servers, without the
     * tables. */
    s->rd_table = make_reader(s, s->pp, TSW_TABLE_STATE);
    if (s->rd_table == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) s->rd_table = 0;
    TRY(s->rd_table, "creating the TableState reader");
  }
  if (use & TSDC_USE_FEEDBACK)
    TRY(s->rd_feedback = make_reader(s, s->pp, TSW_FEEDBACK), "creating the FeedbackBlock reader");
  if (use & TSDC_USE_CONTROL) {
    TRY(s->wr_control = make_writer(s, TSW_CONTROL), "creating the control writer");
    TRY(s->rd_reply = make_reader(s, s->pp, TSW_CONTROL_REPLY), "creating the reply reader");
  }
  /* The daemon takes a request writer that stays silent for a lease as a
   * lost client (server/README.md, "Faults"). */
  dds_entity_t leased[2];
  size_t n_leased = 0;
  if (s->wr_request > 0) leased[n_leased++] = s->wr_request;
  if (s->wr_control > 0) leased[n_leased++] = s->wr_control;
  if (n_leased && !(s->alive = tsw_liveliness_start(leased, n_leased)))
    TRY(DDS_RETCODE_OUT_OF_RESOURCES, "starting the liveliness thread");
  return 0;
}

void tsdc_session_close(tsdc_session *s) {
  tsw_liveliness_stop(s->alive);
  s->alive = NULL;
  /* A dead server's readers stay matched until its lease ends, and
   * deleting a writer waits up to Cyclone's linger (1 s) for their
   * acknowledgements: a client that saw its server go would exit a second
   * late. Its process is ending; the OS takes the participant's sockets. */
  if (s->pp > 0 && !s->server_gone)
    dds_delete(s->pp);
  s->pp = 0;
}

static void copy_str(char *dst, size_t size, const char *src) {
  snprintf(dst, size, "%s", src ? src : "");
}

void tsdc_server_info_from_wire(const trishake_ServerInfo *w, tsdc_server_info *o) {
  memset(o, 0, sizeof *o);
  copy_str(o->bench_id, sizeof o->bench_id, w->bench_id);
  copy_str(o->host, sizeof o->host, w->host);
  copy_str(o->version, sizeof o->version, w->server_version);
  o->pid = w->pid;
  o->started_s = w->started_s;
  o->monitor_rate_hz = w->monitor_rate_hz;
  o->lead_time_s = w->lead_time_s;
  o->default_ramp_s = w->default_ramp_s;
  o->abort_ramp_s = w->abort_ramp_s;
  o->max_rate_hz = w->max_rate_hz;
  o->max_duration_s = w->max_duration_s;
  o->block_size = w->block_size;
  o->queue_max = w->queue_max;
  o->max_harmonics = w->max_harmonics;
  o->robot = w->robot;
  o->limits.stroke_half_m = w->robot.limits.stroke_half_m;
  o->limits.force_peak_N = w->robot.limits.force_peak_N;
  o->limits.speed_max_mps = w->robot.limits.speed_max_mps;
  o->limits.cos_phi_a_min = w->robot.limits.cos_phi_a_min;
  o->limits.cond_h_max = w->robot.limits.cond_h_max;
}
