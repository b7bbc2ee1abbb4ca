/*
 * faketable: a stand-in for trishake-table in the tests. It says a
 * TableState for its bench (the mode given, RUNNING while it echoes a run,
 * READY after it) and answers each CommandBlock of its bench with a
 * FeedbackBlock numbered like it, whose measured rho is the command minus a
 * known error: the daemon's tracking RMS for a run is then that error.
 * Without a daemon it can also say what a daemon would (--server, --state,
 * --status), for the clients' tests.
 *
 *   faketable --domain N [--bench ID] [--secure DIR] [--duration S] [--ready-file PATH]
 *     the table:   [--mode off|ready|running|holding|fault] [--fault REASON[:MESSAGE]]
 *                  [--request-id ID] [--late-samples N] [--underruns N]
 *     its answers: [--error-m E|E1,E2,E3] [--force-N F1,F2,F3] [--tau-ff-N T1,T2,T3]
 *                  [--accel A1,A2,A3] [--accel-scale G] [--at-once] [--lead-s S]
 *                  [--skip-block N] [--hold-after-blocks N] [--silent-after-blocks N]
 *                  [--watch-bench]
 *     a daemon's:  [--server] [--state] [--status ID]
 *
 * The TableState (every 0.1 s and at each change; durable): plant
 * "virtual", version "faketable", host "faketable-host", request the
 * run's (before one, --request-id, default ""), samples executed (fed
 * back), --late-samples and --underruns (default 0), params feedforward on,
 * kp_Npm 20000, tracking_limit_m 0.0005, tracking_samples 20, rest_ramp_s
 * 0.2; fault and message (--fault, default tracking and "err2 0.61 mm over
 * 0.5 mm for 20 samples"; REASON as in REASON_*, any case) only while
 * HOLDING or FAULT.
 * The FeedbackBlock of a command block: error_m[k][j] = E_j (--error-m,
 * default 1e-4 each), rho_m = commanded - error, rhodot_mps and pose as
 * commanded, force_N F_j (default 1, 2, 3), tau_ff_N T_j (default 0),
 * accel A_j (theta, x, y; default 7, 0.3, 0.4), late_us 0. It is published
 * when the block's last sample is due (block 0 due --lead-s after it came,
 * default 0.05 s), or as the block comes with --at-once.
 * --accel-scale G: accel is (0, G xddot, G yddot) of the commanded
 *   platform, by the backward second difference of its x, y.
 * --skip-block N: never answers block_seq N (a gap for the reader).
 * --hold-after-blocks N: after answering N blocks of a run the table
 *   "stops itself": HOLDING with --fault's reason and message, answers
 *   nothing more, and is at rest (FAULT) 0.1 s later.
 * --silent-after-blocks N: answers N blocks, then nothing while its state
 *   and liveliness go on (a silent table).
 * --watch-bench also prints the first BenchState of its bench that carries
 *   a measured sample: "bench_measured: err E1 E2 E3 force F1 F2 F3 accel
 *   A0 A1 A2".
 * --server: a ServerInfo for the bench (host "faketable-host"); --state:
 *   BenchStates at 50 Hz of request "tp-run" with measured fields (rho_m
 *   0.001, 0.002, 0.003; error_m 1.5e-6, -2.5e-6, 0; force 11, -12.5, 13;
 *   accel 0.5, 1.25, -2); --status ID: a final RequestStatus of ID
 *   (REQ_FAILED, REASON_TRACKING, "err2 over its limit", 2500/5000 samples
 *   measured, tracking_rms_m 1.25e-5, 2e-5, 3.5e-6, tracking_peak_m 4.5e-5,
 *   6.05e-5, 1e-5, peak force 181.25, 190, 75, peak accel 3.2125).
 *
 * --secure DIR: a secure participant with those credentials. Every entity
 * it cannot create is said on stderr ("faketable: the TableState writer:
 * Not Allowed By Security"), then it exits 1.
 * Stdout: "ready" once every entity exists (and --ready-file written), and
 * at exit (SIGTERM, SIGINT, --duration, default 60 s) "commands: B blocks,
 * S samples, feedback: F blocks". Exit status: 0, 1 a DDS error (said on
 * stderr), 2 bad arguments.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "faketable.h"
#include "trishake/ddsclient.h"

void ft_publish_state(ft_fake *f) {
  const bool stopped = f->mode == trishake_TABLE_HOLDING || f->mode == trishake_TABLE_FAULT;
  trishake_TableState st = {.bench_id = (char *)f->c.bench, .seq = f->seq++,
                            .time_s = tsdc_now_s(), .mode = f->mode,
                            .fault = stopped ? f->reason : trishake_REASON_NONE,
                            .message = (char *)(stopped ? f->message : ""),
                            .plant = "virtual", .table_version = "faketable", .host = FT_HOST,
                            .pid = (uint32_t)getpid(), .request_id = f->request_id,
                            .samples_executed = f->fb_samples,
                            .late_samples = f->late_samples, .underruns = f->underruns,
                            .params = {.feedforward = true, .kp_Npm = 20000,
                                       .tracking_limit_m = 0.0005, .tracking_samples = 20,
                                       .rest_ramp_s = 0.2}};
  dds_return_t rc = dds_write(f->wr_state, &st);
  if (rc < 0) fprintf(stderr, "faketable: writing TableState: %s\n", dds_strretcode(rc));
}

static int bad(const char *opt, const char *v) {
  fprintf(stderr, "faketable: bad %s%s%s (see the comment at the top of faketable.c)\n", opt,
          v ? " " : "", v ? v : "");
  return 2;
}

static int table_mode(const char *s, trishake_TableMode *m) {
  for (int i = trishake_TABLE_OFF; i <= trishake_TABLE_FAULT; i++)
    if (strcasecmp(s, tsw_table_mode_name((trishake_TableMode)i) + strlen("TABLE_")) == 0) {
      *m = (trishake_TableMode)i;
      return 0;
    }
  return -1;
}

/* "REASON[:MESSAGE]" (the reason as in REASON_<name>, any case). */
static int fault_of(ft_fake *f, const char *s, char *buf, size_t size) {
  snprintf(buf, size, "%s", s);
  char *msg = strchr(buf, ':');
  if (msg) *msg++ = '\0';
  for (int i = trishake_REASON_NONE; i <= trishake_REASON_SERVER_LOST; i++)
    if (strcasecmp(buf, tsw_reason_name((trishake_Reason)i) + strlen("REASON_")) == 0) {
      f->reason = (trishake_Reason)i;
      if (msg) f->message = msg;
      return 0;
    }
  return -1;
}

static int count_of(const char *v, long *out) {
  return tt_long(v, out) == 0 && *out >= 0 ? 0 : -1;
}

/* The options into f and the rest: 0, or the exit status of bad ones. */
typedef struct ft_opts {
  double duration_s;
  const char *ready_file;
  bool watch, server, state;
  const char *status_id;
  char fault_buf[512];
} ft_opts;

static int options(int argc, char **argv, ft_fake *f, ft_opts *o) {
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (!strcmp(a, "--at-once")) f->at_once = true;
    else if (!strcmp(a, "--watch-bench")) o->watch = true;
    else if (!strcmp(a, "--server")) o->server = true;
    else if (!strcmp(a, "--state")) o->state = true;
    else {
      const char *v = i + 1 < argc ? argv[++i] : NULL;
      long n = 0;
      if (!v) return bad(a, "(no value)");
      const int common = tt_common_opt(&f->c, a, v);
      if (common < 0) return 2;
      if (common > 0) continue;
      if (!strcmp(a, "--mode")) {
        if (table_mode(v, &f->mode) < 0) return bad(a, v);
      } else if (!strcmp(a, "--fault")) {
        if (fault_of(f, v, o->fault_buf, sizeof o->fault_buf) < 0) return bad(a, v);
      } else if (!strcmp(a, "--request-id"))
        snprintf(f->request_id, sizeof f->request_id, "%s", v);
      else if (!strcmp(a, "--late-samples") || !strcmp(a, "--underruns")) {
        if (count_of(v, &n) < 0) return bad(a, v);
        *(a[2] == 'l' ? &f->late_samples : &f->underruns) = (unsigned long long)n;
      } else if (!strcmp(a, "--error-m")) {
        if (tt_triple(v, f->error_m) < 0) return bad(a, v);
      } else if (!strcmp(a, "--force-N")) {
        if (tt_triple(v, f->force_N) < 0) return bad(a, v);
      } else if (!strcmp(a, "--tau-ff-N")) {
        if (tt_triple(v, f->tau_ff_N) < 0) return bad(a, v);
      } else if (!strcmp(a, "--accel")) {
        if (tt_triple(v, f->accel) < 0) return bad(a, v);
      } else if (!strcmp(a, "--accel-scale")) {
        f->scaled_accel = true;
        if (tt_double(v, &f->accel_scale) < 0 || !isfinite(f->accel_scale)) return bad(a, v);
      } else if (!strcmp(a, "--lead-s")) {
        if (tt_double(v, &f->lead_s) < 0 || !(f->lead_s >= 0 && f->lead_s < 60)) return bad(a, v);
      } else if (!strcmp(a, "--skip-block")) {
        if (count_of(v, &f->skip_block) < 0) return bad(a, v);
      } else if (!strcmp(a, "--hold-after-blocks")) {
        if (count_of(v, &f->hold_after) < 0) return bad(a, v);
      } else if (!strcmp(a, "--silent-after-blocks")) {
        if (count_of(v, &f->silent_after) < 0) return bad(a, v);
      } else if (!strcmp(a, "--duration")) {
        if (tt_double(v, &o->duration_s) < 0 || !(o->duration_s > 0 && o->duration_s < 1e6))
          return bad(a, v);
      } else if (!strcmp(a, "--ready-file"))
        o->ready_file = v;
      else if (!strcmp(a, "--status"))
        o->status_id = v;
      else
        return bad(a, NULL);
    }
  }
  if (f->c.domain < 0) return bad("arguments:", "--domain is required");
  return 0;
}

/* Every entity asked for; each one that fails is said. 0 or -1. */
static int entities(ft_fake *f, const ft_opts *o, dds_entity_t pp, ft_daemon *d) {
  f->wr_state = tt_writer(&f->c, pp, TSW_TABLE_STATE);
  f->wr_fb = tt_writer(&f->c, pp, TSW_FEEDBACK);
  f->rd_cmd = tt_reader(&f->c, pp, TSW_COMMAND);
  f->rd_bench = o->watch ? tt_reader(&f->c, pp, TSW_BENCH_STATE) : 0;
  d->wr_info = o->server ? tt_writer(&f->c, pp, TSW_SERVER_INFO) : 0;
  d->wr_state = o->state ? tt_writer(&f->c, pp, TSW_BENCH_STATE) : 0;
  d->wr_status = o->status_id ? tt_writer(&f->c, pp, TSW_STATUS) : 0;
  d->status_id = o->status_id;
  const dds_entity_t all[] = {f->wr_state, f->wr_fb,     f->rd_cmd,    f->rd_bench,
                              d->wr_info,  d->wr_state, d->wr_status};
  for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
    if (all[i] < 0) return -1;
  return 0;
}

static int serve(ft_fake *f, const ft_opts *o, ft_daemon *d) {
  ft_publish_state(f);
  if (ft_daemon_once(f, d) < 0) return 1;
  if (o->ready_file) {
    FILE *rf = fopen(o->ready_file, "w");
    if (!rf || fclose(rf) != 0) {
      fprintf(stderr, "faketable: cannot write %s\n", o->ready_file);
      return 1;
    }
  }
  printf("ready\n");
  fflush(stdout);
  const double start = tsdc_now_s();
  double next_table = start + 0.1, next_bench = start;
  while (!tt_stop && tsdc_now_s() - start < o->duration_s) {
    ft_take_commands(f);
    ft_execute(f);
    if (o->watch && !f->bench_seen) ft_watch_bench(f);
    const double now = tsdc_now_s();
    if (now >= next_table) {
      ft_publish_state(f);
      next_table += 0.1;
    }
    if (o->state && now >= next_bench) {
      next_bench += 0.02;
      if (ft_daemon_state(f, d, now) < 0) return 1;
    }
    dds_sleepfor(DDS_MSECS(2));
  }
  return 0;
}

int main(int argc, char **argv) {
  static ft_fake f; /* its queue: too large for the stack */
  tt_common_init(&f.c, "faketable");
  f.mode = trishake_TABLE_READY;
  f.reason = trishake_REASON_TRACKING;
  f.message = "err2 0.61 mm over 0.5 mm for 20 samples";
  for (int j = 0; j < 3; j++) {
    f.error_m[j] = 1e-4;
    f.force_N[j] = 1.0 + j;
  }
  f.accel[0] = 7.0, f.accel[1] = 0.3, f.accel[2] = 0.4; /* |(xddot, yddot)| = 0.5 */
  f.lead_s = 0.05;
  f.skip_block = f.hold_after = f.silent_after = -1;
  ft_opts o = {.duration_s = 60};
  const int usage = options(argc, argv, &f, &o);
  if (usage) return usage;
  tt_stop_on_signals();
  dds_entity_t pp = tt_participant(&f.c);
  if (pp < 0) return 1;
  ft_daemon d = {0};
  int rc = 1;
  tsw_liveliness *live = NULL;
  if (entities(&f, &o, pp, &d) != 0) {
    /* said */
  } else if (!(live = tsw_liveliness_start((const dds_entity_t[]){f.wr_fb, f.wr_state, d.wr_state},
                                           d.wr_state > 0 ? 3 : 2))) {
    /* the daemon takes the table's writers silent for a lease as a lost
     * table, a table its fake daemon's BenchState writer as a lost daemon */
    fprintf(stderr, "faketable: cannot start the liveliness thread\n");
  } else {
    rc = serve(&f, &o, &d);
    printf("commands: %llu blocks, %llu samples, feedback: %llu blocks\n", f.cmd_blocks,
           f.cmd_samples, f.fb_blocks);
    fflush(stdout);
  }
  tsw_liveliness_stop(live);
  ft_drop_pending(&f);
  dds_delete(pp);
  return rc;
}
