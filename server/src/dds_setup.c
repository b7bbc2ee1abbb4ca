#include "dds_setup.h"

#include <string.h>

/* The request reader's liveliness listener (a DDS thread): clients come and
 * go all the time, only a lapse is news. */
static void on_client_liveliness(void *ctx, bool lost, const dds_liveliness_changed_status_t *st) {
  tsd_server *srv = ctx;
  const bool lapsed = lost && st->not_alive_count_change > 0;
  tsd_logf(&srv->log, lapsed ? TSD_INFO : TSD_DEBUG,
           "a client's request writer %s (%u alive, %u not alive)",
           lapsed ? "lost its liveliness" : lost ? "left" : "is alive",
           (unsigned)st->alive_count, (unsigned)st->not_alive_count);
}

/* Logs and fails on a negative entity or return code. */
#define CHECK(srv, expr, what)                                                                    \
  do {                                                                                            \
    dds_return_t rc_ = (expr);                                                                    \
    if (rc_ < 0) {                                                                                \
      tsd_logf(&(srv)->log, TSD_ERROR, "%s: %s", what, dds_strretcode(rc_));                     \
      return -1;                                                                                  \
    }                                                                                             \
  } while (0)

static dds_entity_t writer(tsd_server *srv, tsw_topic t) {
  dds_qos_t *q = tsw_writer_qos(t, false);
  dds_entity_t w = dds_create_writer(srv->pp, srv->topics[t], q, NULL);
  dds_delete_qos(q);
  return w;
}

static dds_entity_t reader(dds_entity_t parent, tsd_server *srv, tsw_topic t) {
  dds_qos_t *q = tsw_reader_qos(t);
  dds_entity_t r = dds_create_reader(parent, srv->topics[t], q, NULL);
  dds_delete_qos(q);
  return r;
}

dds_entity_t tsd_status_writer_create(tsd_server *srv) { return writer(srv, TSW_STATUS); }

/* The participant, secure when configured. Returns 0, -1, or 2 when the
 * security plugins refuse credentials that passed our own checks (e.g. a
 * permissions subject that is not the certificate's). */
static int participant(tsd_server *srv) {
  char err[1600];
  srv->pp = tsw_participant_create(srv->cfg.domain_id, srv->cfg.secure_dir, err, sizeof err);
  if (srv->pp < 0) {
    tsd_logf(&srv->log, TSD_ERROR, "%s", err);
    return srv->cfg.secure_dir[0] ? 2 : -1;
  }
  const int raised = tsw_dds_threads_raise();
  if (raised > 0)
    tsd_logf(&srv->log, TSD_INFO, "%d DDS threads raised %d nice levels (liveliness)", raised,
             (int)TSW_LIVELINESS_NICE);
  else
    tsd_logf(&srv->log, TSD_INFO,
             "DDS threads keep the daemon's nice (%s): a lapse under load comes sooner",
             raised < 0 ? strerror(-raised) : "none found");
  if (srv->cfg.secure_dir[0]) {
    /* Which side starts a handshake follows from the GUIDs, and Fast DDS
     * 2.9.1 clients authenticate only when we start (README "Security"). */
    dds_guid_t g;
    if (dds_get_guid(srv->pp, &g) == DDS_RETCODE_OK) {
      char hex[2 * 12 + 1];
      for (int i = 0; i < 12; i++)
        snprintf(hex + 2 * i, 3, "%02x", g.v[i]);
      tsd_logf(&srv->log, TSD_INFO, "secure (%s): participant GUID prefix %s",
               srv->cfg.secure_dir, hex);
    }
  }
  return 0;
}

int tsd_dds_create(tsd_server *srv) {
  int prc = participant(srv);
  if (prc != 0)
    return prc;
  CHECK(srv, tsw_topics_create(srv->pp, srv->topics), "creating topics");
  /* Secure: requests and controls come in this bench's partition, which
   * the operators' permissions name (README.md, "Security"). */
  dds_entity_t in = srv->pp;
  if (srv->cfg.secure_dir[0]) {
    dds_qos_t *sq = tsw_bench_partition_qos(srv->cfg.bench_id);
    in = dds_create_subscriber(srv->pp, sq, NULL);
    dds_delete_qos(sq);
    CHECK(srv, in, "creating the bench-partition subscriber");
  }
  /* A client that dies is known within about a lease (wire.h): the run
   * thread and the predict workers ask srv->lost. The listener comes with
   * the reader, so that clients already running (a restarted daemon's)
   * are watched too. */
  srv->lost.on_change = on_client_liveliness;
  srv->lost.ctx = srv;
  dds_qos_t *rq = tsw_reader_qos(TSW_REQUEST);
  srv->rd_request = tsw_lost_reader(in, srv->topics[TSW_REQUEST], rq, &srv->lost);
  dds_delete_qos(rq);
  CHECK(srv, srv->rd_request, "creating the request reader");
  CHECK(srv, srv->rd_control = reader(in, srv, TSW_CONTROL), "creating the control reader");
  CHECK(srv, srv->wr_status = tsd_status_writer_create(srv), "creating the status writer");
  CHECK(srv, srv->wr_cmd = writer(srv, TSW_COMMAND), "creating the command writer");
  CHECK(srv, srv->wr_force = writer(srv, TSW_FORCE), "creating the force writer");
  CHECK(srv, srv->wr_state = writer(srv, TSW_BENCH_STATE), "creating the bench-state writer");
  /* Its lease (qos.c): the table stops a run by itself once it lapses. */
  if (!(srv->alive = tsw_liveliness_start(&srv->wr_state, 1))) {
    tsd_logf(&srv->log, TSD_ERROR, "cannot start the liveliness thread");
    return -1;
  }
  CHECK(srv, srv->wr_info = writer(srv, TSW_SERVER_INFO), "creating the server-info writer");
  CHECK(srv, srv->wr_reply = writer(srv, TSW_CONTROL_REPLY), "creating the control-reply writer");

  CHECK(srv, srv->waitset = dds_create_waitset(srv->pp), "creating the waitset");
  CHECK(srv, srv->guard = dds_create_guardcondition(srv->pp), "creating the guard condition");
  dds_entity_t rc_req = dds_create_readcondition(srv->rd_request, DDS_ANY_STATE);
  CHECK(srv, rc_req, "creating the request read condition");
  dds_entity_t rc_ctl = dds_create_readcondition(srv->rd_control, DDS_ANY_STATE);
  CHECK(srv, rc_ctl, "creating the control read condition");
  CHECK(srv, dds_waitset_attach(srv->waitset, srv->guard, 0), "attaching the guard condition");
  CHECK(srv, dds_waitset_attach(srv->waitset, rc_req, 1), "attaching the request condition");
  CHECK(srv, dds_waitset_attach(srv->waitset, rc_ctl, 2), "attaching the control condition");
  /* With --table none too: `trishake status` users may run a table for
   * other reasons, and the readers cost nothing while it is silent. */
  if (tsd_table_readers(srv) < 0)
    return -1;
  return 0;
}
