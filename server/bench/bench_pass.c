/* bench-pass: the daemon's prediction pass (tsd_predict_pass) on its worker
 * alone and shared with one pass helper, by size, as the daemon runs it
 * (the worker at nice +5, TSD_BATCH_NICE), over paper-1 at 10 kHz; the
 * medians say where the helpers pay (TSD_PASS_SHARED_MIN: this bench's own
 * pass.c shares at every size), then the daemon's 60 s at 10 kHz shared,
 * with its samples kept in wire blocks and without. Prints "name: VALUE
 * UNIT" lines. */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include "pass.h"

enum { REPS = 61 };

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

static void sleep_s(double s) {
  struct timespec ts = {(time_t)s, (long)((s - (double)(time_t)s) * 1e9)};
  nanosleep(&ts, NULL);
}

int main(void) {
  tsd_server *srv = calloc(1, sizeof *srv);
  tsd_request *r = calloc(1, sizeof *r);
  tsd_pass_job *job = tsd_pass_job_new();
  const tsk_robot robot = tsk_robot_default();
  tsk_diag d;
  if (!srv || !r || !job || tsk_model_init(&srv->model, &robot, &d) != TSK_OK ||
      tsd_pass_pool_start(srv, 1) != 0) {
    fprintf(stderr, "bench-pass: setup failed\n");
    return 1;
  }
  struct tsd_pass_pool *pool = srv->pass_pool;
  sleep_s(0.05); /* the helper is waiting for work */
  if (setpriority(PRIO_PROCESS, (id_t)syscall(SYS_gettid), 5) != 0)
    perror("bench-pass: setpriority");
  const double pi = 3.14159265358979323846;
  const tsk_harmonic hx = {-2e-3, 10.0, pi / 4}, hy = {4e-3, 10.0, -pi / 4},
                     ht = {3.0 * pi / 180.0, 10.0, 0.0};
  const uint64_t sizes[] = {250, 1000, 4000, 8000, 16000, 32000, 64000};
  printf("passes: %d of each, worker alone and shared alternating, median\n", REPS);
  for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
    double one[REPS], shared[REPS];
    r->rate_hz = 10000.0;
    r->n_samples = sizes[s];
    r->profile = (tsk_profile){.duration_s = (double)sizes[s] / r->rate_hz,
                               .ramp_s = 0.01,
                               .axis = {{0.0, &ht, 1}, {1e-3, &hx, 1}, {2e-3, &hy, 1}}};
    for (int i = 0; i < REPS; i++)
      for (int w = 0; w < 2; w++) {
        tsd_verdict v;
        srv->pass_pool = w ? pool : NULL;
        sleep_s(0.002); /* the helper idle again, as between requests */
        const double t0 = now_s();
        if (tsd_predict_pass(srv, r, NULL, NULL, job, &v) != 0) {
          fprintf(stderr, "bench-pass: the pass failed\n");
          return 1;
        }
        (w ? shared : one)[i] = 1e6 * (now_s() - t0);
      }
    qsort(one, REPS, sizeof one[0], cmp);
    qsort(shared, REPS, sizeof shared[0], cmp);
    printf("pass_us_%llu_one_thread: %.1f us\n", (unsigned long long)sizes[s], one[REPS / 2]);
    printf("pass_us_%llu_shared: %.1f us\n", (unsigned long long)sizes[s], shared[REPS / 2]);
  }
  /* The daemon's long prediction (60 s at 10 kHz) with its samples kept,
   * packed into wire blocks as delivery sends them: the pass plus the
   * writing of 72 MB (touched once before, as the daemon's kept memory),
   * beside the same pass keeping nothing, alternating; median of 11. */
  {
    enum { KEPT_REPS = 11 };
    const uint64_t n = 600000;
    double *packed = malloc((size_t)n * TSD_PACKED_DOUBLES * sizeof(double));
    if (!packed)
      return 1;
    memset(packed, 0, (size_t)n * TSD_PACKED_DOUBLES * sizeof(double)); /* touched */
    tsd_plan plan;
    tsd_plan_init(&plan, n, 200, 5000); /* the daemon's default block sizes */
    r->n_samples = n;
    r->profile.duration_s = (double)n / r->rate_hz;
    srv->pass_pool = pool;
    double kept[KEPT_REPS], bare[KEPT_REPS];
    for (int i = 0; i < KEPT_REPS; i++)
      for (int w = 0; w < 2; w++) {
        tsd_verdict v;
        sleep_s(0.002);
        const double t0 = now_s();
        if (tsd_predict_pass(srv, r, &plan, w ? packed : NULL, job, &v) != 0) {
          fprintf(stderr, "bench-pass: the long pass failed\n");
          return 1;
        }
        (w ? kept : bare)[i] = 1e3 * (now_s() - t0);
      }
    qsort(kept, KEPT_REPS, sizeof kept[0], cmp);
    qsort(bare, KEPT_REPS, sizeof bare[0], cmp);
    printf("pass_ms_600000_shared: %.2f ms (nothing kept)\n", bare[KEPT_REPS / 2]);
    printf("pass_ms_600000_kept_shared: %.2f ms (the samples packed into wire blocks)\n",
           kept[KEPT_REPS / 2]);
    free(packed);
  }
  srv->pass_pool = pool;
  tsd_pass_pool_stop(srv);
  tsd_pass_job_free(job);
  free(r);
  free(srv);
  return 0;
}
