/*
 * bench-server: figures for trishaked, one "name: VALUE UNIT" line each.
 * Starts its own daemon (and ddsperf, and three monitors) on free domains
 * over the loopback configuration, measures, and stops everything it
 * started. A program that prints figures, not a timed test.
 *
 *   bench-server [--quick] [--block-size N]
 *
 * --quick shortens every measurement (for a smoke run).
 */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "trishake/bench_proc.h"
#include "trishake/client.h"
#include "trishake/ddsclient.h"

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double percentile(double *v, size_t n, double q) {
  if (n == 0)
    return NAN;
  qsort(v, n, sizeof *v, cmp_double);
  return v[(size_t)((double)(n - 1) * q)];
}

/* A domain with no trishake server (so our daemon is alone on it). */
static uint32_t free_domain(uint32_t first) {
  for (uint32_t d = first; d < 232; d++) {
    tsdc_session s;
    char err[128];
    if (tsdc_session_open(&s, d, "bench-server", "bench", TSDC_USE_INFO, NULL, err, sizeof err) < 0)
      continue;
    int n = tsdc_list_servers(&s, 0, 0.3, NULL, NULL);
    tsdc_session_close(&s);
    if (n == 0)
      return d;
  }
  return first;
}

/* The paper's trajectory 1 (the client library's named profile, so the
 * benchmark moves exactly what `--profile paper-1` does). */
static tsk_profile paper1(tsc_profile_args *args, double duration_s, double ramp_s) {
  char err[128];
  tsc_profile_args_init(args);
  tsc_profile_view v;
  args->duration_s = duration_s;
  args->ramp_s = ramp_s;
  if (tsc_profile_add_named(args, "paper-1", err, sizeof err) != TSC_EXIT_OK ||
      tsc_profile_args_view(args, &v, err, sizeof err) != TSC_EXIT_OK) {
    fprintf(stderr, "bench-server: %s\n", err);
    exit(1);
  }
  return v.profile;
}

/* What came back, counted (rows are not printed). */
typedef struct tally {
  bool blocks_only; /* set by the caller: take the blocks, rebuild no rows */
  uint64_t rows;
  uint32_t max_block;  /* largest CommandBlock, samples */
  double last_block_s; /* arrival of the last CommandBlock (CLOCK_MONOTONIC) */
} tally;

static int count_rows(void *ctx, const tsk_sample *s, size_t n) {
  (void)s;
  ((tally *)ctx)->rows += n;
  return 0;
}

static void note_block(void *ctx, uint32_t block_seq, uint64_t first_sample, uint32_t count,
                       double arrival_s) {
  tally *t = ctx;
  (void)block_seq;
  (void)first_sample;
  if (count > t->max_block)
    t->max_block = count;
  t->last_block_s = arrival_s;
}

static tsdc_outcome submit(tsdc_session *s, trishake_Mode mode, const tsk_profile *p,
                           double rate_hz, const char *id, tsdc_submit_result *res,
                           tally *rows) {
  char err[512];
  tsdc_callbacks cb = {.rows = rows->blocks_only ? NULL : count_rows, .block = note_block,
                       .ctx = rows};
  tsdc_submit_opts o = {.mode = mode, .profile = p, .rate_hz = rate_hz,
                        .timeout_s = 60 + p->duration_s, .request_id = id};
  tsdc_outcome oc = tsdc_submit(s, &o, &cb, res, err, sizeof err);
  if (rows->blocks_only)
    rows->rows = res->samples_received;
  if (oc != TSDC_OK)
    fprintf(stderr, "bench-server: %s: %s %s\n", res->request_id, err, res->message);
  return oc;
}

/* The figures of one "pacing ID: ..." line of the daemon's log. */
static int pacing_of(const char *log_path, const char *id, double *p50, double *p99,
                     double *max) {
  FILE *f = fopen(log_path, "r");
  if (!f)
    return -1;
  char line[1024], key[160];
  snprintf(key, sizeof key, "pacing %s:", id);
  int found = -1;
  while (fgets(line, sizeof line, f)) {
    char *k = strstr(line, key), *q = k ? strstr(k, "p50=") : NULL;
    if (q && sscanf(q, "p50=%lf p99=%lf max=%lf", p50, p99, max) == 3)
      found = 0;
  }
  fclose(f);
  return found;
}

/* Median of the values after `tag` on lines containing `must` in a file. */
static double median_after(const char *path, const char *must, const char *tag, int skip_first) {
  FILE *f = fopen(path, "r");
  if (!f)
    return NAN;
  double v[256];
  size_t n = 0;
  int seen = 0;
  char line[1024];
  while (fgets(line, sizeof line, f) && n < 256) {
    char *t = strstr(line, tag);
    if (!strstr(line, must) || !t)
      continue;
    if (seen++ < skip_first)
      continue;
    v[n++] = strtod(t + strlen(tag), NULL);
  }
  fclose(f);
  return percentile(v, n, 0.5);
}

/* ddsperf pub -> sub throughput of samples of `bytes`, samples/s. */
static double ddsperf_rate(const char *dir, const char *dstr, const char *dur, size_t bytes,
                           int secs) {
  char size[32], sub_log[PATH_MAX];
  snprintf(size, sizeof size, "%zu", bytes);
  snprintf(sub_log, sizeof sub_log, "%s/sub-%zu.log", dir, bytes);
  char *sub[] = {"/usr/bin/ddsperf", "-i", (char *)dstr, "-D", (char *)dur, "sub", NULL};
  char *pub[] = {"/usr/bin/ddsperf", "-i", (char *)dstr, "-D", (char *)dur, "-Qminmatch:1",
                 "-Qinitwait:5", "pub", "size", size, NULL};
  pid_t a = tsb_spawn(sub, sub_log), b = tsb_spawn(pub, NULL);
  tsb_reap(b, secs + 10);
  tsb_reap(a, 5);
  return 1e3 * median_after(sub_log, "total", "rate ", 1);
}

/* Splits first-block latencies lat_us[i] of requests ids[i] with the
 * daemon's debug line for each ("predict ID: ... pass P us, ... first block
 * written W us after the request arrived"): prints the medians of the pass,
 * of the daemon's part (arrival to first block written, the pass included)
 * and of the rest (request in, block out, both clients' threads). */
static void latency_split(const char *log_path, char (*ids)[TSDC_ID_MAX], const double *lat_us,
                          size_t n) {
  double *pass = calloc(n ? n : 1, sizeof *pass), *daemon = calloc(n ? n : 1, sizeof *daemon),
         *rest = calloc(n ? n : 1, sizeof *rest);
  size_t m = 0;
  FILE *f = fopen(log_path, "r");
  char line[1024];
  /* The daemon logs a prediction after its final status: give it a moment. */
  dds_sleepfor(DDS_MSECS(200));
  for (size_t i = 0; f && pass && daemon && rest && i < n; i++) {
    char key[TSDC_ID_MAX + 16];
    snprintf(key, sizeof key, "predict %s:", ids[i]);
    rewind(f);
    while (fgets(line, sizeof line, f)) {
      char *k = strstr(line, key), *p = k ? strstr(k, "; pass ") : NULL;
      char *w = k ? strstr(k, "first block written ") : NULL;
      if (!p || !w)
        continue;
      pass[m] = strtod(p + 7, NULL);
      daemon[m] = strtod(w + 20, NULL);
      rest[m] = lat_us[i] - daemon[m];
      m++;
      break;
    }
  }
  if (f)
    fclose(f);
  if (m > 0) {
    printf("first_block_pass_us_p50: %.1f us (the daemon's pass over the 1000 samples, on its "
           "threads)\n",
           percentile(pass, m, 0.5));
    printf("first_block_daemon_us_p50: %.1f us (request taken to first block written)\n",
           percentile(daemon, m, 0.5));
    printf("first_block_transport_us_p50: %.1f us (the rest: request in, block out; %zu of %zu "
           "requests found in the log)\n",
           percentile(rest, m, 0.5), m, n);
  }
  free(pass);
  free(daemon);
  free(rest);
}

/* ddsperf ping-pong round trip, us: `mode` "listener" (ddsperf's default:
 * both ends answer in Cyclone's receive thread) or "waitset" (each end
 * wakes an application thread, as trishaked and its clients do). */
static double ddsperf_rtt(const char *dir, const char *dstr, const char *dur, const char *mode,
                          int secs) {
  char ping_log[PATH_MAX];
  snprintf(ping_log, sizeof ping_log, "%s/ping-%s.log", dir, mode);
  char *pong[] = {"/usr/bin/ddsperf", "-i", (char *)dstr, "-D", (char *)dur, "pong",
                  (char *)mode, NULL};
  char *ping[] = {"/usr/bin/ddsperf", "-i", (char *)dstr, "-D", (char *)dur, "-Qminmatch:1",
                  "-Qinitwait:5", "ping", (char *)mode, NULL};
  pid_t a = tsb_spawn(pong, NULL), b = tsb_spawn(ping, ping_log);
  tsb_reap(b, secs + 10);
  tsb_stop(a);
  /* ping prints one-way latency (round trip / 2). */
  return 2 * median_after(ping_log, "mean", "50% ", 1);
}

/* The baselines, printed; rtt_us and model_samples_per_s (the throughput,
 * in prediction samples, that ddsperf's bytes per second would carry) for
 * the goals. predict_block: samples per block of the long prediction (0:
 * unknown), whose blocks get a same-size baseline of their own. */
static void ddsperf_figures(const char *dir, uint32_t domain, size_t block_bytes,
                            uint32_t predict_block, int secs, double *rtt_us,
                            double *model_samples_per_s) {
  char dstr[16], dur[16];
  snprintf(dstr, sizeof dstr, "%u", (unsigned)domain);
  snprintf(dur, sizeof dur, "%d", secs);
  *rtt_us = ddsperf_rtt(dir, dstr, dur, "listener", secs);
  printf("ddsperf_rtt_us: %.1f us\n", *rtt_us);
  printf("ddsperf_rtt_us_waitset: %.1f us\n", ddsperf_rtt(dir, dstr, dur, "waitset", secs));
  printf("ddsperf_samples_per_s_same_bytes: %.0f samples/s (%zu B)\n",
         ddsperf_rate(dir, dstr, dur, block_bytes, secs), block_bytes);
  fflush(stdout);
  *model_samples_per_s = NAN;
  if (predict_block > 0) {
    /* One CommandBlock of a long prediction (its later blocks). */
    size_t bytes = (size_t)predict_block * 12 * 8 + 96;
    double r = ddsperf_rate(dir, dstr, dur, bytes, secs);
    /* A prediction's sample also carries its ForceBlock part: 15 doubles
     * in all, plus the two blocks' headers. */
    double per_sample = (double)(predict_block * 15 * 8 + 2 * 96) / predict_block;
    *model_samples_per_s = r * (double)bytes / per_sample;
    printf("ddsperf_samples_per_s_predict_bytes: %.0f samples/s (%zu B, %.0f MB/s)\n", r, bytes,
           r * (double)bytes / 1e6);
    printf("ddsperf_model_samples_per_s_same_bytes: %.0f samples/s (%.1f B a sample)\n",
           *model_samples_per_s, per_sample);
    fflush(stdout);
  }
}

int main(int argc, char **argv) {
  int quick = 0;
  const char *block_size = "200";
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--quick"))
      quick = 1;
    else if (!strcmp(argv[i], "--block-size") && i + 1 < argc)
      block_size = argv[++i];
    else {
      fprintf(stderr, "usage: bench-server [--quick] [--block-size N]\n");
      return 2;
    }
  }
  if (!getenv("CYCLONEDDS_URI"))
    setenv("CYCLONEDDS_URI", "file://" TRISHAKE_CYCLONE_LOOPBACK, 1);
  char self[PATH_MAX], bindir[PATH_MAX], daemon[PATH_MAX + 16], cli[PATH_MAX + 16];
  ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0)
    return 1;
  self[len] = 0;
  snprintf(bindir, sizeof bindir, "%s", self);
  *strrchr(bindir, '/') = 0;
  snprintf(daemon, sizeof daemon, "%s/trishaked", bindir);
  snprintf(cli, sizeof cli, "%s/trishake", bindir);
  char dir[] = "/tmp/bench-server.XXXXXX";
  if (!mkdtemp(dir))
    return 1;
  char log_path[PATH_MAX];
  snprintf(log_path, sizeof log_path, "%s/daemon.log", dir);

  uint32_t domain = free_domain(170 + (uint32_t)(getpid() % 20));
  char dstr[16];
  snprintf(dstr, sizeof dstr, "%u", (unsigned)domain);
  /* --log-level debug: a line per prediction with its stages, read back
   * below to split the first-block latency. */
  char *dargv[] = {daemon, "--domain", dstr, "--block-size", (char *)block_size,
                   "--log-level", "debug", "--table", "none", NULL};
  pid_t d = tsb_spawn(dargv, log_path);
  tsdc_session s;
  char err[256];
  int status = 1;
  if (tsdc_session_open(&s, domain, "bench-1", "bench", TSDC_USE_SUBMIT, NULL, err, sizeof err) < 0) {
    fprintf(stderr, "bench-server: %s\n", err);
    tsb_stop(d);
    return 1;
  }
  tsdc_server_info info;
  if (tsdc_wait_server(&s, 10, &info, err, sizeof err) != TSDC_OK) {
    fprintf(stderr, "bench-server: %s\n", err);
    goto out;
  }
  printf("domain: %u\nblock_size: %u samples\n", (unsigned)domain, (unsigned)info.block_size);

  double validation_us = NAN;
  /* First-block latency: 1 s at 1 kHz predictions, one after the other. */
  {
    const int n = quick ? 30 : 300, warm = 5;
    double *lat = calloc((size_t)n, sizeof *lat);
    char(*ids)[TSDC_ID_MAX] = calloc((size_t)n, sizeof *ids);
    tsc_profile_args pa;
    tsk_profile p = paper1(&pa, 1.0, 0);
    int got = 0;
    for (int i = 0; i < n + warm && lat && ids; i++) {
      tsdc_submit_result res;
      tally rows = {0};
      if (submit(&s, trishake_MODE_PREDICT, &p, 1000, NULL, &res, &rows) != TSDC_OK)
        goto out;
      if (i >= warm) {
        snprintf(ids[got], sizeof ids[got], "%s", res.request_id);
        lat[got++] = 1e6 * (res.first_block_s - res.submitted_s);
      }
    }
    latency_split(log_path, ids, lat, (size_t)got);
    printf("first_block_latency_us_p50: %.1f us\n", percentile(lat, (size_t)got, 0.5));
    printf("first_block_latency_us_p99: %.1f us\n", percentile(lat, (size_t)got, 0.99));
    free(lat);
    free(ids);
    /* What validation costs of that: the model over those 1000 samples,
     * with the summary as the daemon's pass keeps it, on one thread
     * (median of 21 after 3 not counted; p's harmonics live in pa). */
    tsk_model m;
    tsk_robot r = tsk_robot_default();
    static tsk_sample buf[1000];
    if (tsk_model_init(&m, &r, NULL) == TSK_OK) {
      double v[21];
      for (int k = -3; k < 21; k++) {
        tsk_summary sum;
        tsk_summary_init(&sum);
        double t0 = tsdc_now_s();
        tsk_predict_block(&m, &p, 1000, 0, 1000, buf, &sum, NULL);
        if (k >= 0)
          v[k] = 1e6 * (tsdc_now_s() - t0);
      }
      validation_us = percentile(v, 21, 0.5);
      printf("validation_1000_samples_us: %.1f us\n", validation_us);
    }
    tsc_profile_args_free(&pa);
    fflush(stdout);
  }
  uint32_t predict_block = 0; /* samples per block of the long prediction */
  double predict_rate = NAN;
  /* Throughput: 60 s at 10 kHz, samples delivered per second, to a client
   * that takes the blocks as ddsperf's reader takes its samples (checked
   * and counted, not rebuilt into rows: the baseline's terms), and to one
   * that rebuilds the rows too, alternating. The first such prediction of
   * a fresh daemon also pays for its kept-sample memory's first touch
   * (~120 ms of page clearing for 72 MB here), so it is printed apart;
   * the figures are medians of the next five of each. */
  {
    double dur = quick ? 6 : 60;
    tsc_profile_args pa;
    tsk_profile p = paper1(&pa, dur, 0);
    enum { EACH = 5, RUNS = 1 + 2 * EACH };
    double rate[2][EACH], pass_ms[2][EACH], delivery_ms[2][EACH];
    for (int i = 0; i < RUNS; i++) {
      const int rebuild = i > 0 && i % 2 == 0, slot = (i - 1) / 2;
      tsdc_submit_result res;
      tally rows = {.blocks_only = !rebuild};
      double t0 = tsdc_now_s();
      if (submit(&s, trishake_MODE_PREDICT, &p, 10000, NULL, &res, &rows) != TSDC_OK) {
        tsc_profile_args_free(&pa);
        goto out;
      }
      double t = tsdc_now_s() - t0;
      /* Its stages as this client sees them: until the first block (the
       * daemon's pass over every sample), then the blocks. */
      double first_ms = 1e3 * (res.first_block_s - res.submitted_s),
             blocks_ms = 1e3 * (rows.last_block_s - res.first_block_s);
      predict_block = rows.max_block;
      if (i == 0) {
        printf("predict_samples_per_s_cold: %.0f samples/s (%llu samples in %.3f s: first block "
               "%.1f ms, delivery %.1f ms)\n",
               (double)rows.rows / t, (unsigned long long)rows.rows, t, first_ms, blocks_ms);
        continue;
      }
      rate[rebuild][slot] = (double)rows.rows / t;
      pass_ms[rebuild][slot] = first_ms;
      delivery_ms[rebuild][slot] = blocks_ms;
    }
    tsc_profile_args_free(&pa);
    predict_rate = percentile(rate[0], EACH, 0.5);
    printf("predict_samples_per_s: %.0f samples/s (median of %d after the first; blocks taken, "
           "no rows rebuilt)\n",
           predict_rate, EACH);
    printf("predict_first_block_ms: %.1f ms\n", percentile(pass_ms[0], EACH, 0.5));
    printf("predict_delivery_ms: %.1f ms (blocks of up to %u samples)\n",
           percentile(delivery_ms[0], EACH, 0.5), (unsigned)predict_block);
    printf("predict_samples_per_s_rows: %.0f samples/s (median of %d; the client rebuilding "
           "rows: first block %.1f ms, delivery %.1f ms)\n",
           percentile(rate[1], EACH, 0.5), EACH, percentile(pass_ms[1], EACH, 0.5),
           percentile(delivery_ms[1], EACH, 0.5));
    fflush(stdout);
  }
  /* End to end as a user waits for it: `trishake submit` of the same
   * prediction written to a file (process start, discovery, the pass, the
   * delivery and the CSV), median of three. */
  {
    const char *dur = quick ? "6" : "60";
    char out_path[PATH_MAX], sub_log[PATH_MAX];
    snprintf(out_path, sizeof out_path, "%s/submit.csv", dir);
    snprintf(sub_log, sizeof sub_log, "%s/submit.log", dir);
    char *sargv[] = {cli, "submit", "--domain", dstr, "--profile", "paper-1", "--rate", "10000",
                     "--duration", (char *)dur, "--out", out_path, NULL};
    enum { RUNS = 3 };
    double wall[RUNS];
    int ok = 1;
    for (int i = 0; i < RUNS && ok; i++) {
      double t0 = tsdc_now_s();
      pid_t c = tsb_spawn(sargv, sub_log);
      int st = -1;
      ok = c > 0 && waitpid(c, &st, 0) == c && WIFEXITED(st) && WEXITSTATUS(st) == 0;
      wall[i] = tsdc_now_s() - t0;
    }
    const double n = 10000 * atof(dur);
    if (ok)
      printf("submit_to_file_samples_per_s: %.0f samples/s (%.0f samples, trishake submit "
             "--out FILE.csv, %.3f s end to end, median of %d)\n",
             n / percentile(wall, RUNS, 0.5), n, percentile(wall, RUNS, 0.5), RUNS);
    else
      printf("submit_to_file_samples_per_s: failed (see %s)\n", sub_log);
    fflush(stdout);
  }
  /* Pacing with three monitors attached. */
  {
    char mdur[16];
    double run_s = quick ? 2 : 10;
    snprintf(mdur, sizeof mdur, "%g", 2 * run_s + 10);
    char *margv[] = {cli, "monitor", "--domain", dstr, "--duration", mdur, "--csv", NULL};
    pid_t mon[3];
    for (int i = 0; i < 3; i++)
      mon[i] = tsb_spawn(margv, NULL);
    dds_sleepfor(DDS_SECS(2));
    const double rates[2] = {1000, 10000};
    const char *names[2] = {"1khz", "10khz"};
    for (int i = 0; i < 2; i++) {
      tsc_profile_args pa;
      tsk_profile p = paper1(&pa, run_s, 0.2);
      char id[64];
      snprintf(id, sizeof id, "bench-pacing-%s-%d", names[i], (int)getpid());
      tsdc_submit_result res;
      tally rows = {0};
      tsdc_outcome oc = submit(&s, trishake_MODE_RUN, &p, rates[i], id, &res, &rows);
      tsc_profile_args_free(&pa);
      if (oc != TSDC_OK)
        break;
      double p50 = NAN, p99 = NAN, mx = NAN;
      for (int k = 0; k < 40 && pacing_of(log_path, id, &p50, &p99, &mx) < 0; k++)
        dds_sleepfor(DDS_MSECS(50));
      printf("pacing_error_us_p50_%s: %.1f us\n", names[i], p50);
      printf("pacing_error_us_p99_%s: %.1f us\n", names[i], p99);
      printf("pacing_error_us_max_%s: %.1f us\n", names[i], mx);
      fflush(stdout);
    }
    /* A burst of 200 short predictions with the monitors still attached:
     * the statuses' path (status_publish_wait_us_max, read below). */
    tsc_profile_args pa;
    tsk_profile p = paper1(&pa, 0.05, 0);
    for (int i = 0; i < 200; i++) {
      tsdc_submit_result res;
      tally rows = {0};
      if (submit(&s, trishake_MODE_PREDICT, &p, 1000, NULL, &res, &rows) != TSDC_OK)
        break;
    }
    tsc_profile_args_free(&pa);
    for (int i = 0; i < 3; i++)
      tsb_stop(mon[i]);
  }
  tsdc_session_close(&s);
  tsb_stop(d);
  d = 0;
  {
    /* The daemon's own figures, logged as it stops (statuses.c). */
    FILE *f = fopen(log_path, "r");
    char line[1024];
    double wait_us = NAN, written_us = NAN;
    unsigned long long n = 0, over = 0;
    while (f && fgets(line, sizeof line, f)) {
      const char *at = strstr(line, "statuses: ");
      if (at)
        (void)sscanf(at, "statuses: %llu written, hand-over wait max %lf us, handed over to "
                         "written max %lf us, %llu over 5 ms",
                     &n, &wait_us, &written_us, &over);
    }
    if (f)
      fclose(f);
    printf("status_publish_wait_us_max: %.1f us (handed over -> written, over %llu statuses "
           "incl. a burst of 200 predictions with 3 monitors; %llu over 5 ms; a caller's "
           "hand-over wait max %.1f us)\n",
           written_us, n, over, wait_us);
    fflush(stdout);
  }
  {
    /* One CommandBlock of block_size samples: 12 doubles each + header. */
    size_t bytes = (size_t)info.block_size * 12 * 8 + 96;
    double rtt_us, model_rate;
    ddsperf_figures(dir, free_domain(domain + 1), bytes, predict_block, quick ? 3 : 8, &rtt_us,
                    &model_rate);
    /* The goals of issue 3, from this run's own baselines. */
    printf("goal_first_block_latency_us_p50: %.1f us (3 x ddsperf_rtt_us + "
           "validation_1000_samples_us)\n",
           3 * rtt_us + validation_us);
    printf("goal_predict_samples_per_s: %.0f samples/s (half of "
           "ddsperf_model_samples_per_s_same_bytes; measured %.0f)\n",
           model_rate / 2, predict_rate);
  }
  status = 0;
out:
  if (s.pp > 0)
    tsdc_session_close(&s);
  tsb_stop(d);
  if (!getenv("BENCH_KEEP")) {
    char cmd[PATH_MAX + 16];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0)
      fprintf(stderr, "bench-server: could not remove %s\n", dir);
  }
  return status;
}
