/* trishake-web: every bench of the lab in a browser. One more read-only
 * participant on the domain (a hundred pages cost the daemons nothing),
 * following every bench's ServerInfo, BenchState, statuses and table, and
 * serving a page, its JSON and a live event stream over HTTP; with
 * --allow-abort, an abort thread (abort.h) writes the page's aborts. */
#define _GNU_SOURCE /* readlink, sigaction */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "abort.h"
#include "http.h"
#include "lab.h"
#include "trishake/ddsclient.h"

#ifndef TRISHAKE_VERSION
#define TRISHAKE_VERSION "0"
#endif

static const char help[] =
    "usage: trishake-web [--domain N] [--listen ADDR:PORT] [--history N] [--secure DIR]\n"
    "                    [--assets DIR] [--allow-abort] [--allow-host NAME]...\n"
    "\n"
    "Follows every trishake bench on the DDS domain, read-only (it never writes to\n"
    "the domain unless --allow-abort), and serves a page for the lab: a card per bench with its robot and\n"
    "limits, its mode, the running request and its progress, the queue and the\n"
    "table's state; live plots of rho commanded and measured against the stroke,\n"
    "tau against the peak force, the pose and the tracking error; the request\n"
    "history with states, reasons and summaries; a mark on a bench whose server\n"
    "or table has gone silent. Open http://ADDR:PORT/ in a browser.\n"
    "\n"
    "  GET /api/benches         every bench (JSON: what trishake status --json --long\n"
    "                           says of it, its table, its latest state, SI units)\n"
    "  GET /api/requests?bench=ID  the requests of bench ID seen, newest first\n"
    "  GET /api/stream          Server-Sent Events: bench, state (at most 50 Hz a\n"
    "                           bench), request, tick (every 0.5 s), resync\n"
    "  GET /api/config          {\"abort_enabled\": true or false}\n"
    "  POST /api/abort          {\"bench\": ID, \"request_id\": ID} with Content-Type\n"
    "                           application/json (and an Origin, if any, of this\n"
    "                           gateway): 200 aborted, 409 refused (not live), 504\n"
    "                           no answer in time, 403 read-only or another site,\n"
    "                           404 unknown bench or request, 400 bad JSON, 413\n"
    "                           over 4096 bytes\n"
    "\n"
    "  --domain N        DDS domain (default 0)\n"
    "  --listen ADDR:PORT  where to serve (default 127.0.0.1:8080; [V6]:PORT for\n"
    "                    IPv6; port 0: any free one, printed). Another address than\n"
    "                    loopback shows the lab to that network: your choice\n"
    "  --history N       requests kept per bench (default 200, 1 to 100000)\n"
    "  --secure DIR      join with the DDS Security identity in DIR (README.md,\n"
    "                    \"Security\")\n"
    "  --assets DIR      the page's files (default: share/trishake/web beside bin/)\n"
    "  --allow-host NAME  a host name the page may be opened under (repeat for more;\n"
    "                    up to 16): requests under any other name get 403, lest a\n"
    "                    site re-point its own name at this address (DNS\n"
    "                    rebinding). IP addresses and localhost always work\n"
    "  --allow-abort     the page gets an abort button (with a confirmation) on\n"
    "                    running and queued requests: anyone who reaches the page\n"
    "                    may abort. With --secure the identity must be allowed to\n"
    "                    publish trishake_Control in each bench's partition (an\n"
    "                    operator's): checked at start on the benches seen then\n"
    "                    (exit 1 if refused), on the others at their first abort\n"
    "  -h, --help        this help\n"
    "  --version         the version\n"
    "\n"
    "It prints \"trishake-web: serving http://ADDR:PORT/\" once it listens, and runs until\n"
    "SIGINT or SIGTERM. Exit status: 0 stopped by a signal, 1 a failure (DDS, the\n"
    "address, --allow-abort refused by the permissions), 2 bad usage.\n";

static volatile sig_atomic_t stop_flag = 0;
static void on_signal(int sig) {
  (void)sig;
  stop_flag = 1;
}

/* --listen: "A.B.C.D:PORT" or "[V6]:PORT" (the address stays numeric). */
static int parse_listen(const char *arg, char *host, size_t size, uint16_t *port) {
  const char *colon;
  if (arg[0] == '[') {
    const char *close = strchr(arg, ']');
    if (!close || close[1] != ':') return -1;
    if ((size_t)(close - arg - 1) >= size) return -1;
    memcpy(host, arg + 1, (size_t)(close - arg - 1));
    host[close - arg - 1] = '\0';
    colon = close + 1;
  } else {
    colon = strrchr(arg, ':');
    if (!colon || colon == arg || (size_t)(colon - arg) >= size) return -1;
    memcpy(host, arg, (size_t)(colon - arg));
    host[colon - arg] = '\0';
  }
  char *end;
  errno = 0;
  const long p = strtol(colon + 1, &end, 10);
  if (errno || end == colon + 1 || *end || p < 0 || p > 65535) return -1;
  *port = (uint16_t)p;
  return 0;
}

static int parse_uint(const char *arg, unsigned long lo, unsigned long hi, unsigned long *out) {
  char *end;
  errno = 0;
  const unsigned long v = strtoul(arg, &end, 10);
  if (errno || end == arg || *end || arg[0] == '-' || v < lo || v > hi) return -1;
  *out = v;
  return 0;
}

/* share/trishake/web beside the directory of this program (build/bin or
 * PREFIX/bin alike). */
static void default_assets(char *buf, size_t size) {
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) {
    snprintf(buf, size, "share/trishake/web");
    return;
  }
  exe[n] = '\0';
  char *slash = strrchr(exe, '/');
  if (slash) *slash = '\0';
  snprintf(buf, size, "%s/../share/trishake/web", exe);
}

/* The DDS side: the monitor's callbacks into the lab. */
static void on_info(void *ctx, const tsdc_server_info *info, int64_t wall_ns) {
  tsweb_lab_info(ctx, info, wall_ns);
}
static void on_state(void *ctx, const trishake_BenchState *st, int64_t wall_ns) {
  tsweb_lab_state(ctx, st, wall_ns);
}
static void on_status(void *ctx, const trishake_RequestStatus *st, int64_t wall_ns) {
  tsweb_lab_status(ctx, st, wall_ns);
}
static void on_table(void *ctx, const trishake_TableState *t, int64_t wall_ns) {
  tsdc_table_info info;
  tsdc_table_info_from_wire(t, &info);
  tsweb_lab_table(ctx, &info, wall_ns);
}

/* The benches seen at start, for their control sessions to be tried. The
 * lab gets their ServerInfo here: the listing has read it, the monitor
 * delivers only what was not read yet. */
typedef struct seen {
  tsweb_lab *lab;
  char ids[TSWEB_BENCHES_MAX][TSDC_ID_MAX];
  int n;
} seen;
static void on_server(void *ctx, const tsdc_server_info *info) {
  seen *b = ctx;
  tsweb_lab_info(b->lab, info, 0);
  if (b->n < TSWEB_BENCHES_MAX) snprintf(b->ids[b->n++], TSDC_ID_MAX, "%s", info->bench_id);
}

/* The abort thread. Under --secure, the identity's right to abort is tried
 * at once on each bench already on the domain (the permissions are per
 * bench partition): a gateway that would refuse every click says so now. */
static tsweb_aborter *start_aborter(tsdc_session *s, tsweb_lab *lab, uint32_t domain,
                                    const char *secure, char *err, size_t err_size) {
  tsweb_aborter *ab = tsweb_aborter_start(domain, secure, err, err_size);
  if (!ab || !secure) return ab;
  seen *b = calloc(1, sizeof *b);
  if (!b) {
    snprintf(err, err_size, "out of memory");
    tsweb_aborter_stop(ab);
    return NULL;
  }
  b->lab = lab;
  (void)tsdc_list_servers(s, 2.0, 0.5, on_server, b);
  if (b->n == 0)
    fprintf(stderr, "trishake-web: --allow-abort: no bench seen yet: the permission to abort is "
                    "tried at each bench's first abort\n");
  for (int i = 0; i < b->n; i++) {
    tsweb_abort_answer ans;
    const tsweb_abort_outcome oc = tsweb_aborter_prepare(ab, b->ids[i], TSWEB_ABORT_TIMEOUT_S, &ans);
    if (oc == TSWEB_ABORT_DENIED || oc == TSWEB_ABORT_ERROR) {
      snprintf(err, err_size, "%s", ans.err);
      free(b);
      tsweb_aborter_stop(ab);
      return NULL;
    }
  }
  free(b);
  return ab;
}

int main(int argc, char **argv) {
  enum {
    OPT_DOMAIN = 256,
    OPT_LISTEN,
    OPT_HISTORY,
    OPT_SECURE,
    OPT_ASSETS,
    OPT_ALLOW_ABORT,
    OPT_ALLOW_HOST,
    OPT_VERSION
  };
  static const struct option longopts[] = {
      {"domain", required_argument, NULL, OPT_DOMAIN},
      {"listen", required_argument, NULL, OPT_LISTEN},
      {"history", required_argument, NULL, OPT_HISTORY},
      {"secure", required_argument, NULL, OPT_SECURE},
      {"assets", required_argument, NULL, OPT_ASSETS},
      {"allow-abort", no_argument, NULL, OPT_ALLOW_ABORT},
      {"allow-host", required_argument, NULL, OPT_ALLOW_HOST},
      {"version", no_argument, NULL, OPT_VERSION},
      {"help", no_argument, NULL, 'h'},
      {NULL, 0, NULL, 0},
  };
  unsigned long domain = 0, history = 200;
  char host[256] = "127.0.0.1", assets[PATH_MAX + 32] = "";
  uint16_t port = 8080;
  const char *secure = NULL;
  bool allow_abort = false;
  enum { ALLOW_HOSTS_MAX = 16 };
  const char *allow_hosts[ALLOW_HOSTS_MAX];
  size_t n_allow_hosts = 0;
  opterr = 0;
  int c;
  while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
    switch (c) {
    case 'h':
      return fputs(help, stdout) < 0 ? 1 : 0;
    case OPT_VERSION:
      printf("trishake-web %s\n", TRISHAKE_VERSION);
      return 0;
    case OPT_DOMAIN:
      if (parse_uint(optarg, 0, 232, &domain) < 0) {
        fprintf(stderr, "trishake-web: --domain: %s: not a domain id (0 to 232)\n", optarg);
        return 2;
      }
      break;
    case OPT_LISTEN:
      if (parse_listen(optarg, host, sizeof host, &port) < 0) {
        fprintf(stderr, "trishake-web: --listen: %s: not ADDR:PORT (127.0.0.1:8080, [::1]:8080)\n",
                optarg);
        return 2;
      }
      break;
    case OPT_HISTORY:
      if (parse_uint(optarg, 1, 100000, &history) < 0) {
        fprintf(stderr, "trishake-web: --history: %s: not a count from 1 to 100000\n", optarg);
        return 2;
      }
      break;
    case OPT_SECURE:
      if (!optarg[0]) {
        fprintf(stderr, "trishake-web: --secure: needs a credentials directory\n");
        return 2;
      }
      secure = optarg;
      break;
    case OPT_ASSETS:
      snprintf(assets, sizeof assets, "%s", optarg);
      break;
    case OPT_ALLOW_ABORT:
      allow_abort = true;
      break;
    case OPT_ALLOW_HOST:
      if (!optarg[0] || strpbrk(optarg, ":/@[] ") || n_allow_hosts == ALLOW_HOSTS_MAX) {
        fprintf(stderr, "trishake-web: --allow-host: %s: %s\n", optarg,
                n_allow_hosts == ALLOW_HOSTS_MAX ? "at most 16 names"
                                                 : "needs a host name alone (no port, no URL)");
        return 2;
      }
      allow_hosts[n_allow_hosts++] = optarg;
      break;
    case ':':
      fprintf(stderr, "trishake-web: %s needs a value (--help)\n", argv[optind - 1]);
      return 2;
    default:
      fprintf(stderr, "trishake-web: unknown option %s (--help)\n", argv[optind - 1]);
      return 2;
    }
  }
  if (optind < argc) {
    fprintf(stderr, "trishake-web: unexpected argument \"%s\" (--help)\n", argv[optind]);
    return 2;
  }
  if (!assets[0]) default_assets(assets, sizeof assets);

  struct sigaction sa = {.sa_handler = on_signal};
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  signal(SIGPIPE, SIG_IGN);

  tsweb_lab *lab = tsweb_lab_new((unsigned)history);
  if (!lab) {
    fprintf(stderr, "trishake-web: out of memory\n");
    return 1;
  }
  char err[1536];
  tsdc_session s;
  if (tsdc_session_open(&s, (uint32_t)domain, TSDC_ANY_BENCH, "web",
                        TSDC_USE_MONITOR | TSDC_USE_INFO, secure, err, sizeof err) < 0) {
    fprintf(stderr, "trishake-web: %s\n", err);
    tsweb_lab_free(lab);
    return 1;
  }
  tsweb_aborter *ab = NULL;
  if (allow_abort && !(ab = start_aborter(&s, lab, (uint32_t)domain, secure, err, sizeof err))) {
    fprintf(stderr, "trishake-web: --allow-abort: %s\n", err);
    tsdc_session_close(&s);
    tsweb_lab_free(lab);
    return 1;
  }
  tsweb_http *h = tsweb_http_start(host, port, assets, allow_hosts, n_allow_hosts, lab, ab,
                                   err, sizeof err);
  if (!h) {
    fprintf(stderr, "trishake-web: %s\n", err);
    tsweb_aborter_stop(ab);
    tsdc_session_close(&s);
    tsweb_lab_free(lab);
    return 1;
  }
  const bool v6 = strchr(host, ':') != NULL;
  fprintf(stderr, "trishake-web: serving http://%s%s%s:%u/ (domain %lu%s)\n", v6 ? "[" : "",
          host, v6 ? "]" : "", (unsigned)tsweb_http_port(h), domain,
          ab ? ", aborts allowed" : ", read-only");
  const tsdc_monitor_callbacks cb = {.state = on_state, .status = on_status, .info = on_info,
                                     .table = on_table, .ctx = lab};
  const tsdc_outcome oc = tsdc_monitor(&s, 0, &stop_flag, &cb, err, sizeof err);
  if (oc != TSDC_OK) fprintf(stderr, "trishake-web: %s\n", err);
  tsweb_lab_close(lab); /* the streams end, */
  tsweb_http_stop(h);   /* then their threads, */
  tsweb_aborter_stop(ab);
  tsdc_session_close(&s);
  tsweb_lab_free(lab);
  return oc == TSDC_OK ? 0 : 1;
}
