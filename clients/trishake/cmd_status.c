/* trishake status: the daemons on a domain, from their ServerInfo. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "dds_cli.h"

static const char *const cmd = "status";

enum { OPT_WAIT = TSC_DDS_OPT_FIRST_FREE };

static const char help[] =
    "usage: trishake status [--domain N] [--bench ID] [--wait S]\n"
    "\n"
    "Lists the trishake daemons on the domain: bench, host, pid, version, start time,\n"
    "block size, lead time, queue length and limits (mm, N at this edge). Without\n"
    "--wait it listens for one second. With --wait S it exits 0 as soon as a server\n"
    "(of --bench, if given) is there, 7 if none appears within S seconds (scripts\n"
    "use this to wait for a daemon to be ready).\n"
    "\n" TSC_DDS_HELP "  --wait S          wait up to S seconds for a server\n"
    "  -h, --help        this help\n"
    "\n"
    "Exit status: 0 at least one server listed, 2 bad input, 7 none found.\n";

typedef struct ctx {
  const char *bench; /* NULL: any */
  int shown;
} ctx;

static void show(void *p, const tsdc_server_info *i) {
  ctx *c = p;
  if (c->bench && strcmp(i->bench_id, c->bench) != 0)
    return;
  char when[32] = "?";
  time_t t = (time_t)i->started_s;
  struct tm tm;
  if (gmtime_r(&t, &tm))
    strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tm);
  printf("%s  host=%s pid=%u version=%s started=%s block=%u lead_s=%g queue_max=%u "
         "default_ramp_s=%g abort_ramp_s=%g max_rate_hz=%g stroke_mm=+-%g force_N=%g "
         "speed_mmps=%g\n",
         i->bench_id, i->host, (unsigned)i->pid, i->version, when, (unsigned)i->block_size,
         i->lead_time_s, (unsigned)i->queue_max, i->default_ramp_s, i->abort_ramp_s,
         i->max_rate_hz, 1e3 * i->limits.stroke_half_m, i->limits.force_peak_N,
         1e3 * i->limits.speed_max_mps);
  c->shown++;
}

int tsc_cmd_status(int argc, char **argv) {
  static const struct option longopts[] = {
      TSC_DDS_LONG_OPTIONS,
      {"wait", required_argument, NULL, OPT_WAIT},
      {"help", no_argument, NULL, 'h'},
      {NULL, 0, NULL, 0},
  };
  tsc_dds_target target;
  tsc_dds_target_init(&target);
  bool bench_given = false;
  double wait_s = 0;
  opterr = 0;
  int c;
  while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
    int t = tsc_dds_target_opt(&target, cmd, c, optarg);
    if (t < 0)
      return TSC_EXIT_USAGE;
    if (t > 0) {
      bench_given = bench_given || c == TSC_DDS_OPT_BENCH;
      continue;
    }
    if (c == 'h')
      return fputs(help, stdout) < 0 ? TSC_EXIT_ERROR : TSC_EXIT_OK;
    if (c == OPT_WAIT) {
      if (tsc_dds_parse_seconds(cmd, "--wait", optarg, 0, &wait_s) < 0)
        return TSC_EXIT_USAGE;
      continue;
    }
    return tsc_cli_bad_option(cmd, c, argv);
  }
  if (tsc_dds_no_operands(cmd, argc, argv) != TSC_EXIT_OK)
    return TSC_EXIT_USAGE;
  tsdc_session s;
  int st = tsc_dds_open(cmd, &target, TSDC_USE_INFO, &s);
  if (st != TSC_EXIT_OK)
    return st;
  ctx cx = {.bench = bench_given ? target.bench : NULL, .shown = 0};
  if (wait_s > 0 && bench_given) {
    char err[256];
    tsdc_server_info info;
    if (tsdc_wait_server(&s, wait_s, &info, err, sizeof err) == TSDC_OK)
      show(&cx, &info);
  } else {
    tsdc_list_servers(&s, wait_s, wait_s > 0 ? 0 : 1.0, show, &cx);
  }
  tsdc_session_close(&s);
  if (cx.shown == 0) {
    tsc_cli_error(cmd, "no trishake server%s%s on domain %u", cx.bench ? " for bench " : "",
                  cx.bench ? cx.bench : "", (unsigned)target.domain);
    return TSC_EXIT_TIMEOUT;
  }
  return fflush(stdout) == 0 ? TSC_EXIT_OK : TSC_EXIT_ERROR;
}
