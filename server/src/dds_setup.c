#include "dds_setup.h"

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

static dds_entity_t reader(tsd_server *srv, tsw_topic t) {
  dds_qos_t *q = tsw_reader_qos(t);
  dds_entity_t r = dds_create_reader(srv->pp, srv->topics[t], q, NULL);
  dds_delete_qos(q);
  return r;
}

int tsd_dds_create(tsd_server *srv) {
  srv->pp = dds_create_participant((dds_domainid_t)srv->cfg.domain_id, NULL, NULL);
  CHECK(srv, srv->pp, "creating the participant");
  CHECK(srv, tsw_topics_create(srv->pp, srv->topics), "creating topics");
  CHECK(srv, srv->rd_request = reader(srv, TSW_REQUEST), "creating the request reader");
  /* A client that dies is known within about a lease (wire.h): the run
   * thread and the predict workers ask srv->lost. */
  srv->lost.on_change = on_client_liveliness;
  srv->lost.ctx = srv;
  CHECK(srv, tsw_lost_watch(srv->rd_request, &srv->lost), "watching the clients' liveliness");
  CHECK(srv, srv->rd_control = reader(srv, TSW_CONTROL), "creating the control reader");
  CHECK(srv, srv->wr_status = writer(srv, TSW_STATUS), "creating the status writer");
  CHECK(srv, srv->wr_cmd = writer(srv, TSW_COMMAND), "creating the command writer");
  CHECK(srv, srv->wr_force = writer(srv, TSW_FORCE), "creating the force writer");
  CHECK(srv, srv->wr_state = writer(srv, TSW_BENCH_STATE), "creating the bench-state writer");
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
  return 0;
}
