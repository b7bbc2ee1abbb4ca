/* The executor: the table on its monotonic clock, sample k of a run at
 * t0 + k / rate, and what it publishes (FeedbackBlock, TableState). */
#include <dds/dds.h>
#include <math.h>
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "node.h"
#include "trishake.h"
#include "trishake/wire.h"

/* The table idles at this rate until a run brings its own. */
#define TST__IDLE_RATE_HZ 1000.0
#define TST__STATE_PERIOD_S 0.1

/* The feedback of the block being executed. */
typedef struct tst__fb {
  const tst_node_block *blk;
  uint32_t n;                       /* samples filled */
  double *rho, *rhodot, *force, *tau_ff, *err, *pose, *accel, *late; /* one allocation */
} tst__fb;

typedef struct tst__node {
  const tst_node_config *cfg;
  dds_entity_t pp, wr_fb, wr_state;
  tst_node_rx *rx;
  tsw_liveliness *alive;
  tst_driver *drv;
  tst_table *t;
  double rate_hz;
  /* the run */
  char run_id[128];       /* "" none */
  bool run_live;          /* executing (else its blocks are dropped) */
  tst_node_block *blocks; /* the run's blocks not yet executed, in order */
  uint64_t next_first;    /* the sample the next block must start at */
  int64_t start_tick;     /* the tick sample 0 executes at */
  uint64_t k;             /* the next run sample */
  bool fault_applied;
  double prev_rho[3], prev_rhodot[3];
  tst__fb fb;
  /* state */
  uint64_t state_seq, late_samples;
  tst_mode last_mode;
  double last_state_s;
  char host[64];
  char last_request[128];
  bool clock_reset;       /* a new table at a new rate: ticks count from this one */
  unsigned runs;          /* runs begun */
  tst_node_block *waiting; /* blocks of a run that came while the table was busy */
  char waiting_id[128];
  tst_node_daemon daemon;  /* this tick's view of the bench's daemon */
} tst__node;

static void tst__fb_free(tst__fb *f) {
  free(f->rho);
  memset(f, 0, sizeof *f);
}

static bool tst__fb_begin(tst__fb *f, const tst_node_block *b) {
  tst__fb_free(f);
  double *buf = malloc((size_t)b->count * 22 * sizeof *buf);
  if (!buf) return false;
  const size_t n3 = (size_t)b->count * 3;
  f->blk = b;
  f->rho = buf;
  f->rhodot = buf + n3;
  f->force = buf + 2 * n3;
  f->tau_ff = buf + 3 * n3;
  f->err = buf + 4 * n3;
  f->pose = buf + 5 * n3;
  f->accel = buf + 6 * n3;
  f->late = buf + 7 * n3;
  return true;
}

static dds_sequence_double tst__seq(double *p, uint32_t n) {
  return (dds_sequence_double){._maximum = n, ._length = n, ._buffer = p, ._release = false};
}

/* Publishes the block's feedback so far (all of it, or what a stop left). */
static void tst__fb_publish(tst__node *N, const char *bench) {
  tst__fb *f = &N->fb;
  if (!f->blk || f->n == 0) return;
  const tst_node_block *b = f->blk;
  trishake_FeedbackBlock m = {
      .bench_id = (char *)bench,
      .request_id = (char *)b->request_id,
      .hdr = {.bench_id = (char *)bench,
              .request_id = (char *)b->request_id,
              .block_seq = b->seq,
              .last = b->last && f->n == b->count,
              .first_sample = b->first,
              .count = f->n,
              .t0_s = b->t0_s,
              .period_s = b->period_s},
      .rho_m = tst__seq(f->rho, 3 * f->n),
      .rhodot_mps = tst__seq(f->rhodot, 3 * f->n),
      .force_N = tst__seq(f->force, 3 * f->n),
      .tau_ff_N = tst__seq(f->tau_ff, 3 * f->n),
      .error_m = tst__seq(f->err, 3 * f->n),
      .pose = tst__seq(f->pose, 3 * f->n),
      .accel = tst__seq(f->accel, 3 * f->n),
      .late_us = tst__seq(f->late, f->n)};
  const dds_return_t rc = dds_write(N->wr_fb, &m);
  if (rc < 0) fprintf(stderr, "trishake-table: writing feedback: %s\n", tsw_strret(rc));
  f->n = 0;
}

static trishake_Reason tst__reason(tst_reason r) {
  switch (r) {
  case TST_REASON_NONE: return trishake_REASON_NONE;
  case TST_REASON_TRACKING: return trishake_REASON_TRACKING;
  case TST_REASON_SATURATION: return trishake_REASON_SATURATION;
  case TST_REASON_STROKE_END: return trishake_REASON_STROKE_END;
  case TST_REASON_UNDERRUN: return trishake_REASON_UNDERRUN;
  case TST_REASON_TABLE_FAULT: return trishake_REASON_TABLE_FAULT;
  case TST_REASON_SERVER_LOST: return trishake_REASON_SERVER_LOST;
  }
  return trishake_REASON_TABLE_FAULT;
}

static void tst__publish_state(tst__node *N, const tst_status *st, double now) {
  const tst_params *p = &N->cfg->params;
  /* At rest a lost daemon is news, not a fault: the message says so (after
   * the last fault's, which stays), until a daemon of the bench is back. */
  char msg[sizeof st->message + 128];
  if (N->daemon.lost && st->mode != TST_MODE_OFF && st->reason != TST_REASON_SERVER_LOST)
    snprintf(msg, sizeof msg, "%s%sno daemon: its liveliness was lost at t = %.3f s (the table's clock)",
             st->message, st->message[0] ? "; " : "", N->daemon.since_s);
  else
    snprintf(msg, sizeof msg, "%s", st->message);
  trishake_TableState m = {
      .bench_id = (char *)N->cfg->bench_id,
      .seq = ++N->state_seq,
      .time_s = now,
      .mode = (trishake_TableMode)st->mode,
      .fault = tst__reason(st->reason),
      .message = msg,
      .plant = (char *)tst_virtual_ops.name,
      .table_version = (char *)N->cfg->version,
      .host = N->host,
      .pid = (uint32_t)getpid(),
      .request_id = N->last_request,
      .samples_executed = st->samples_run,
      .late_samples = N->late_samples,
      .underruns = st->underruns,
      .params = {.feedforward = p->feedforward,
                 .kp_Npm = p->kp_Npm,
                 .ki_Nps_m = p->ki_Nps_m,
                 .kd_Nspm = p->kd_Nspm,
                 .force_constant_NpA = p->force_constant_NpA,
                 .current_peak_A = p->current_peak_A,
                 .current_lag_s = p->current_lag_s,
                 .friction_viscous_Nspm = p->friction_viscous_Nspm,
                 .friction_coulomb_N = p->friction_coulomb_N,
                 .encoder_resolution_m = p->encoder_resolution_m,
                 .accel_noise_mps2 = p->accel_noise_mps2,
                 .payload_mass_kg = p->payload_mass_kg + N->cfg->extra_payload_kg,
                 .payload_inertia_kgm2 = p->payload_inertia_kgm2 + N->cfg->extra_payload_inertia_kgm2,
                 .tracking_limit_m = p->tracking_limit_m,
                 .tracking_samples = p->tracking_samples,
                 .saturation_samples = p->saturation_samples,
                 .stroke_end_zone_m = p->stroke_end_zone_m,
                 .rest_ramp_s = p->rest_ramp_s}};
  const dds_return_t rc = dds_write(N->wr_state, &m);
  if (rc < 0) fprintf(stderr, "trishake-table: writing the table state: %s\n", tsw_strret(rc));
  N->last_mode = st->mode;
  N->last_state_s = now;
}

/* (Re)opens the plant and the table at rate_hz, the plant at rest at `p`.
 * On failure the table there was stays (a run at a rate the parameters
 * refuse is dropped, the table serves the next). */
static int tst__open_table(tst__node *N, double rate_hz, const double p[3]) {
  tst_virtual_config vc = {.robot = N->cfg->robot,
                           .params = N->cfg->params,
                           .extra_payload_kg = N->cfg->extra_payload_kg,
                           .extra_payload_inertia_kgm2 = N->cfg->extra_payload_inertia_kgm2,
                           .seed = N->cfg->seed};
  memcpy(vc.start_p, p, sizeof vc.start_p);
  tst_driver *drv = NULL;
  int rc = tst_virtual_ops.open(&vc, 1.0 / rate_hz, &drv);
  if (rc) {
    const double substeps = 1.0 / (rate_hz * N->cfg->params.max_substep_s);
    if (rc == TST_EINVAL && !(substeps <= TST_MAX_SUBSTEPS))
      fprintf(stderr, "trishake-table: the virtual plant: max_substep_s %g takes %g sub-steps a sample "
              "at %g Hz, more than %d\n", N->cfg->params.max_substep_s, substeps, rate_hz,
              TST_MAX_SUBSTEPS);
    else
      fprintf(stderr, "trishake-table: the virtual plant: %s\n", tst_strerror(rc));
    return rc;
  }
  tsk_diag d = {{0}};
  tst_table *t = NULL;
  rc = tst_table_new(&tst_virtual_ops, drv, &N->cfg->robot, &N->cfg->params, rate_hz, &t, &d);
  if (rc) {
    fprintf(stderr, "trishake-table: %s\n", d.msg);
    tst_virtual_ops.close(drv);
    return rc;
  }
  if (N->t) tst_table_free(N->t);
  if (N->drv) tst_virtual_ops.close(N->drv);
  N->t = t;
  N->drv = drv;
  N->rate_hz = rate_hz;
  return TST_OK;
}

static void tst__drop_blocks(tst__node *N) {
  for (tst_node_block *b = N->blocks, *n; b; b = n) {
    n = b->next;
    tst_node_block_free(b);
  }
  N->blocks = NULL;
}

/* A stop: what executed is published, the rest of the run ignored. */
static void tst__end_run(tst__node *N) {
  tst__fb_publish(N, N->cfg->bench_id);
  tst__fb_free(&N->fb); /* its block is the first of N->blocks */
  tst__drop_blocks(N);
  N->run_live = false;
}

/* A block's checks (tst_block_check), continuous with the block before
 * unless a gap (a lost block: its samples are underruns when they come
 * due) is in between. NULL or what is wrong. */
static const char *tst__check_block(tst__node *N, const tst_node_block *b, char *why, size_t n) {
  const tst_block v = {.seq = b->seq, .first = b->first, .count = b->count, .period_s = b->period_s,
                       .pose = b->pose, .rho_m = b->rho, .rhodot_mps = b->rhodot,
                       .rhoddot_mps2 = b->rhoddot, .tau_N = b->tau};
  const bool contiguous = b->first > 0 && b->first == N->next_first;
  if (tst_block_check(&v, N->rate_hz, N->cfg->robot.limits.stroke_half_m,
                      contiguous ? N->prev_rho : NULL, N->prev_rhodot, why, n) != TST_OK)
    return why;
  const size_t lx = (size_t)(b->count - 1) * 3;
  memcpy(N->prev_rho, b->rho + lx, sizeof N->prev_rho);
  memcpy(N->prev_rhodot, b->rhodot + lx, sizeof N->prev_rhodot);
  N->next_first = b->first + b->count;
  return NULL;
}

/* Takes the blocks the reader thread queued: the current run's are
 * checked and kept, a new run begins from its block 0 when the table is
 * not running, the rest is dropped. */
static void tst__take_blocks(tst__node *N, int64_t *tick) {
  tst_node_block *b = tst_node_rx_take(N->rx);
  tst_status st;
  tst_table_status(N->t, &st);
  if (N->waiting && (st.mode == TST_MODE_READY || st.mode == TST_MODE_FAULT)) {
    /* the run that came while the table was stopping: its turn now */
    tst_node_block *w = N->waiting;
    while (w->next) w = w->next;
    w->next = b;
    b = N->waiting;
    N->waiting = NULL;
    N->waiting_id[0] = '\0';
  }
  while (b) {
    tst_node_block *next = b->next;
    b->next = NULL;
    tst_table_status(N->t, &st);
    const bool ours = N->run_live && strcmp(b->request_id, N->run_id) == 0;
    const bool idle = st.mode == TST_MODE_READY || st.mode == TST_MODE_FAULT;
    const bool fresh = b->seq == 0 && b->first == 0 && strcmp(b->request_id, N->run_id) != 0;
    if (!ours && ((fresh && !idle && !N->waiting) || strcmp(b->request_id, N->waiting_id) == 0)) {
      /* a new run while the table stops or runs: kept for when it is at rest */
      snprintf(N->waiting_id, sizeof N->waiting_id, "%s", b->request_id);
      tst_node_block **pp = &N->waiting;
      while (*pp) pp = &(*pp)->next;
      *pp = b;
      b = next;
      continue;
    }
    if (!ours && idle && !N->run_live && fresh && N->daemon.lost) {
      tst_node_block_free(b); /* its daemon is gone: nobody would send the rest */
      b = next;
      continue;
    }
    if (!ours && idle && !N->run_live && fresh) {
      /* a new run: its rate, the approach to its first sample, and t0 */
      const double rate = 1.0 / b->period_s;
      if (!(rate > 0) || !isfinite(rate) || rate > 1e6) {
        tst_node_block_free(b);
        b = next;
        continue;
      }
      if (fabs(rate - N->rate_hz) > 1e-9 * rate) {
        tst_virtual_truth tr;
        tst_virtual_get_truth(N->drv, &tr);
        if (tst__open_table(N, rate, tr.p) != TST_OK) {
          tst_node_block_free(b);
          b = next;
          continue;
        }
        *tick = 0; /* the new table's clock starts at this tick */
        N->clock_reset = true;
      }
      snprintf(N->run_id, sizeof N->run_id, "%s", b->request_id);
      snprintf(N->last_request, sizeof N->last_request, "%s", b->request_id);
      N->run_live = true;
      N->next_first = 0;
      N->k = 0;
      N->fault_applied = false;
      if (N->runs++ == 1) { /* --fault is the first run's: the plant is repaired after it */
        const tst_fault none = {.kind = TST_FAULT_NONE};
        (void)tst_virtual_inject(N->drv, &none);
      }
      tst_command first;
      memset(&first, 0, sizeof first);
      memcpy(first.rho_m, b->rho, sizeof first.rho_m);
      if (tst_table_start_run(N->t, &first) != TST_OK) {
        tst_table_stop(N->t, TST_REASON_TABLE_FAULT, "the run's first sample is outside the stroke");
        N->run_live = false;
        tst_node_block_free(b);
        b = next;
        continue;
      }
      /* t0: the first block arrived about lead_time_s before its first
       * sample was due on the daemon's clock; the table adds its approach
       * (it moves to the first sample first). Every later block arrives
       * lead_time_s + approach_s ahead of its turn. */
      double lead = tst_node_rx_lead_time_s(N->rx);
      if (lead < 0) lead = 0.05;
      const double approach = N->cfg->params.approach_s;
      const double wait_s = fmax(b->arrival_s + lead + approach - tst_node_now_s(), approach);
      N->start_tick = *tick + (int64_t)ceil(wait_s * N->rate_hz);
    }
    if (N->run_live && strcmp(b->request_id, N->run_id) == 0 && b->first < N->next_first) {
      tst_node_block_free(b); /* a duplicate, or a block older than one taken: its samples are past */
    } else if (N->run_live && strcmp(b->request_id, N->run_id) == 0) {
      char why[200];
      if (tst__check_block(N, b, why, sizeof why)) {
        char msg[240];
        snprintf(msg, sizeof msg, "bad command block: %s", why);
        tst_table_stop(N->t, TST_REASON_TABLE_FAULT, msg);
        tst_node_block_free(b);
        tst__end_run(N);
      } else {
        tst_node_block **pp = &N->blocks;
        while (*pp) pp = &(*pp)->next;
        *pp = b;
      }
    } else {
      tst_node_block_free(b);
    }
    b = next;
  }
}

static void tst__sleep_until(double t_s) {
  struct timespec ts;
  ts.tv_sec = (time_t)floor(t_s);
  ts.tv_nsec = (long)((t_s - floor(t_s)) * 1e9);
  if (ts.tv_nsec >= 1000000000L) {
    ts.tv_sec++;
    ts.tv_nsec -= 1000000000L;
  }
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) != 0) {
  }
}

/* The daemon's liveliness lost: a running table stops by itself (the smooth
 * stop of every detector), one at rest only says so (tst__publish_state).
 * Returns whether the view changed (the state is then published now). */
static bool tst__watch_daemon(tst__node *N) {
  const bool was_lost = N->daemon.lost;
  tst_node_daemon_get(N->rx, &N->daemon);
  if (!N->daemon.lost) return was_lost;
  tst_status st;
  tst_table_status(N->t, &st);
  if (st.mode == TST_MODE_RUNNING) {
    char msg[sizeof st.message];
    snprintf(msg, sizeof msg,
             "the daemon's liveliness was lost (its BenchState writer silent for the %.1f s lease) "
             "at t = %.3f s",
             1e-3 * TSW_WRITER_LEASE_MS, st.run_t_s);
    tst_table_stop(N->t, TST_REASON_SERVER_LOST, msg);
  }
  for (tst_node_block *b = N->waiting, *n; b; b = n) { /* a run of the daemon gone */
    n = b->next;
    tst_node_block_free(b);
  }
  N->waiting = NULL;
  N->waiting_id[0] = '\0';
  return !was_lost;
}

/* One tick: sample `tick` of the table's clock. */
static int tst__tick(tst__node *N, int64_t *tick, double due, bool stopping) {
  const bool daemon_news = tst__watch_daemon(N);
  tst__take_blocks(N, tick);
  tst_status st;
  tst_table_status(N->t, &st);
  const tst_command *cmd = NULL;
  tst_command c;
  const tst_node_block *b = NULL;
  uint32_t i = 0;
  if (N->run_live && st.mode == TST_MODE_RUNNING && *tick >= N->start_tick &&
      !tst_table_approaching(N->t)) {
    b = N->blocks;
    if (b && N->k >= b->first && N->k < b->first + b->count) {
      i = (uint32_t)(N->k - b->first);
      for (int j = 0; j < 3; j++) {
        const size_t x = (size_t)i * 3 + (size_t)j;
        c.pose[j] = b->pose[x];
        c.rho_m[j] = b->rho[x];
        c.rhodot_mps[j] = b->rhodot[x];
        c.rhoddot_mps2[j] = b->rhoddot[x];
        c.tau_N[j] = b->tau[x];
      }
      cmd = &c;
    } else {
      b = NULL; /* nothing due: an underrun */
    }
    if (N->cfg->fault.kind != TST_FAULT_NONE && !N->fault_applied && N->runs == 1 &&
        (double)N->k / N->rate_hz >= N->cfg->fault.t_s) {
      N->fault_applied = true;
      if (tst_virtual_inject(N->drv, &N->cfg->fault) != TST_OK)
        fprintf(stderr, "trishake-table: the injected fault was refused\n");
    }
  }
  const double late_us = 1e6 * (tst_node_now_s() - due);
  if (cmd && late_us > 1e6 / N->rate_hz) N->late_samples++; /* run samples only */
  tst_feedback fb;
  int rc = tst_table_step(N->t, cmd, &fb);
  if (rc != TST_OK) {
    fprintf(stderr, "trishake-table: the %s driver failed: %s\n", tst_virtual_ops.name, tst_strerror(rc));
    return rc;
  }
  if (fb.command && b) {
    if (N->fb.blk != b && !tst__fb_begin(&N->fb, b)) return TST_ENOMEM;
    tst__fb *f = &N->fb;
    for (int j = 0; j < 3; j++) {
      const size_t x = (size_t)f->n * 3 + (size_t)j;
      f->rho[x] = fb.rho_m[j];
      f->rhodot[x] = fb.rhodot_mps[j];
      f->force[x] = fb.force_N[j];
      f->tau_ff[x] = fb.tau_ff_N[j];
      f->err[x] = fb.error_m[j];
      f->pose[x] = fb.pose[j];
      f->accel[x] = fb.accel[j];
    }
    f->late[f->n] = late_us;
    f->n++;
    N->k++;
    if (f->n == b->count) { /* the block executed: published, freed */
      tst__fb_publish(N, N->cfg->bench_id);
      N->blocks = b->next;
      const bool last = b->last;
      tst__fb_free(&N->fb);
      tst_node_block_free((tst_node_block *)b);
      if (last) {
        tst_table_end_run(N->t);
        N->run_live = false;
      }
    }
  }
  tst_table_status(N->t, &st);
  if (N->run_live && st.mode != TST_MODE_RUNNING) tst__end_run(N); /* it stopped itself */
  if (stopping && st.mode == TST_MODE_RUNNING) tst_table_stop(N->t, TST_REASON_NONE, "");
  const double now = tst_node_now_s();
  if (st.mode != N->last_mode && N->last_request[0]) /* the operator's log: each change */
    fprintf(stderr, "trishake-table: %s: %s after %llu samples%s%s\n", N->last_request,
            tst_mode_name(st.mode), (unsigned long long)st.samples_run,
            st.reason != TST_REASON_NONE ? ": " : "", st.reason != TST_REASON_NONE ? st.message : "");
  if (st.mode != N->last_mode || daemon_news || now - N->last_state_s >= TST__STATE_PERIOD_S)
    tst__publish_state(N, &st, now);
  (*tick)++;
  return TST_OK;
}

static dds_entity_t tst__writer(dds_entity_t pp, tsw_topic t) {
  dds_entity_t tp = tsw_topic_create(pp, t);
  if (tp < 0) return tp;
  dds_qos_t *q = tsw_writer_qos(t, false);
  dds_entity_t w = dds_create_writer(pp, tp, q, NULL);
  dds_delete_qos(q);
  return w;
}

int tst_node_run(const tst_node_config *cfg, const volatile sig_atomic_t *stop) {
  tst__node N = {.cfg = cfg, .last_mode = TST_MODE_OFF};
  if (gethostname(N.host, sizeof N.host - 1) != 0) snprintf(N.host, sizeof N.host, "host");
  char err[256] = "";
  N.pp = tsw_participant_create(cfg->domain, cfg->secure_dir, err, sizeof err);
  if (N.pp < 0) {
    fprintf(stderr, "trishake-table: the participant: %s\n", err[0] ? err : tsw_strret(N.pp));
    return 1;
  }
  /* Cyclone's receive, lease and event threads above the rest where
   * allowed: they tell the table its daemon died, and on a loaded machine
   * a starved lease check would leave it to the underrun. */
  const int raised = tsw_dds_threads_raise();
  if (raised <= 0)
    fprintf(stderr, "trishake-table: DDS threads keep the table's nice (%s): under load its daemon's "
            "death is noticed later\n", raised < 0 ? strerror(-raised) : "none found");
  int status = 1;
  N.wr_fb = tst__writer(N.pp, TSW_FEEDBACK);
  N.wr_state = N.wr_fb < 0 ? N.wr_fb : tst__writer(N.pp, TSW_TABLE_STATE);
  if (N.wr_state < 0) {
    fprintf(stderr, "trishake-table: the feedback and state writers: %s\n", tsw_strret(N.wr_state));
    goto out;
  }
  if (!(N.rx = tst_node_rx_start(N.pp, cfg->bench_id, cfg->realtime, err, sizeof err))) {
    fprintf(stderr, "trishake-table: %s\n", err);
    goto out;
  }
  /* the daemon takes the table's writers silent for a lease as a lost table */
  const dds_entity_t leased[2] = {N.wr_fb, N.wr_state};
  if (!(N.alive = tsw_liveliness_start(leased, 2))) {
    fprintf(stderr, "trishake-table: cannot start the liveliness thread\n");
    goto out;
  }
  const double zero[3] = {0, 0, 0};
  if (tst__open_table(&N, TST__IDLE_RATE_HZ, zero) != TST_OK) goto out;
  /* --realtime on: the executor ahead of the rest of the machine where it
   * may be (it sleeps every sample); without the privilege it runs as it is. */
  if (cfg->realtime) {
    struct sched_param sp = {.sched_priority = 50};
    const int sched_rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (sched_rc != 0)
      fprintf(stderr, "trishake-table: no real-time priority (%s): timing as the machine allows\n",
              strerror(sched_rc));
  }
  fprintf(stderr, "trishake-table: bench %s, domain %u, plant %s, feedforward %s: ready\n",
          cfg->bench_id, cfg->domain, tst_virtual_ops.name, cfg->params.feedforward ? "on" : "off");
  int64_t tick = 0;
  double base = tst_node_now_s();
  double rate = N.rate_hz;
  int rc = TST_OK;
  for (;;) {
    const bool stopping = *stop != 0;
    tst_status st;
    tst_table_status(N.t, &st);
    if (stopping && st.mode != TST_MODE_RUNNING && st.mode != TST_MODE_HOLDING) break;
    const double due = base + (double)tick / rate;
    tst__sleep_until(due);
    rc = tst__tick(&N, &tick, due, stopping);
    if (rc != TST_OK) break;
    if (N.clock_reset) { /* a new table: its clock counts from this tick */
      N.clock_reset = false;
      base = due;
      rate = N.rate_hz;
    }
  }
  tst_status st;
  tst_table_status(N.t, &st);
  (void)tst_table_disable(N.t);
  st.mode = TST_MODE_OFF;
  tst__publish_state(&N, &st, tst_node_now_s());
  fprintf(stderr, "trishake-table: off (%llu underruns, %llu late samples)\n",
          (unsigned long long)st.underruns, (unsigned long long)N.late_samples);
  status = rc == TST_OK ? 0 : 1;
out:
  tsw_liveliness_stop(N.alive);
  tst_node_rx_stop(N.rx);
  tst__end_run(&N);
  for (tst_node_block *b = N.waiting, *n; b; b = n) {
    n = b->next;
    tst_node_block_free(b);
  }
  if (N.t) tst_table_free(N.t);
  if (N.drv) tst_virtual_ops.close(N.drv);
  dds_delete(N.pp);
  return status;
}
