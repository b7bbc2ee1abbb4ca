/* trishake status: the daemons on a domain, from their ServerInfo. */
#include <getopt.h>
#include <jansson.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "dds_cli.h"
#include "trishake/ddsjson.h"

static const char *const cmd = "status";

enum { OPT_WAIT = TSC_DDS_OPT_FIRST_FREE, OPT_LONG, OPT_REQUEST, OPT_JSON };

static const char help[] =
    "usage: trishake status [--domain N] [--bench ID] [--secure DIR] [--wait S] [--long] [--json]\n"
    "       trishake status [--domain N] [--bench ID] [--secure DIR] [--wait S] --request ID\n"
    "\n"
    "Lists the trishake daemons on the domain: bench, host, pid, version, start time,\n"
    "block size, lead time, queue length and limits (mm, N at this edge). Without\n"
    "--wait it listens for one second. With --wait S it exits 0 as soon as a server\n"
    "(of --bench, if given) is there, 7 if none appears within S seconds (scripts\n"
    "use this to wait for a daemon to be ready). --long adds to each line the bench's\n"
    "state (from its BenchState: IDLE, RUNNING, RAMPING_DOWN, FAULT, ? if none came\n"
    "within 0.5 s), its robot (sides, link length in mm, masses in kg), then a line per\n"
    "live request: the running one first with its progress, then the queue in order;\n"
    "without it the line is the same as trishake-fastdds status prints. speed_mmps=none:\n"
    "the robot has no speed limit. --json prints the same as one JSON array (one object\n"
    "per server, SI units; with --long its state, robot and requests too), for scripts.\n"
    "\n"
    "Then a line per table (trishake-table, from its durable TableState; a table\n"
    "is listed also when no server serves its bench): BENCH table mode=READY|RUNNING|\n"
    "HOLDING|FAULT|OFF plant host pid version, the request it executes or last\n"
    "executed and its samples executed, its late samples and underruns (all runs),\n"
    "and fault=REASON it last stopped itself for, with its message. --long adds its\n"
    "parameters (feedforward, gains, limits, payload). In --json a server's object\n"
    "has its bench's table as \"table\" (SI; absent when none).\n"
    "\n"
    "--request ID prints the newest status of request ID on the bench instead (the\n"
    "durable status topic: live requests, the 256 most recently finished, and those a\n"
    "restarted daemon reports interrupted): BENCH ID STATE REASON DONE/TOTAL client=NAME:\n"
    "MESSAGE. It waits up to --wait S (default 1) for a final status; exit 0 when a\n"
    "status was found, 7 when none. A run its table measured adds the tracking\n"
    "summary: per actuator the RMS and peak tracking error (um, or mm once a peak\n"
    "reaches 1 mm) and the peak applied force (N), and the platform's peak\n"
    "horizontal acceleration.\n"
    "\n" TSC_DDS_HELP "  --wait S          wait up to S seconds for a server\n"
    "  --long            add the bench state, the robot and the live requests\n"
    "  --json            JSON instead of lines\n"
    "  --request ID      the newest status of request ID\n"
    "  -h, --help        this help\n"
    "\n"
    "Exit status: 0 at least one server (or the request's status) found, 2 bad input,\n"
    "7 none found.\n";

enum { MAX_LISTED = 256 };

typedef struct ctx {
  const char *bench; /* NULL: any */
  int shown;
  tsdc_server_info *listed; /* MAX_LISTED of them */
} ctx;

typedef struct tables {
  int n;
  tsdc_table_info *t; /* MAX_LISTED of them */
} tables;

static void collect_table(void *p, const tsdc_table_info *t) {
  tables *c = p;
  if (c->n < MAX_LISTED) c->t[c->n++] = *t;
}

static const tsdc_table_info *table_of(const tables *tb, const char *bench_id) {
  for (int k = 0; k < tb->n; k++)
    if (strcmp(tb->t[k].bench_id, bench_id) == 0) return &tb->t[k];
  return NULL;
}

static const char *mode_word(const tsdc_table_info *t) { return tsdc_table_mode_word(t->mode); }
static const char *fault_word(const tsdc_table_info *t) { return tsdc_reason_word(t->fault); }

static void show_table(const tsdc_table_info *t, bool long_form) {
  printf("%s  table mode=%s plant=%s host=%s pid=%u version=%s request=%s executed=%llu "
         "late=%llu underruns=%llu fault=%s%s%s\n",
         t->bench_id, mode_word(t), t->plant, t->host, (unsigned)t->pid, t->version,
         t->request_id[0] ? t->request_id : "-", (unsigned long long)t->samples_executed,
         (unsigned long long)t->late_samples, (unsigned long long)t->underruns, fault_word(t),
         t->message[0] ? ": " : "", t->message);
  if (!long_form) return;
  const trishake_TableParams *p = &t->params;
  printf("  feedforward=%s kp_Npm=%g ki_Nps_m=%g kd_Nspm=%g tracking_limit_mm=%g "
         "tracking_samples=%u saturation_samples=%u stroke_end_zone_mm=%g rest_ramp_s=%g "
         "payload_kg=%g payload_inertia_kgm2=%g\n",
         p->feedforward ? "on" : "off", p->kp_Npm, p->ki_Nps_m, p->kd_Nspm,
         1e3 * p->tracking_limit_m, (unsigned)p->tracking_samples,
         (unsigned)p->saturation_samples, 1e3 * p->stroke_end_zone_m, p->rest_ramp_s,
         p->payload_mass_kg, p->payload_inertia_kgm2);
}

static void collect(void *p, const tsdc_server_info *i) {
  ctx *c = p;
  if ((c->bench && strcmp(i->bench_id, c->bench) != 0) || c->shown >= MAX_LISTED)
    return;
  c->listed[c->shown++] = *i;
}

enum { LIVE_MAX = 64 };

/* What --long adds: the bench's live requests. */
typedef struct bench_live {
  int n; /* may exceed LIVE_MAX */
  tsdc_live_request r[LIVE_MAX];
} bench_live;

/* One line per server; with `mode` (-2: not asked for) the state, robot and
 * live requests. */
static void show(const tsdc_server_info *i, int mode, const bench_live *live) {
  char when[32] = "?";
  time_t t = (time_t)i->started_s;
  struct tm tm;
  if (gmtime_r(&t, &tm))
    strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tm);
  char speed[32] = "none";
  if (i->limits.speed_max_mps > 0) snprintf(speed, sizeof speed, "%g", 1e3 * i->limits.speed_max_mps);
  printf("%s  host=%s pid=%u version=%s started=%s block=%u lead_s=%g queue_max=%u "
         "default_ramp_s=%g abort_ramp_s=%g max_rate_hz=%g stroke_mm=+-%g force_N=%g "
         "speed_mmps=%s\n",
         i->bench_id, i->host, (unsigned)i->pid, i->version, when, (unsigned)i->block_size,
         i->lead_time_s, (unsigned)i->queue_max, i->default_ramp_s, i->abort_ramp_s,
         i->max_rate_hz, 1e3 * i->limits.stroke_half_m, i->limits.force_peak_N, speed);
  if (mode == -2)
    return;
  const trishake_RobotDescription *r = &i->robot;
  printf("  state=%s base_mm=%g platform_mm=%g link_mm=%g slider_kg=%g link_kg=%g "
         "platform_kg=%g\n",
         mode >= 0 ? tsdc_bench_mode_word((trishake_BenchMode)mode) : "?",
         1e3 * r->base_side_m, 1e3 * r->platform_side_m, 1e3 * r->link_length_m,
         r->slider_mass_kg, r->link_mass_kg, r->platform_mass_kg);
  if (live->n == 0) printf("  requests: none\n");
  for (int k = 0; k < live->n && k < LIVE_MAX; k++) {
    const tsdc_live_request *q = &live->r[k];
    printf("  request %s %s %s %llu/%llu", q->request_id,
           q->mode == trishake_MODE_RUN ? "run" : "predict", tsdc_state_word(q->state),
           (unsigned long long)q->samples_done, (unsigned long long)q->samples_total);
    if (q->queue_position) printf(" queue=%u", (unsigned)q->queue_position);
    printf(" client=%s\n", q->client_name);
  }
  if (live->n > LIVE_MAX) printf("  ... and %d more requests\n", live->n - LIVE_MAX);
}

/* The same as show, as a JSON object (ddsjson.h: SI; null for no speed
 * limit). */
static json_t *show_json(const tsdc_server_info *i, int mode, const bench_live *live) {
  json_t *o = tsdc_server_json(i);
  if (!o || mode == -2) return o;
  json_t *reqs = json_array();
  for (int k = 0; reqs && k < live->n && k < LIVE_MAX; k++)
    json_array_append_new(reqs, tsdc_live_request_json(&live->r[k]));
  json_object_set_new(o, "state",
                      mode >= 0 ? json_string(tsdc_bench_mode_word((trishake_BenchMode)mode))
                                : json_null());
  json_object_set_new(o, "robot", tsdc_robot_json(&i->robot));
  json_object_set_new(o, "requests", reqs ? reqs : json_null());
  return o;
}

/* --request ID: one request's newest status. */
static int show_request(const tsc_dds_target *target, const char *request_id, double wait_s) {
  tsdc_session s;
  int st = tsc_dds_open(cmd, target, TSDC_USE_MONITOR, &s);
  if (st != TSC_EXIT_OK)
    return st;
  char err[1536];
  tsdc_request_state rs;
  tsdc_outcome oc = tsdc_request_status(&s, request_id, wait_s > 0 ? wait_s : 1.0, &rs, err,
                                        sizeof err);
  tsdc_session_close(&s);
  if (oc != TSDC_OK) {
    tsc_cli_error(cmd, "%s", err);
    return tsc_dds_exit(oc);
  }
  printf("%s %s %s %s %llu/%llu client=%s%s%s\n", target->bench, request_id,
         tsw_state_name(rs.state), tsw_reason_name(rs.reason),
         (unsigned long long)rs.samples_done, (unsigned long long)rs.samples_total,
         rs.client_name, rs.message[0] ? ": " : "", rs.message);
  if (tsc_tracking_print(stdout, "  ", &rs.tracking) != 0) return TSC_EXIT_ERROR;
  return fflush(stdout) == 0 ? TSC_EXIT_OK : TSC_EXIT_ERROR;
}

int tsc_cmd_status(int argc, char **argv) {
  static const struct option longopts[] = {
      TSC_DDS_LONG_OPTIONS,
      {"wait", required_argument, NULL, OPT_WAIT},
      {"long", no_argument, NULL, OPT_LONG},
      {"json", no_argument, NULL, OPT_JSON},
      {"request", required_argument, NULL, OPT_REQUEST},
      {"help", no_argument, NULL, 'h'},
      {NULL, 0, NULL, 0},
  };
  tsc_dds_target target;
  tsc_dds_target_init(&target);
  bool long_form = false, as_json = false;
  const char *request_id = NULL;
  double wait_s = 0;
  int c;
  while ((c = tsc_dds_getopt(&target, cmd, argc, argv, ":h", longopts)) != -1) {
    if (c == TSC_DDS_OPT_BAD)
      return TSC_EXIT_USAGE;
    if (c == 'h')
      return fputs(help, stdout) < 0 ? TSC_EXIT_ERROR : TSC_EXIT_OK;
    if (c == OPT_WAIT) {
      if (tsc_dds_parse_seconds(cmd, "--wait", optarg, 0, &wait_s) < 0)
        return TSC_EXIT_USAGE;
      continue;
    }
    if (c == OPT_LONG) {
      long_form = true;
      continue;
    }
    if (c == OPT_JSON) {
      as_json = true;
      continue;
    }
    if (c == OPT_REQUEST) {
      if (!optarg[0] || strlen(optarg) >= TSDC_ID_MAX) {
        tsc_cli_error(cmd, "--request: must be 1 to %d bytes", TSDC_ID_MAX - 1);
        return TSC_EXIT_USAGE;
      }
      request_id = optarg;
      continue;
    }
    return tsc_cli_bad_option(cmd, c, argv);
  }
  if (tsc_dds_no_operands(cmd, argc, argv) != TSC_EXIT_OK)
    return TSC_EXIT_USAGE;
  if (request_id && (long_form || as_json)) {
    tsc_cli_error(cmd, "--request goes with neither --long nor --json");
    return TSC_EXIT_USAGE;
  }
  if (request_id)
    return show_request(&target, request_id, wait_s);
  tsdc_session s;
  static tsdc_server_info listed[MAX_LISTED];
  int st = tsc_dds_open(cmd, &target,
                        TSDC_USE_INFO | TSDC_USE_TABLE | (long_form ? TSDC_USE_MONITOR : 0), &s);
  if (st != TSC_EXIT_OK)
    return st;
  ctx cx = {.bench = target.bench_given ? target.bench : NULL, .shown = 0, .listed = listed};
  if (wait_s > 0 && target.bench_given) {
    char err[1536];
    tsdc_server_info info;
    if (tsdc_wait_server(&s, wait_s, &info, err, sizeof err) == TSDC_OK)
      collect(&cx, &info);
  } else {
    tsdc_list_servers(&s, wait_s, wait_s > 0 ? 0 : 1.0, collect, &cx);
  }
  /* The tables' durable states came with discovery, while the servers were
   * awaited: no wait of their own. */
  static tsdc_table_info table_list[MAX_LISTED];
  tables tb = {.n = 0, .t = table_list};
  tsdc_list_tables(&s, cx.bench, 0, collect_table, &tb);
  static const char *ids[MAX_LISTED];
  static int modes[MAX_LISTED];
  for (int i = 0; i < cx.shown; i++)
    ids[i] = listed[i].bench_id;
  if (long_form)
    tsdc_bench_modes(&s, 0.5, cx.shown, ids, modes);
  /* Live requests: the durable statuses of each bench, one session each
   * (a session reads the statuses of its own bench). */
  static bench_live live[MAX_LISTED];
  for (int i = 0; long_form && i < cx.shown; i++) {
    tsc_dds_target t = target;
    t.bench = listed[i].bench_id;
    tsdc_session bs;
    live[i].n = 0;
    if (tsc_dds_open(cmd, &t, TSDC_USE_MONITOR, &bs) == TSC_EXIT_OK) {
      live[i].n = tsdc_live_requests(&bs, 0.3, live[i].r, LIVE_MAX);
      tsdc_session_close(&bs);
    }
  }
  json_t *all = as_json ? json_array() : NULL;
  for (int i = 0; i < cx.shown; i++) {
    if (as_json) {
      json_t *o = show_json(&listed[i], long_form ? modes[i] : -2, &live[i]);
      const tsdc_table_info *t = table_of(&tb, listed[i].bench_id);
      if (o && t) json_object_set_new(o, "table", tsdc_table_json(t));
      json_array_append_new(all, o);
    } else {
      show(&listed[i], long_form ? modes[i] : -2, &live[i]);
    }
  }
  for (int k = 0; !as_json && k < tb.n; k++) show_table(&tb.t[k], long_form);
  if (as_json && cx.shown > 0) {
    if (json_dumpf(all, stdout, JSON_INDENT(2) | JSON_REAL_PRECISION(17)) != 0 ||
        fputc('\n', stdout) == EOF) {
      json_decref(all);
      tsdc_session_close(&s);
      return TSC_EXIT_ERROR;
    }
  }
  json_decref(all);
  char hint[768] = "";
  if (cx.shown == 0) tsdc_discovery_hint(&s, hint, sizeof hint);
  tsdc_session_close(&s);
  if (cx.shown == 0) {
    tsc_cli_error(cmd, "no trishake server%s%s %s", cx.bench ? " for bench " : "",
                  cx.bench ? cx.bench : "", hint);
    return TSC_EXIT_TIMEOUT;
  }
  return fflush(stdout) == 0 ? TSC_EXIT_OK : TSC_EXIT_ERROR;
}
