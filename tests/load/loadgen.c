/*
 * loadgen: one long-lived predict client for the load and soak test. It
 * keeps one session (one participant, as a bench's control software would)
 * and submits predictions back to back until its time is up, checking every
 * row of every result against the model run here on the same robot, so that
 * a lost, repeated, reordered or altered sample is found, not just counted.
 *
 *   loadgen DOMAIN SECONDS INDEX
 *
 * The daemon must serve the embedded default robot as bench-1. INDEX picks
 * the client's profiles (two harmonic mixes, different per client, 0.5 s at
 * 10 kHz with a ramp). Prints one line
 *
 *   loadgen INDEX: requests N, samples N, mismatched 0, lost 0, errors 0,
 *     first_block_ms p50 X p99 X max X
 *
 * and exits 0 when every request came back complete and equal, 1 otherwise
 * (the first problem is printed), 2 on bad arguments.
 */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trishake/client.h"
#include "trishake/ddsclient.h"

enum { MAX_LATENCIES = 100000 };

typedef struct check {
  const tsk_model *model;
  const tsk_profile *profile;
  double rate_hz;
  uint64_t next_k;    /* the sample the next row must be */
  uint64_t mismatched; /* rows that differ from the local model */
  tsk_sample local[512];
} check;

/* The fields that travel (per-sample margins do not: the summary carries
 * their extremes), compared bit for bit. */
static bool same_sample(const tsk_sample *a, const tsk_sample *b) {
  if (memcmp(&a->t_s, &b->t_s, sizeof a->t_s) != 0)
    return false;
  for (int j = 0; j < 3; j++)
    if (memcmp(&a->p[j], &b->p[j], sizeof(double)) != 0 ||
        memcmp(&a->rho_m[j], &b->rho_m[j], sizeof(double)) != 0 ||
        memcmp(&a->rhodot_mps[j], &b->rhodot_mps[j], sizeof(double)) != 0 ||
        memcmp(&a->rhoddot_mps2[j], &b->rhoddot_mps2[j], sizeof(double)) != 0 ||
        memcmp(&a->tau_N[j], &b->tau_N[j], sizeof(double)) != 0)
      return false;
  return true;
}

/* Rows arrive complete and in order: recompute the same samples here and
 * compare every field bit for bit (the daemon runs the same model code). */
static int check_rows(void *ctx, const tsk_sample *s, size_t n) {
  check *c = ctx;
  while (n > 0) {
    size_t m = n < 512 ? n : 512;
    tsk_summary sum;
    tsk_summary_init(&sum);
    if (tsk_predict_block(c->model, c->profile, c->rate_hz, c->next_k, m, c->local, &sum, NULL) !=
        TSK_OK)
      return -1;
    for (size_t i = 0; i < m; i++)
      if (!same_sample(&c->local[i], &s[i]))
        c->mismatched++;
    c->next_k += m;
    s += m;
    n -= m;
  }
  return 0;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Profile `which` (0 or 1) of client `index`: distinct harmonics per
 * client, well inside the default robot's limits, given as the command-line
 * options would give them. */
static int make_profile(tsc_profile_args *a, unsigned index, int which, char *err,
                        size_t err_size) {
  double f_hz = 5.0 + (double)index + 7.0 * which;
  char opt[6][64];
  const int id[6] = {TSC_OPT_X, TSC_OPT_Y, TSC_OPT_THETA, TSC_OPT_RATE, TSC_OPT_DURATION,
                     TSC_OPT_RAMP};
  snprintf(opt[0], sizeof opt[0], "%.3f:%.3f:%d", 0.8 + 0.05 * index, f_hz, 30 * which);
  snprintf(opt[1], sizeof opt[1], "0.6:%.3f", 1.5 * f_hz);
  snprintf(opt[2], sizeof opt[2], "0.2:%.3f:90", 0.5 * f_hz);
  snprintf(opt[3], sizeof opt[3], "10000");
  snprintf(opt[4], sizeof opt[4], "0.5");
  snprintf(opt[5], sizeof opt[5], "0.05");
  tsc_profile_args_init(a);
  for (int i = 0; i < 6; i++)
    if (tsc_profile_opt(a, id[i], opt[i], err, err_size) != TSC_EXIT_OK)
      return -1;
  return 0;
}

int main(int argc, char **argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: loadgen DOMAIN SECONDS INDEX\n");
    return 2;
  }
  unsigned domain = (unsigned)strtoul(argv[1], NULL, 10);
  double seconds = strtod(argv[2], NULL);
  unsigned index = (unsigned)strtoul(argv[3], NULL, 10);
  if (domain > 232 || !(seconds > 0) || index > 1000) {
    fprintf(stderr, "loadgen: bad arguments\n");
    return 2;
  }
  char err[512];
  tsc_profile_args args[2];
  tsc_profile_view view[2];
  for (int w = 0; w < 2; w++)
    if (make_profile(&args[w], index, w, err, sizeof err) < 0 ||
        tsc_profile_args_view(&args[w], &view[w], err, sizeof err) != TSC_EXIT_OK) {
      fprintf(stderr, "loadgen %u: profile: %s\n", index, err);
      return 2;
    }
  tsk_robot robot = tsk_robot_default();
  tsk_model model;
  if (tsk_model_init(&model, &robot, NULL) != TSK_OK) {
    fprintf(stderr, "loadgen %u: model init failed\n", index);
    return 1;
  }
  tsdc_session s;
  if (tsdc_session_open(&s, domain, "bench-1", "loadgen", TSDC_USE_SUBMIT, NULL, err,
                        sizeof err) < 0) {
    fprintf(stderr, "loadgen %u: %s\n", index, err);
    return 1;
  }
  int status = 1;
  double *lat_ms = calloc(MAX_LATENCIES, sizeof *lat_ms);
  uint64_t requests = 0, samples = 0, mismatched = 0, lost = 0, errors = 0;
  if (!lat_ms || tsdc_wait_server(&s, 20, NULL, err, sizeof err) != TSDC_OK) {
    fprintf(stderr, "loadgen %u: %s\n", index, lat_ms ? err : "out of memory");
    goto out;
  }
  double end_s = tsdc_now_s() + seconds;
  while (tsdc_now_s() < end_s && requests < MAX_LATENCIES) {
    int w = (int)(requests % 2);
    check c = {.model = &model, .profile = &view[w].profile, .rate_hz = view[w].rate_hz};
    tsdc_callbacks cb = {.rows = check_rows, .ctx = &c};
    tsdc_submit_opts o = {.mode = trishake_MODE_PREDICT, .profile = &view[w].profile,
                          .rate_hz = view[w].rate_hz, .timeout_s = 60};
    tsdc_submit_result res;
    tsdc_outcome oc = tsdc_submit(&s, &o, &cb, &res, err, sizeof err);
    if (oc != TSDC_OK) {
      errors++;
      fprintf(stderr, "loadgen %u: request %s: outcome %d: %s %s\n", index, res.request_id,
              (int)oc, err, res.message);
      break;
    }
    lat_ms[requests++] = 1e3 * (res.first_block_s - res.submitted_s);
    samples += c.next_k;
    mismatched += c.mismatched;
    if (!res.complete || c.next_k != view[w].n_samples)
      lost += view[w].n_samples - (c.next_k < view[w].n_samples ? c.next_k : view[w].n_samples);
    if (c.mismatched || lost) {
      fprintf(stderr, "loadgen %u: request %s: %llu rows of %llu differ, %llu lost\n", index,
              res.request_id, (unsigned long long)c.mismatched,
              (unsigned long long)view[w].n_samples, (unsigned long long)lost);
      break;
    }
  }
  qsort(lat_ms, requests, sizeof *lat_ms, cmp_double);
  double p50 = requests ? lat_ms[(requests - 1) / 2] : NAN;
  double p99 = requests ? lat_ms[(size_t)((double)(requests - 1) * 0.99)] : NAN;
  double mx = requests ? lat_ms[requests - 1] : NAN;
  printf("loadgen %u: requests %llu, samples %llu, mismatched %llu, lost %llu, errors %llu, "
         "first_block_ms p50 %.2f p99 %.2f max %.2f\n",
         index, (unsigned long long)requests, (unsigned long long)samples,
         (unsigned long long)mismatched, (unsigned long long)lost, (unsigned long long)errors,
         p50, p99, mx);
  status = (requests > 0 && mismatched == 0 && lost == 0 && errors == 0) ? 0 : 1;
out:
  free(lat_ms);
  tsdc_session_close(&s);
  for (int w = 0; w < 2; w++)
    tsc_profile_args_free(&args[w]);
  return status;
}
