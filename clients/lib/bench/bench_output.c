/*
 * bench-output: how fast the sample writers write, one "name: VALUE UNIT"
 * line each. 600 000 samples of paper-1 at 10 kHz (a 60 s profile),
 * predicted once, then written (in blocks of 4096, as predict writes
 * them) to files in a fresh directory under DIR
 * (default $TMPDIR or /tmp) by
 *   - csv: the CSV writer as predict uses it (tsc_sample_file: shortest
 *     round trip, rows formatted on two threads),
 *   - csv one_thread: the same rows by tsc_csv_write_samples, one thread,
 *   - hdf5: the HDF5 writer (tsc_sample_file, --format hdf5),
 *   - printf17g: the writer before it, one fprintf of 16 "%.17g" a row,
 * each through the stream buffer tsc_output gives a file; the four take
 * turns, three times, so that a load on the machine falls on each alike,
 * and each figure is its median (wall clock; the process's CPU time beside
 * it). Then the conversion alone, every value of the samples into one
 * buffer, by the CSV's converter (Dragonbox) and by std::to_chars, which
 * it replaced and writes the same text (median of 3 turns each, ns a value).
 *
 *   bench-output [--dir DIR] [--samples N]
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "trishake/client.h"
#include "client_internal.h"

static double clock_s(clockid_t id) {
  struct timespec ts;
  clock_gettime(id, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double now_s(void) { return clock_s(CLOCK_MONOTONIC); }

static int cmp_double(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The baseline: the CSV writer as it was (one fprintf per row). */
static int printf17g_rows(FILE *f, const tsk_sample *s, size_t n) {
  for (size_t i = 0; i < n; i++) {
    const tsk_sample *x = &s[i];
    if (fprintf(f,
                "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                "%.17g,%.17g,%.17g,%.17g\n",
                x->t_s, x->p[TSK_AXIS_X], x->p[TSK_AXIS_Y], x->p[TSK_AXIS_THETA], x->rho_m[0],
                x->rho_m[1], x->rho_m[2], x->rhodot_mps[0], x->rhodot_mps[1], x->rhodot_mps[2],
                x->rhoddot_mps2[0], x->rhoddot_mps2[1], x->rhoddot_mps2[2], x->tau_N[0],
                x->tau_N[1], x->tau_N[2]) < 0)
      return -1;
  }
  return 0;
}

/* ns a value to convert the 16 values of each sample with `conv`, text
 * to a scratch buffer (CPU time: the conversion never waits). */
static double convert_ns(size_t (*conv)(double, char *), const tsk_sample *s, size_t n) {
  char buf[TSC__SHORTEST_MAX];
  size_t total = 0;
  const double t0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
  for (size_t i = 0; i < n; i++) {
    double cols[16];
    tsc__sample_columns(&s[i], cols);
    for (int c = 0; c < 16; c++) total += conv(cols[c], buf);
  }
  const double dt = clock_s(CLOCK_PROCESS_CPUTIME_ID) - t0;
  return total > 0 ? 1e9 * dt / (16.0 * (double)n) : -1;
}

enum { WRITER_CSV, WRITER_CSV_ONE_THREAD, WRITER_HDF5, WRITER_PRINTF17G, N_WRITERS };

/* Samples a write, as predict writes them (cmd_predict.c). */
enum { BENCH_BLOCK = 4096 };

/* The rows of one block by a stream writer of one thread. */
static int one_thread_rows(int writer, FILE *f, const tsk_sample *s, size_t n) {
  return writer == WRITER_PRINTF17G ? printf17g_rows(f, s, n) : tsc_csv_write_samples(f, s, n);
}

/* Writes every sample with `writer` to `path` in blocks of BENCH_BLOCK
 * (as predict does); returns the seconds it took, or -1. */
static double write_all(int writer, const char *path, const tsk_sample *s, size_t n) {
  char err[512];
  const double t0 = now_s();
  tsc_sample_file sf;
  const tsc_format fmt = writer == WRITER_HDF5 ? TSC_FORMAT_HDF5 : TSC_FORMAT_CSV;
  if (tsc_sample_file_open(&sf, path, fmt, false, NULL, err, sizeof err) != TSC_EXIT_OK) {
    fprintf(stderr, "bench-output: %s\n", err);
    return -1;
  }
  const bool own_rows = writer == WRITER_PRINTF17G || writer == WRITER_CSV_ONE_THREAD;
  for (size_t i = 0; i < n; i += BENCH_BLOCK) {
    const size_t k = n - i < BENCH_BLOCK ? n - i : BENCH_BLOCK;
    const int rc = own_rows ? ((i == 0 && tsc_csv_write_header(sf.out.f) != 0) ||
                               one_thread_rows(writer, sf.out.f, s + i, k) != 0)
                            : tsc_sample_file_write(&sf, s + i, k);
    if (rc != 0) {
      tsc_sample_file_discard(&sf);
      fprintf(stderr, "bench-output: writing %s failed\n", path);
      return -1;
    }
  }
  if (tsc_sample_file_commit(&sf, NULL, err, sizeof err) != TSC_EXIT_OK) {
    fprintf(stderr, "bench-output: %s\n", err);
    return -1;
  }
  return now_s() - t0;
}

int main(int argc, char **argv) {
  const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
  size_t n = 600000;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--dir") && i + 1 < argc)
      base = argv[++i];
    else if (!strcmp(argv[i], "--samples") && i + 1 < argc)
      n = strtoul(argv[++i], NULL, 10);
    else {
      fprintf(stderr, "usage: bench-output [--dir DIR] [--samples N]\n");
      return 2;
    }
  }
  tsc_profile_args pa;
  tsc_profile_args_init(&pa);
  char err[256];
  tsc_profile_view v;
  tsk_model m;
  const tsk_robot r = tsk_robot_default();
  tsk_sample *s = malloc(n * sizeof *s);
  if (!s || tsc_profile_add_named(&pa, "paper-1", err, sizeof err) != TSC_EXIT_OK ||
      (pa.rate_hz = 10000, pa.duration_s = (double)n / 10000, pa.duration_given = true,
       tsc_profile_args_view(&pa, &v, err, sizeof err) != TSC_EXIT_OK) ||
      tsk_model_init(&m, &r, NULL) != TSK_OK) {
    fprintf(stderr, "bench-output: setting up: %s\n", err);
    return 1;
  }
  tsk_summary sum;
  tsk_summary_init(&sum);
  if (tsk_predict_block(&m, &v.profile, v.rate_hz, 0, n, s, &sum, NULL) != TSK_OK) {
    fprintf(stderr, "bench-output: the prediction failed\n");
    return 1;
  }
  char dir[4096];
  snprintf(dir, sizeof dir, "%s/bench-output.XXXXXX", base);
  if (!mkdtemp(dir)) {
    perror("bench-output: mkdtemp");
    return 1;
  }
  static const char *const names[N_WRITERS] = {
      "csv_write_samples_per_s", "csv_write_samples_per_s_one_thread",
      "hdf5_write_samples_per_s", "printf17g_write_samples_per_s"};
  static const char *const files[N_WRITERS] = {"out.csv", "out1.csv", "out.h5", "out17g.csv"};
  enum { RUNS = 3 };
  double wall[N_WRITERS][RUNS], cpu[N_WRITERS][RUNS], rate[N_WRITERS];
  long bytes[N_WRITERS] = {-1, -1, -1, -1};
  int status = 0;
  for (int k = 0; k < RUNS && status == 0; k++)
    for (int w = 0; w < N_WRITERS && status == 0; w++) {
      char path[4200];
      snprintf(path, sizeof path, "%s/%s", dir, files[w]);
      const double c0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
      if ((wall[w][k] = write_all(w, path, s, n)) < 0) status = 1;
      cpu[w][k] = clock_s(CLOCK_PROCESS_CPUTIME_ID) - c0;
      FILE *f = fopen(path, "rb");
      if (f && fseek(f, 0, SEEK_END) == 0) bytes[w] = ftell(f);
      if (f) fclose(f);
      remove(path);
    }
  for (int w = 0; w < N_WRITERS && status == 0; w++) {
    qsort(wall[w], RUNS, sizeof wall[w][0], cmp_double);
    qsort(cpu[w], RUNS, sizeof cpu[w][0], cmp_double);
    rate[w] = (double)n / wall[w][RUNS / 2];
    printf("%s: %.0f samples/s (%zu samples in %.3f s, CPU %.3f s, %.1f MB; "
           "median of %d)\n",
           names[w], rate[w], n, wall[w][RUNS / 2], cpu[w][RUNS / 2], (double)bytes[w] / 1e6,
           RUNS);
  }
  if (status == 0)
    printf("csv_speedup_over_printf17g: %.2f x\n", rate[WRITER_CSV] / rate[WRITER_PRINTF17G]);
  double conv[2][RUNS];
  for (int k = 0; k < RUNS && status == 0; k++) {
    conv[0][k] = convert_ns(tsc__shortest, s, n);
    conv[1][k] = convert_ns(tsc__shortest_reference, s, n);
  }
  if (status == 0) {
    qsort(conv[0], RUNS, sizeof conv[0][0], cmp_double);
    qsort(conv[1], RUNS, sizeof conv[1][0], cmp_double);
    printf("convert_ns_per_value: dragonbox %.1f ns, std::to_chars %.1f ns (%zu values, CPU; "
           "median of %d)\n",
           conv[0][RUNS / 2], conv[1][RUNS / 2], 16 * n, RUNS);
  }
  rmdir(dir);
  free(s);
  tsc_profile_args_free(&pa);
  return status;
}
