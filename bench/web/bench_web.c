/*
 * bench-web: figures for trishake-web, one "name: VALUE UNIT" line each,
 * beside their baselines from the same run. Starts its own daemon (open
 * loop, --table none, as bench-server's pacing) and gateway on a domain of
 * its own over loopback, in whatever network namespace it runs in, and
 * stops every process it started. A program that prints figures, not a
 * timed test.
 *
 *   bench-web [--duration S] [--clients N] [--repeat N] [--benches N]
 *             [--domain D] [--node-modules DIR] [--no-page] [--realtime]
 */
#include <errno.h>
#include <pthread.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sse.h"
#include "trishake/bench_proc.h"
#include "trishake/client.h"
#include "trishake/ddsclient.h"

static const char usage[] =
    "usage: bench-web [--duration S] [--clients N] [--repeat N] [--benches N]\n"
    "                 [--domain D] [--node-modules DIR] [--no-page] [--realtime]\n"
    "\n"
    "Starts trishaked (--table none) and trishake-web on domain D (default 215 to\n"
    "219 by pid) over loopback, then, REPEAT times, a 10 kHz paper-1 run of S s\n"
    "without stream clients and one with N clients on /api/stream, and a last run\n"
    "with the page in headless chromium, which then shows N benches (N - 1 more\n"
    "idle daemons, each with its 50 Hz state). Prints:\n"
    "  state_to_page_ms_p50/_p99   a BenchState written -> its state event read on\n"
    "                              the stream (the state's own time), beside\n"
    "                              state_to_monitor_ms_* of a plain DDS reader\n"
    "  gateway_cpu_pct_per_client  the gateway's CPU with N clients / N, beside\n"
    "                              gateway_cpu_pct_no_clients\n"
    "  pacing_error_us_p99_10khz   the daemon's, with and without the clients (each\n"
    "                              run's, and all their blocks pooled, with the\n"
    "                              parts of a block's lateness and the blocks whose\n"
    "                              writes took over 2 ms)\n"
    "  page_fps                    the page's plot redraws a second during a run,\n"
    "                              with N benches on the page\n"
    "\n"
    "  --duration S       each run's length (default 30)\n"
    "  --clients N        stream clients (default 50, 1 to 400)\n"
    "  --repeat N         pairs of runs without and with clients (default 2)\n"
    "  --benches N        benches on the page for page_fps (default 4, 1 to 8)\n"
    "  --domain D         DDS domain (0 to 232)\n"
    "  --node-modules DIR playwright-core's node_modules (default the source tree's)\n"
    "  --no-page          no page_fps\n"
    "  --realtime         the daemon with --realtime on (its run thread at SCHED_FIFO)\n"
    "Exit status: 0 measured, 1 a failure to measure (said why), 2 bad usage.\n";

typedef struct opts {
  double duration_s;
  int clients, repeat, benches;
  unsigned domain;
  const char *node_modules;
  int page, realtime;
} opts;

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double percentile(double *v, size_t n, double q) {
  if (n == 0) return NAN;
  qsort(v, n, sizeof *v, cmp_double);
  return v[(size_t)((double)(n - 1) * q)];
}

static void sleep_s(double s) { dds_sleepfor((dds_duration_t)(s * 1e9)); }

/* Whether a line of the file at path starts with prefix. */
static int log_has(const char *path, const char *prefix) {
  FILE *f = fopen(path, "r");
  char line[512];
  int found = 0;
  while (f && !found && fgets(line, sizeof line, f)) found = !strncmp(line, prefix, strlen(prefix));
  if (f) fclose(f);
  return found;
}

static int parse_opts(int argc, char **argv, opts *o) {
  *o = (opts){.duration_s = 30, .clients = 50, .repeat = 2, .benches = 4,
              .domain = 215 + (unsigned)(getpid() % 5), .node_modules = TSB_NODE_MODULES,
              .page = 1};
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    char *end = NULL;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      fputs(usage, stdout);
      exit(0);
    } else if (!strcmp(a, "--no-page")) {
      o->page = 0;
      continue;
    } else if (!strcmp(a, "--realtime")) {
      o->realtime = 1;
      continue;
    } else if (!v) {
      fprintf(stderr, "bench-web: %s needs a value (--help)\n", a);
      return -1;
    }
    i++;
    errno = 0;
    if (!strcmp(a, "--duration")) {
      o->duration_s = strtod(v, &end);
      if (errno || *end || end == v || !(o->duration_s >= 2 && o->duration_s <= 600))
        return fprintf(stderr, "bench-web: --duration: %s: not seconds from 2 to 600\n", v), -1;
    } else if (!strcmp(a, "--clients") || !strcmp(a, "--repeat") || !strcmp(a, "--domain") ||
               !strcmp(a, "--benches")) {
      const long n = strtol(v, &end, 10);
      const long lo = strcmp(a, "--domain") ? 1 : 0,
                 hi = !strcmp(a, "--clients")   ? 400
                      : !strcmp(a, "--repeat")  ? 20
                      : !strcmp(a, "--benches") ? 8
                                                : 232;
      if (errno || *end || end == v || n < lo || n > hi)
        return fprintf(stderr, "bench-web: %s: %s: not a number from %ld to %ld\n", a, v, lo, hi),
               -1;
      if (a[2] == 'c') o->clients = (int)n;
      else if (a[2] == 'r') o->repeat = (int)n;
      else if (a[2] == 'b') o->benches = (int)n;
      else o->domain = (unsigned)n;
    } else if (!strcmp(a, "--node-modules")) {
      o->node_modules = v;
    } else {
      fprintf(stderr, "bench-web: unknown option %s (--help)\n", a);
      return -1;
    }
  }
  return 0;
}

/* utime + stime of pid, s; NAN if it cannot be read. */
static double cpu_s(pid_t pid) {
  char path[64], buf[2048];
  snprintf(path, sizeof path, "/proc/%ld/stat", (long)pid);
  FILE *f = fopen(path, "r");
  size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
  if (f) fclose(f);
  buf[n] = '\0';
  const char *p = strrchr(buf, ')'); /* the name may hold spaces */
  unsigned long long ut, st;
  if (!p || sscanf(p + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %llu %llu", &ut, &st) != 2)
    return NAN;
  return (double)(ut + st) / (double)sysconf(_SC_CLK_TCK);
}

/* The figures of the daemon's "pacing ID: ..." line (its log), waiting up
 * to 2 s for it. Returns 0, -1 if it never came. */
static int pacing_of(const char *log_path, const char *id, double *p99) {
  char key[160];
  snprintf(key, sizeof key, "pacing %s:", id);
  for (int k = 0; k < 40; k++) {
    FILE *f = fopen(log_path, "r");
    char line[1024];
    int found = -1;
    while (f && fgets(line, sizeof line, f)) {
      const char *at = strstr(line, key), *q = at ? strstr(at, "p99=") : NULL;
      if (q && sscanf(q, "p99=%lf", p99) == 1) found = 0;
    }
    if (f) fclose(f);
    if (found == 0) return 0;
    sleep_s(0.05);
  }
  return -1;
}

/* The gateway's URL from its "serving http://..." line, within 10 s. */
static int web_url(const char *log_path, pid_t pid, char *url, size_t size) {
  for (int k = 0; k < 200; k++) {
    FILE *f = fopen(log_path, "r");
    char line[512];
    int found = -1;
    while (f && found && fgets(line, sizeof line, f)) {
      char host[300];
      if (sscanf(line, "trishake-web: serving http://%299s", host) == 1) {
        snprintf(url, size, "http://%s", host);
        found = 0;
      }
    }
    if (f) fclose(f);
    if (found == 0) return 0;
    if (kill(pid, 0) != 0) break;
    sleep_s(0.05);
  }
  return -1;
}

/* The plain DDS reader: the baseline of the stream's delay. */
typedef struct monitor {
  tsdc_session s;
  volatile sig_atomic_t stop;
  volatile int record;
  double *delays;
  size_t n, cap;
  pthread_mutex_t lock;
} monitor;

static void on_state(void *ctx, const trishake_BenchState *st, int64_t wall_ns) {
  monitor *m = ctx;
  (void)st;
  const double ms = 1e3 * tsb_wall_s() - 1e-6 * (double)wall_ns;
  pthread_mutex_lock(&m->lock);
  if (m->record && m->n == m->cap) {
    const size_t cap = m->cap ? 2 * m->cap : 4096;
    double *v = realloc(m->delays, cap * sizeof *v);
    if (v) m->delays = v, m->cap = cap;
  }
  if (m->record && m->n < m->cap) m->delays[m->n++] = ms;
  pthread_mutex_unlock(&m->lock);
}

static void *monitor_run(void *arg) {
  monitor *m = arg;
  char err[256];
  const tsdc_monitor_callbacks cb = {.state = on_state, .ctx = m};
  if (tsdc_monitor(&m->s, 0, &m->stop, &cb, err, sizeof err) != TSDC_OK)
    fprintf(stderr, "bench-web: the DDS monitor: %s\n", err);
  return NULL;
}

static void monitor_record(monitor *m, int on) {
  pthread_mutex_lock(&m->lock);
  m->record = on;
  pthread_mutex_unlock(&m->lock);
}

/* Every block of the runs of one side (with or without clients), from the
 * daemon's debug lines: its lateness as the pacing line counts it, and the
 * parts of it (the wake-up, the model, the two writes). */
enum { B_LATE, B_WOKE, B_COMPUTED, B_WRITTEN, B_N };
typedef struct blocks {
  double *v[B_N]; /* us, indexed by B_* */
  size_t n, cap;
} blocks;

typedef struct bench {
  opts o;
  char dir[64], daemon_log[128], web_log[128], url[400], bindir[PATH_MAX];
  pid_t daemon, web;
  tsdc_session submit;
  monitor mon;
  double *page_delays;
  size_t n_page_delays;
  double cpu_with[20], cpu_without[20], pacing_with[20], pacing_without[20];
  blocks with, without;
} bench;

static int blocks_add(blocks *s, double woke, double computed, double written) {
  if (s->n == s->cap) {
    const size_t cap = s->cap ? 2 * s->cap : 4096;
    for (int i = 0; i < B_N; i++) {
      double *v = realloc(s->v[i], cap * sizeof *v);
      if (!v) return -1;
      s->v[i] = v;
    }
    s->cap = cap;
  }
  const double late = woke + computed + written;
  s->v[B_LATE][s->n] = late > 0 ? late : 0; /* as tsd_pacing_add: early is on time */
  s->v[B_WOKE][s->n] = woke;
  s->v[B_COMPUTED][s->n] = computed;
  s->v[B_WRITTEN][s->n++] = written;
  return 0;
}

/* The blocks of run `id` from the daemon's log (it runs at debug: one line
 * a block). Returns how many, -1 on failure. */
static long blocks_of(const char *log_path, const char *id, blocks *s) {
  char key[160];
  snprintf(key, sizeof key, " %s block ", id);
  FILE *f = fopen(log_path, "r");
  if (!f) return -1;
  char line[1024];
  long n = 0;
  while (fgets(line, sizeof line, f)) {
    const char *at = strstr(line, key), *w = at ? strstr(at, ": woke ") : NULL;
    double a, c, x;
    if (w && sscanf(w, ": woke %lf us, computed %lf us, written %lf us", &a, &c, &x) == 3) {
      if (blocks_add(s, a, c, x) < 0) n = -1;
      if (n >= 0) n++;
    }
  }
  fclose(f);
  return n;
}

static void blocks_free(blocks *s) {
  for (int i = 0; i < B_N; i++) free(s->v[i]);
}

/* One 10 kHz paper-1 run of the bench's duration, id `id`; its pacing p99
 * and the gateway's CPU over it (% of one core). Returns 0, -1 on failure. */
static int paced_run(bench *b, const char *id, double *pacing_p99, double *cpu_pct,
                     blocks *pool) {
  char err[512];
  tsc_profile_args pa;
  tsc_profile_view v;
  tsc_profile_args_init(&pa);
  pa.duration_s = b->o.duration_s;
  pa.ramp_s = 0.2;
  if (tsc_profile_add_named(&pa, "paper-1", err, sizeof err) != TSC_EXIT_OK ||
      tsc_profile_args_view(&pa, &v, err, sizeof err) != TSC_EXIT_OK) {
    fprintf(stderr, "bench-web: paper-1: %s\n", err);
    tsc_profile_args_free(&pa);
    return -1;
  }
  tsdc_submit_opts so = {.mode = trishake_MODE_RUN, .profile = &v.profile, .rate_hz = 10000,
                         .timeout_s = 60 + b->o.duration_s, .request_id = id};
  tsdc_submit_result res = {0};
  err[0] = '\0'; /* a failed outcome need not say more than its message */
  const double c0 = cpu_s(b->web), t0 = tsb_mono_s();
  const tsdc_outcome oc = tsdc_submit(&b->submit, &so, &(tsdc_callbacks){0}, &res, err, sizeof err);
  const double c1 = cpu_s(b->web), t1 = tsb_mono_s();
  tsc_profile_args_free(&pa);
  if (oc != TSDC_OK) {
    fprintf(stderr, "bench-web: the run %s: %s %s\n", id, err, res.message);
    return -1;
  }
  *cpu_pct = 100.0 * (c1 - c0) / (t1 - t0);
  if (pacing_of(b->daemon_log, id, pacing_p99) < 0) {
    fprintf(stderr, "bench-web: no pacing line for %s in %s\n", id, b->daemon_log);
    return -1;
  }
  if (pool && blocks_of(b->daemon_log, id, pool) <= 0) {
    fprintf(stderr, "bench-web: no block lines for %s in %s\n", id, b->daemon_log);
    return -1;
  }
  return 0;
}

/* The same run with the bench's N stream clients on the gateway, their
 * delays and the DDS reader's kept. */
static int run_with_clients(bench *b, const char *id, double *pacing_p99, double *cpu_pct) {
  char err[256];
  tsb_sse_pool *p = tsb_sse_start(b->url, b->o.clients, err, sizeof err);
  if (!p) return fprintf(stderr, "bench-web: %s\n", err), -1;
  const double by = tsb_mono_s() + 10;
  while (tsb_sse_ready(p) < b->o.clients && tsb_mono_s() < by) sleep_s(0.05);
  int rc = -1;
  if (tsb_sse_ready(p) < b->o.clients) {
    fprintf(stderr, "bench-web: %d of %d stream clients had a state within 10 s\n",
            tsb_sse_ready(p), b->o.clients);
  } else {
    tsb_sse_record(p, true);
    monitor_record(&b->mon, 1);
    rc = paced_run(b, id, pacing_p99, cpu_pct, &b->with);
    monitor_record(&b->mon, 0);
    tsb_sse_record(p, false);
    if (tsb_sse_take_delays(p, &b->page_delays, &b->n_page_delays) != 0) rc = -1;
  }
  tsb_sse_stop(p);
  for (int i = 0; i < b->o.clients; i++) {
    const tsb_sse_stats *st = tsb_sse_stats_of(p, i);
    if (st->stopped && st->http_code == 200 && !st->malformed) continue;
    fprintf(stderr, "bench-web: stream client %d ended on its own: http %ld, %s%s\n", i,
            st->http_code, st->error, st->malformed ? " (a malformed state)" : "");
    rc = -1;
  }
  tsb_sse_free(p);
  return rc;
}

/* node in PATH into buf; -1 if none. */
static int find_node(char *buf, size_t size) {
  const char *path = getenv("PATH");
  while (path && *path) {
    const char *colon = strchr(path, ':');
    const size_t len = colon ? (size_t)(colon - path) : strlen(path);
    snprintf(buf, size, "%.*s/node", (int)len, path);
    if (access(buf, X_OK) == 0) return 0;
    path = colon ? colon + 1 : NULL;
  }
  return -1;
}

/* page_fps: bench/web/web_fps.cjs in headless chromium during a run. */
static int page_figures(bench *b) {
  char node[PATH_MAX], mods[PATH_MAX + 32];
  snprintf(mods, sizeof mods, "%s/playwright-core", b->o.node_modules);
  const char *why = find_node(node, sizeof node) < 0                 ? "no node in PATH"
                    : access("/usr/bin/chromium", X_OK) != 0         ? "no /usr/bin/chromium"
                    : access(mods, R_OK) != 0                        ? "no playwright-core in --node-modules"
                    : access(TSB_WEB_FPS_JS, R_OK) != 0              ? "no " TSB_WEB_FPS_JS
                                                                     : NULL;
  if (why) {
    printf("page_fps: skipped (%s)\n", why);
    return 0;
  }
  char log[160], secs[32], nb[16];
  snprintf(log, sizeof log, "%s/page.log", b->dir);
  snprintf(secs, sizeof secs, "%g", b->o.duration_s);
  snprintf(nb, sizeof nb, "%d", b->o.benches);
  /* The other benches of a lab page: idle daemons, each publishing its
   * state at 50 Hz, there for the page phase only (the pairs above
   * measured one daemon). */
  pid_t extra[8];
  int n_extra = 0;
  for (int k = 2; k <= b->o.benches; k++) {
    char daemon[PATH_MAX + 16], dstr[16], id[32], dlog[256];
    snprintf(daemon, sizeof daemon, "%s/trishaked", b->bindir);
    snprintf(dstr, sizeof dstr, "%u", b->o.domain);
    snprintf(id, sizeof id, "bench-%d", k);
    snprintf(dlog, sizeof dlog, "%s/daemon-%d.log", b->dir, k);
    char *dargv[] = {daemon, "--domain", dstr, "--bench", id, "--table", "none", NULL};
    if ((extra[n_extra] = tsb_spawn(dargv, dlog)) > 0) n_extra++;
  }
  setenv("TSWEB_NODE_MODULES", b->o.node_modules, 1);
  char *argv[] = {node, TSB_WEB_FPS_JS, b->url, secs, nb, NULL};
  const pid_t pid = tsb_spawn(argv, log);
  /* The run starts once the page shows every bench ("ready"). */
  int ready = 0;
  for (int k = 0; k < 600 && !ready && kill(pid, 0) == 0; k++)
    if (!(ready = log_has(log, "ready"))) sleep_s(0.05);
  double p99 = NAN, cpu = NAN;
  char id[64];
  snprintf(id, sizeof id, "bench-web-page-%ld", (long)getpid());
  const int run_ok = ready && paced_run(b, id, &p99, &cpu, NULL) == 0;
  const int st = tsb_reap(pid, 30);
  for (int k = 0; k < n_extra; k++) tsb_stop(extra[k]);
  FILE *f = fopen(log, "r");
  char line[512];
  int found = 0;
  while (f && fgets(line, sizeof line, f))
    if (!strncmp(line, "page_", 5) || !strncmp(line, "raf_", 4)) {
      fputs(line, stdout);
      found = 1;
    }
  if (f) fclose(f);
  if (run_ok) printf("pacing_error_us_p99_10khz_with_page: %.1f us\n", p99);
  if (n_extra != b->o.benches - 1) fprintf(stderr, "bench-web: an extra daemon did not start\n");
  if (!run_ok || n_extra != b->o.benches - 1 || !found || !WIFEXITED(st) || WEXITSTATUS(st) != 0) {
    fprintf(stderr, "bench-web: the page's figures failed (exit %d; its log %s)\n",
            WIFEXITED(st) ? WEXITSTATUS(st) : -1, log);
    return -1;
  }
  return 0;
}

/* Of an even count, the mean of the middle two. */
static double median(const double *v, int n) {
  double w[20];
  memcpy(w, v, (size_t)n * sizeof *w);
  qsort(w, (size_t)n, sizeof *w, cmp_double);
  return n % 2 ? w[n / 2] : 0.5 * (w[n / 2 - 1] + w[n / 2]);
}

/* Blocks of `s` from index `from` whose two writes took over 2 ms: on
 * these VMs a write that wakes a reader on the idle vCPU sometimes waits
 * ~2.7 ms for the host (README.md, "Benchmarks"), in stretches that come
 * and go whatever the clients do; counted so that a run's p99 can be read
 * with them. */
static size_t slow_writes(const blocks *s, size_t from) {
  size_t n = 0;
  for (size_t i = from; i < s->n; i++) n += s->v[B_WRITTEN][i] > 2000;
  return n;
}

static void print_list(const char *name, const double *v, int n, const char *unit) {
  printf("%s:", name);
  for (int i = 0; i < n; i++) printf(" %.1f", v[i]);
  printf(" %s\n", unit);
}

static int measure(bench *b) {
  const int n = b->o.clients;
  int r = 0, failed = 0; /* pairs measured, pairs lost to a failed run */
  /* without, with, without, with...: drift on the machine hits both. A
   * pair with a failed run is left out of both sides, and the rest go on. */
  for (int k = 0; k < b->o.repeat; k++) {
    char id[64];
    snprintf(id, sizeof id, "bench-web-without-%d-%ld", k, (long)getpid());
    const size_t n_without = b->without.n, n_with = b->with.n;
    int ok = paced_run(b, id, &b->pacing_without[r], &b->cpu_without[r], &b->without) == 0;
    if (ok)
      printf("run %d without clients: pacing_error_us_p99_10khz %.1f us, gateway_cpu %.2f %%, "
             "%zu blocks with writes over 2 ms\n",
             k, b->pacing_without[r], b->cpu_without[r], slow_writes(&b->without, n_without));
    snprintf(id, sizeof id, "bench-web-with-%d-%ld", k, (long)getpid());
    ok = ok && run_with_clients(b, id, &b->pacing_with[r], &b->cpu_with[r]) == 0;
    if (ok)
      printf("run %d with %d clients: pacing_error_us_p99_10khz %.1f us, gateway_cpu %.2f %%, "
             "%zu blocks with writes over 2 ms\n",
             k, n, b->pacing_with[r], b->cpu_with[r], slow_writes(&b->with, n_with));
    else {
      printf("run %d: failed (said why on stderr), left out\n", k);
      b->without.n = n_without, b->with.n = n_with;
    }
    fflush(stdout);
    r += ok;
    failed += !ok;
  }
  if (r == 0) return fprintf(stderr, "bench-web: no pair of runs measured\n"), -1;
  const size_t np = b->n_page_delays;
  printf("state_to_page_ms_p50: %.2f ms (%zu state events on %d streams)\n",
         percentile(b->page_delays, np, 0.5), np, n);
  printf("state_to_page_ms_p99: %.2f ms (goal <= 100 ms)\n", percentile(b->page_delays, np, 0.99));
  printf("state_to_page_ms_max: %.2f ms\n", percentile(b->page_delays, np, 1.0));
  pthread_mutex_lock(&b->mon.lock);
  const size_t nm = b->mon.n;
  printf("state_to_monitor_ms_p50: %.2f ms (baseline: a plain DDS reader, %zu states)\n",
         percentile(b->mon.delays, nm, 0.5), nm);
  printf("state_to_monitor_ms_p99: %.2f ms\n", percentile(b->mon.delays, nm, 0.99));
  pthread_mutex_unlock(&b->mon.lock);
  const double with = median(b->cpu_with, r), without = median(b->cpu_without, r);
  printf("gateway_cpu_pct_per_client: %.3f %% (%.2f %% of a core with %d clients / %d)\n",
         with / n, with, n, n);
  printf("gateway_cpu_pct_no_clients: %.2f %% (baseline: 0 clients, same run)\n", without);
  printf("gateway_cpu_pct_per_client_above_idle: %.3f %%\n", (with - without) / n);
  const double pw = median(b->pacing_with, r), pwo = median(b->pacing_without, r);
  print_list("pacing_error_us_p99_10khz_runs_without", b->pacing_without, r, "us");
  print_list("pacing_error_us_p99_10khz_runs_with", b->pacing_with, r, "us");
  printf("pacing_error_us_p99_10khz_without_clients: %.1f us (median of %d)\n", pwo, r);
  printf("pacing_error_us_p99_10khz_with_clients: %.1f us (median of %d, %d clients)\n", pw, r, n);
  printf("pacing_with_over_without: %.3f (goal <= 1.10)\n", pw / pwo);
  /* One run's p99 is its 15th-worst block of 1500, and on a shared VM
   * that moves several-fold from run to run with no client at all: the
   * blocks of all runs of a side, pooled, judge the clients' effect with
   * R times the samples. */
  const size_t bw = b->with.n, bwo = b->without.n;
  const double qw = percentile(b->with.v[B_LATE], bw, 0.99),
               qwo = percentile(b->without.v[B_LATE], bwo, 0.99);
  printf("pacing_error_us_p99_10khz_pooled_without: %.1f us (%zu blocks of %d runs)\n", qwo, bwo, r);
  printf("pacing_error_us_p99_10khz_pooled_with: %.1f us (%zu blocks of %d runs)\n", qw, bw, r);
  printf("pacing_pooled_with_over_without: %.3f (goal <= 1.10)\n", qw / qwo);
  /* Where the lateness is: the wake-up (the scheduler), the model, the writes. */
  const blocks *side[2] = {&b->without, &b->with};
  for (int i = 0; i < 2; i++) {
    blocks *s = (blocks *)side[i];
    printf("pacing_split_us_p99_%s: woke %.1f, computed %.1f, written %.1f us\n",
           i ? "with" : "without", percentile(s->v[B_WOKE], s->n, 0.99),
           percentile(s->v[B_COMPUTED], s->n, 0.99), percentile(s->v[B_WRITTEN], s->n, 0.99));
    printf("pacing_slow_writes_%s: %zu of %zu blocks (writes over 2 ms)\n", i ? "with" : "without",
           slow_writes(s, 0), s->n);
  }
  fflush(stdout);
  const int page = b->o.page ? page_figures(b) : 0;
  if (failed) fprintf(stderr, "bench-web: %d of %d pairs of runs failed\n", failed, b->o.repeat);
  return failed || page ? -1 : 0;
}

static int start(bench *b) {
  char self[PATH_MAX];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) return fprintf(stderr, "bench-web: /proc/self/exe unreadable\n"), -1;
  self[len] = '\0';
  *strrchr(self, '/') = '\0';
  snprintf(b->bindir, sizeof b->bindir, "%s", self);
  snprintf(b->dir, sizeof b->dir, "/tmp/bench-web.XXXXXX");
  if (!mkdtemp(b->dir)) return fprintf(stderr, "bench-web: mkdtemp: %s\n", strerror(errno)), -1;
  snprintf(b->daemon_log, sizeof b->daemon_log, "%s/daemon.log", b->dir);
  snprintf(b->web_log, sizeof b->web_log, "%s/web.log", b->dir);
  char daemon[PATH_MAX + 16], web[PATH_MAX + 16], dstr[16];
  snprintf(daemon, sizeof daemon, "%s/trishaked", b->bindir);
  snprintf(web, sizeof web, "%s/trishake-web", b->bindir);
  snprintf(dstr, sizeof dstr, "%u", b->o.domain);
  /* At debug: a line a block, the pooled figures' source. */
  char *dargv[] = {daemon, "--domain", dstr, "--table", "none", "--log-level", "debug",
                   "--realtime", b->o.realtime ? "on" : "off", NULL};
  char *wargv[] = {web, "--domain", dstr, "--listen", "127.0.0.1:0", NULL};
  b->daemon = tsb_spawn(dargv, b->daemon_log);
  b->web = tsb_spawn(wargv, b->web_log);
  char err[512];
  if (b->daemon < 0 || b->web < 0) return fprintf(stderr, "bench-web: fork failed\n"), -1;
  if (web_url(b->web_log, b->web, b->url, sizeof b->url) < 0)
    return fprintf(stderr, "bench-web: trishake-web did not start (%s)\n", b->web_log), -1;
  snprintf(b->url + strlen(b->url), sizeof b->url - strlen(b->url), "api/stream");
  if (tsdc_session_open(&b->submit, b->o.domain, "bench-1", "bench", TSDC_USE_SUBMIT, NULL, err,
                        sizeof err) < 0 ||
      tsdc_session_open(&b->mon.s, b->o.domain, "bench-1", "monitor", TSDC_USE_MONITOR, NULL, err,
                        sizeof err) < 0)
    return fprintf(stderr, "bench-web: %s\n", err), -1;
  tsdc_server_info info;
  if (tsdc_wait_server(&b->submit, 10, &info, err, sizeof err) != TSDC_OK)
    return fprintf(stderr, "bench-web: %s\n", err), -1;
  sleep_s(2); /* the daemon's claim of the bench (1.5 s) */
  printf("domain: %u\nstream: %s\nrun: paper-1, 10 kHz, %g s; %d stream clients; %d pairs; "
         "daemon --realtime %s\n",
         b->o.domain, b->url, b->o.duration_s, b->o.clients, b->o.repeat,
         b->o.realtime ? "on" : "off");
  fflush(stdout);
  return 0;
}

int main(int argc, char **argv) {
  static bench b;
  if (parse_opts(argc, argv, &b.o) < 0) return 2;
  if (!getenv("CYCLONEDDS_URI")) setenv("CYCLONEDDS_URI", "file://" TRISHAKE_CYCLONE_LOOPBACK, 1);
  signal(SIGPIPE, SIG_IGN);
  if (pthread_mutex_init(&b.mon.lock, NULL) != 0) return 1;
  int status = 1;
  pthread_t mt;
  int mt_started = 0;
  if (start(&b) == 0 && pthread_create(&mt, NULL, monitor_run, &b.mon) == 0) {
    mt_started = 1;
    status = measure(&b) == 0 ? 0 : 1;
  }
  if (mt_started) {
    b.mon.stop = 1;
    pthread_join(mt, NULL);
  }
  if (b.mon.s.pp > 0) tsdc_session_close(&b.mon.s);
  if (b.submit.pp > 0) tsdc_session_close(&b.submit);
  tsb_stop(b.web);
  tsb_stop(b.daemon);
  free(b.page_delays);
  free(b.mon.delays);
  blocks_free(&b.with);
  blocks_free(&b.without);
  if (status != 0 || getenv("BENCH_KEEP")) {
    fprintf(stderr, "bench-web: logs kept in %s\n", b.dir);
  } else if (b.dir[0]) {
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", b.dir);
    if (system(cmd) != 0) fprintf(stderr, "bench-web: could not remove %s\n", b.dir);
  }
  return status;
}
