/*
 * latency: a well-behaved predict client that measures what a user waits
 * for, submit to first CommandBlock, over COUNT consecutive small
 * predictions (1 mm at 5 Hz in x, DURATION s at RATE Hz), and prints
 *
 *   first_block_ms p50=.. max=.. n=COUNT ok=K
 *
 * Exits 0 when every request completed (REQ_DONE, every sample received)
 * and the largest latency is below --max-ms, 1 otherwise (it stops at the first request that fails,
 * each bounded by 10 s), 2 on bad arguments or no server.
 *
 *   latency --domain N [--count K] [--rate HZ] [--duration S] [--max-ms MS]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trishake/ddsclient.h"

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv) {
  uint32_t domain = 0;
  int count = 20;
  double rate_hz = 1000, duration_s = 1, max_ms = 1000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const char *a = argv[i], *v = argv[i + 1];
    if (!strcmp(a, "--domain"))
      domain = (uint32_t)atoi(v);
    else if (!strcmp(a, "--count"))
      count = atoi(v);
    else if (!strcmp(a, "--rate"))
      rate_hz = strtod(v, NULL);
    else if (!strcmp(a, "--duration"))
      duration_s = strtod(v, NULL);
    else if (!strcmp(a, "--max-ms"))
      max_ms = strtod(v, NULL);
    else
      count = -1;
  }
  if (argc % 2 == 0 || count < 1 || count > 10000 || rate_hz <= 0 || duration_s <= 0) {
    fprintf(stderr, "latency: bad arguments (see the comment at the top of latency.c)\n");
    return 2;
  }
  char err[256];
  tsdc_session s;
  if (tsdc_session_open(&s, domain, "bench-1", "latency", TSDC_USE_SUBMIT, NULL, err,
                        sizeof err) < 0 ||
      tsdc_wait_server(&s, 10, NULL, err, sizeof err) != TSDC_OK) {
    fprintf(stderr, "latency: %s\n", err);
    tsdc_session_close(&s);
    return 2;
  }
  tsk_harmonic h = {.amp = 1e-3, .freq_hz = 5, .phase_rad = 0};
  tsk_profile p;
  memset(&p, 0, sizeof p);
  p.duration_s = duration_s;
  p.axis[TSK_AXIS_X].n_harm = 1;
  p.axis[TSK_AXIS_X].harm = &h;
  double *ms = calloc((size_t)count, sizeof *ms);
  int ok = 0;
  for (int i = 0; ms && i < count; i++) {
    tsdc_submit_opts o = {.mode = trishake_MODE_PREDICT, .profile = &p, .rate_hz = rate_hz,
                          .timeout_s = 10};
    tsdc_submit_result res;
    tsdc_outcome oc = tsdc_submit(&s, &o, NULL, &res, err, sizeof err);
    ms[i] = res.first_block_s > 0 ? 1e3 * (res.first_block_s - res.submitted_s) : 1e9;
    /* No rows callback: the blocks are still checked and counted. */
    if (oc == TSDC_OK && res.state == trishake_REQ_DONE && res.samples_total > 0 &&
        res.samples_received == res.samples_total) {
      ok++;
      continue;
    }
    fprintf(stderr, "latency: request %d of %d, %s: %s %s (%llu of %llu samples)\n", i + 1,
            count, res.request_id, tsw_state_name(res.state), oc == TSDC_OK ? res.message : err,
            (unsigned long long)res.samples_received, (unsigned long long)res.samples_total);
    count = i + 1; /* the figures so far; a failed request fails the whole */
  }
  tsdc_session_close(&s);
  if (!ms) {
    fprintf(stderr, "latency: out of memory\n");
    return 1;
  }
  qsort(ms, (size_t)count, sizeof *ms, cmp_double);
  double max = ms[count - 1];
  printf("first_block_ms p50=%.2f max=%.2f n=%d ok=%d\n", ms[count / 2], max, count, ok);
  free(ms);
  return ok == count && max < max_ms ? 0 : 1;
}
