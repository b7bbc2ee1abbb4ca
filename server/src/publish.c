/* Writing statuses, block buffers and the server description. Statuses go
 * through one shared KEEP_LAST writer: it never blocks, whatever readers
 * do (server/README.md, "QoS"). */
#include "publish.h"

#include "dds_setup.h"
#include "journal.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static bool is_terminal(trishake_RequestState s) {
  return s == trishake_REQ_REJECTED || s == trishake_REQ_DONE || s == trishake_REQ_ABORTED ||
         s == trishake_REQ_FAILED;
}

/* Keeps the durable status history bounded: the status of a finished
 * request stays for late joiners until 256 newer ones have finished.
 * Caller holds status_lock. */
static void retire_old_instance_locked(tsd_server *srv, const char *request_id) {
  char old[TSD_ID_MAX] = "";
  unsigned cap = sizeof srv->done_ids / sizeof srv->done_ids[0];
  if (srv->done_count == cap)
    memcpy(old, srv->done_ids[srv->done_next], TSD_ID_MAX);
  else
    srv->done_count++;
  snprintf(srv->done_ids[srv->done_next], TSD_ID_MAX, "%s", request_id);
  srv->done_next = (srv->done_next + 1) % cap;
  if (!old[0])
    return;
  trishake_RequestStatus key;
  memset(&key, 0, sizeof key);
  key.bench_id = srv->cfg.bench_id;
  key.request_id = old;
  key.client_name = key.message = "";
  dds_return_t rc = dds_unregister_instance(srv->wr_status, &key);
  /* Not found: it was written by the previous writer (see below). */
  if (rc < 0 && rc != DDS_RETCODE_PRECONDITION_NOT_MET)
    tsd_logf(&srv->log, TSD_WARN, "unregistering status of %s: %s", old, dds_strretcode(rc));
}

/* The wire sample of a status of r (borrowing r's strings). The caller
 * frees st->summary.violations._buffer. */
static void status_fill(tsd_server *srv, const tsd_request *r, trishake_RequestStatus *st,
                        trishake_RequestState state, trishake_Reason reason, const char *message,
                        const tsd_status_extra *extra, uint32_t status_seq) {
  memset(st, 0, sizeof *st);
  st->bench_id = (char *)r->bench_id;
  st->request_id = (char *)r->request_id;
  st->client_name = (char *)r->client_name;
  st->mode = r->mode;
  st->state = state;
  st->reason = reason;
  st->message = (char *)(message ? message : "");
  st->samples_total = extra && extra->samples_total ? extra->samples_total : r->n_samples;
  st->samples_done = extra ? extra->samples_done : 0;
  st->ramp_s = r->profile.ramp_s;
  st->server_ramp = r->server_ramp;
  if (extra && extra->with_summary && tsw_summary_fill(&st->summary, &r->summary) < 0)
    tsd_logf(&srv->log, TSD_WARN, "%s: no memory for the violations list", r->request_id);
  st->status_seq = status_seq;
  st->queue_position = extra && state == trishake_REQ_QUEUED ? extra->queue_position : 0;
}

/* Caller holds status_lock (the writer may be renewed by another thread). */
static dds_return_t write_status_locked(tsd_server *srv, dds_entity_t wr,
                                        trishake_RequestStatus *st) {
  dds_return_t rc = dds_write(wr, st);
  if (rc < 0)
    tsd_logf(&srv->log, TSD_ERROR, "writing status of %s: %s", st->request_id,
             dds_strretcode(rc));
  tsd_logf(&srv->log, is_terminal(st->state) ? TSD_INFO : TSD_DEBUG, "%s %s %s%s%s",
           st->request_id, tsw_state_name(st->state),
           st->reason != trishake_REASON_NONE ? tsw_reason_name(st->reason) : "",
           st->message[0] ? ": " : "", st->message);
  srv->status_written++;
  return rc;
}

/* Cyclone DDS 0.10.2 keeps memory for every sample its transient-local
 * writer has written while a remote reader is matched, unregistered
 * instance or not, until the writer is deleted (measured with a writer of
 * this topic and one remote reader: ~9 kB per request, RSS linear in the
 * number of statuses; a volatile writer stays flat; see
 * eclipse-cyclonedds/cyclonedds#1703). A daemon that serves requests for
 * months cannot keep one status writer, so every cfg.status_renew_samples
 * statuses a fresh one takes over: it first carries on the latest status of
 * every request that is not final yet (same status_seq: clients take it as
 * a repeat), then the writer before the previous one is deleted. The
 * previous one stays, so late joiners still get the finished requests of
 * the last one to two generations (at least the last 256, as documented).
 * Caller holds status_lock. */
static void renew_status_writer_locked(tsd_server *srv) {
  srv->status_written = 0;
  dds_entity_t fresh = tsd_status_writer_create(srv);
  if (fresh < 0) {
    tsd_logf(&srv->log, TSD_WARN, "renewing the status writer: %s (kept the old one)",
             dds_strretcode(fresh));
    return;
  }
  uint32_t carried = 0;
  for (tsd_request *r = srv->active_statuses; r; r = r->active_next) {
    const tsd_last_status *ls = &r->last_status;
    trishake_RequestStatus st;
    status_fill(srv, r, &st, ls->state, ls->reason, ls->message, &ls->extra, ls->status_seq);
    if (dds_write(fresh, &st) < 0)
      tsd_logf(&srv->log, TSD_WARN, "%s: carrying the status over failed", r->request_id);
    dds_free(st.summary.violations._buffer);
    carried++;
  }
  if (srv->wr_status_prev > 0) {
    dds_return_t rc = dds_delete(srv->wr_status_prev);
    if (rc < 0)
      tsd_logf(&srv->log, TSD_WARN, "deleting the old status writer: %s", dds_strretcode(rc));
  }
  srv->wr_status_prev = srv->wr_status;
  srv->wr_status = fresh;
  tsd_logf(&srv->log, TSD_DEBUG, "status writer renewed (%u statuses carried over)", carried);
}

dds_return_t tsd_status_publish(tsd_server *srv, tsd_request *r, trishake_RequestState state,
                                trishake_Reason reason, const char *message,
                                const tsd_status_extra *extra) {
  trishake_RequestStatus st;
  pthread_mutex_lock(&srv->status_lock);
  status_fill(srv, r, &st, state, reason, message, extra, ++r->status_seq);
  if (srv->status_written >= srv->cfg.status_renew_samples)
    renew_status_writer_locked(srv);
  dds_return_t rc = write_status_locked(srv, srv->wr_status, &st);
  if (is_terminal(state)) {
    tsd_status_unlink(r);
    retire_old_instance_locked(srv, r->request_id);
  } else {
    tsd_status_link(srv, r, state, reason, message, extra);
  }
  pthread_mutex_unlock(&srv->status_lock);
  dds_free(st.summary.violations._buffer);
  if (is_terminal(state))
    tsd_journal_forget(srv, r);
  return rc;
}

dds_return_t tsd_status_reject_raw(tsd_server *srv, const trishake_ProfileRequest *rq,
                                   trishake_Reason reason, const char *message) {
  trishake_RequestStatus st;
  memset(&st, 0, sizeof st);
  st.bench_id = rq->bench_id;
  st.request_id = rq->request_id;
  st.client_name = rq->client_name;
  st.mode = rq->mode;
  st.state = trishake_REQ_REJECTED;
  st.reason = reason;
  st.message = (char *)message;
  st.status_seq = 1;
  st.ramp_s = rq->ramp_s;
  pthread_mutex_lock(&srv->status_lock);
  if (srv->status_written >= srv->cfg.status_renew_samples)
    renew_status_writer_locked(srv);
  dds_return_t rc = write_status_locked(srv, srv->wr_status, &st);
  retire_old_instance_locked(srv, rq->request_id);
  pthread_mutex_unlock(&srv->status_lock);
  return rc;
}

int tsd_blockbuf_init(tsd_blockbuf *b, uint32_t capacity) {
  memset(b, 0, sizeof *b);
  b->capacity = capacity;
  /* 5 sequences of 3 doubles per sample. */
  b->mem = calloc((size_t)capacity * 15, sizeof(double));
  b->samples = calloc(capacity, sizeof *b->samples);
  if (!b->mem || !b->samples) {
    tsd_blockbuf_fini(b);
    return -1;
  }
  dds_sequence_double *seqs[5] = {&b->cmd.pose, &b->cmd.rho_m, &b->cmd.rhodot_mps,
                                  &b->cmd.rhoddot_mps2, &b->force.tau_N};
  double *p = b->mem;
  for (int i = 0; i < 5; i++) {
    uint32_t n = 3 * capacity;
    seqs[i]->_buffer = p;
    seqs[i]->_maximum = n;
    seqs[i]->_release = false; /* ours, never freed by DDS */
    p += n;
  }
  return 0;
}

void tsd_blockbuf_fini(tsd_blockbuf *b) {
  free(b->mem);
  free(b->samples);
  memset(b, 0, sizeof *b);
}

static void blockbuf_header(tsd_blockbuf *b, const tsd_request *r, uint32_t block_seq,
                            uint64_t first_sample, uint32_t count, bool last) {
  trishake_BlockHeader h;
  h.bench_id = (char *)r->bench_id;
  h.request_id = (char *)r->request_id;
  h.block_seq = block_seq;
  h.last = last;
  h.first_sample = first_sample;
  h.count = count;
  h.t0_s = (double)first_sample / r->rate_hz;
  h.period_s = 1.0 / r->rate_hz;
  b->cmd.bench_id = b->force.bench_id = h.bench_id;
  b->cmd.request_id = b->force.request_id = h.request_id;
  b->cmd.hdr = b->force.hdr = h;
}

/* Points the five sequences at 15 * count doubles laid out as pose,
 * rho_m, rhodot_mps, rhoddot_mps2, tau_N (3 * count each). */
static void blockbuf_point(tsd_blockbuf *b, double *p, uint32_t count) {
  dds_sequence_double *seqs[5] = {&b->cmd.pose, &b->cmd.rho_m, &b->cmd.rhodot_mps,
                                  &b->cmd.rhoddot_mps2, &b->force.tau_N};
  for (int i = 0; i < 5; i++) {
    seqs[i]->_buffer = p;
    seqs[i]->_maximum = seqs[i]->_length = 3 * count;
    seqs[i]->_release = false;
    p += 3 * (size_t)count;
  }
}

void tsd_blockbuf_prepare(tsd_blockbuf *b, const tsd_request *r, uint32_t block_seq,
                          uint64_t first_sample, uint32_t count, bool last) {
  blockbuf_header(b, r, block_seq, first_sample, count, last);
  blockbuf_point(b, b->mem, count);
  tsw_blocks_fill(&b->cmd, &b->force, b->samples, count);
}

void tsd_blockbuf_prepare_packed(tsd_blockbuf *b, const tsd_request *r, uint32_t block_seq,
                                 uint64_t first_sample, uint32_t count, bool last,
                                 double *packed) {
  blockbuf_header(b, r, block_seq, first_sample, count, last);
  blockbuf_point(b, packed, count);
}

static void robot_description(const tsk_robot *r, trishake_RobotDescription *d) {
  d->base_side_m = r->base_side_m;
  d->platform_side_m = r->platform_side_m;
  d->link_length_m = r->link_length_m;
  d->link_com_m = r->link_com_m;
  d->slider_mass_kg = r->slider_mass_kg;
  d->link_mass_kg = r->link_mass_kg;
  d->link_inertia_kgm2 = r->link_inertia_kgm2;
  d->platform_mass_kg = r->platform_mass_kg;
  d->platform_inertia_kgm2 = r->platform_inertia_kgm2;
  d->gravity_mps2[0] = r->gravity_mps2[0];
  d->gravity_mps2[1] = r->gravity_mps2[1];
  d->slider_damping_Nspm = r->slider_damping_Nspm;
  d->limits.stroke_half_m = r->limits.stroke_half_m;
  d->limits.force_peak_N = r->limits.force_peak_N;
  d->limits.speed_max_mps = r->limits.speed_max_mps;
  d->limits.cos_phi_a_min = r->limits.cos_phi_a_min;
  d->limits.cond_h_max = r->limits.cond_h_max;
}

dds_return_t tsd_server_info_publish(tsd_server *srv) {
  const tsd_config *c = &srv->cfg;
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  trishake_ServerInfo si;
  memset(&si, 0, sizeof si);
  si.bench_id = (char *)c->bench_id;
  si.server_version = TRISHAKE_VERSION;
  si.host = host;
  si.pid = (uint32_t)getpid();
  si.started_s = srv->started_wall_s;
  robot_description(&c->robot, &si.robot);
  si.monitor_rate_hz = c->monitor_rate_hz;
  si.block_size = c->block_size;
  si.lead_time_s = c->lead_time_s;
  si.queue_max = c->queue_max;
  si.default_ramp_s = c->default_ramp_s;
  si.abort_ramp_s = c->abort_ramp_s;
  si.max_rate_hz = c->max_rate_hz;
  si.max_duration_s = c->max_duration_s;
  si.max_harmonics = c->max_harmonics;
  si.max_record_samples = c->max_record_samples;
  dds_return_t rc = dds_write(srv->wr_info, &si);
  if (rc < 0)
    tsd_logf(&srv->log, TSD_ERROR, "writing ServerInfo: %s", dds_strretcode(rc));
  return rc;
}
