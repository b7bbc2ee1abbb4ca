/* tsk_predict_columns writes the wire's columns with the doubles that
 * tsk_predict_block writes as rows, cut into blocks anywhere, with the same
 * summary and the same error at the same sample (samples before it filled,
 * none after). */
#include <stdlib.h>
#include <string.h>

#include "model_test_util.h"

enum { N = 20000 };
static tsk_sample rows[N];
static double col[5][3 * N];

/* A quiet NaN with a payload of its own: what neither call wrote. */
static double unwritten(void) {
  const uint64_t bits = 0x7ff8deadbeef0001ull;
  double d;
  memcpy(&d, &bits, sizeof d);
  return d;
}

static void clear(void) {
  const double u = unwritten();
  for (size_t k = 0; k < N; k++) {
    double *f[5] = {rows[k].p, rows[k].rho_m, rows[k].rhodot_mps, rows[k].rhoddot_mps2,
                    rows[k].tau_N};
    for (int q = 0; q < 5; q++)
      for (int j = 0; j < 3; j++) f[q][j] = col[q][3 * k + j] = u;
  }
}

/* Rows in blocks of 999 and columns in random blocks of 1 .. 3000 from
 * sample k0 on, until the end or the first error; both compared. */
static void compare(const char *what, const tsk_model *m, const tsk_profile *pr, double rate,
                    uint64_t k0) {
  clear();
  tsk_summary sr, sc;
  tsk_summary_init(&sr);
  tsk_summary_init(&sc);
  tsk_diag dr = {{0}}, dc = {{0}};
  int er = TSK_OK, ec = TSK_OK;
  for (size_t k = 0; k < N && !er; k += 999)
    er = tsk_predict_block(m, pr, rate, k0 + k, N - k < 999 ? N - k : 999, rows + k, &sr, &dr);
  for (size_t k = 0, c; k < N && !ec; k += c) {
    c = 1 + (size_t)rand() % 3000;
    if (c > N - k) c = N - k;
    const tsk_columns out = {col[0] + 3 * k, col[1] + 3 * k, col[2] + 3 * k, col[3] + 3 * k,
                             col[4] + 3 * k};
    ec = tsk_predict_columns(m, pr, rate, k0 + k, c, &out, &sc, &dc);
  }
  assert_int_equal(er, ec);
  assert_string_equal(dr.msg, dc.msg);
  assert_memory_equal(&sr, &sc, sizeof sr);
  size_t filled = 0;
  for (size_t k = 0; k < N; k++) {
    const double *f[5] = {rows[k].p, rows[k].rho_m, rows[k].rhodot_mps, rows[k].rhoddot_mps2,
                          rows[k].tau_N};
    for (int q = 0; q < 5; q++)
      if (memcmp(f[q], &col[q][3 * k], 3 * sizeof(double)) != 0)
        fail_msg("%s, k0 %llu: sample %zu, column %d differs from the row", what,
                 (unsigned long long)k0, k, q);
    double u = unwritten();
    filled += memcmp(&rows[k].rho_m[0], &u, sizeof u) != 0;
  }
  if (er == TSK_OK) assert_int_equal(filled, N);
  print_message("%-20s k0 %-10llu %5zu samples written, %d violations, %s\n", what,
                (unsigned long long)k0, filled, sr.n_violated, tsk_err_name(er));
}

static void paper_and_past_limits(void **state) {
  (void)state;
  tsk_model m;
  default_model(&m);
  srand(11);
  /* paper-2; its x beyond the stroke (violations on the summary's slow
   * path); out of reach (an error part way) */
  const double amps[3] = {-2e-3, 9e-3, 0.2};
  const uint64_t starts[] = {0, 1, 255, 257, 123457};
  for (int a = 0; a < 3; a++) {
    paper_profile pp;
    paper_profile_make(&pp, 2, 3.0, 0.2);
    pp.x.amp = amps[a];
    for (size_t s = 0; s < (a == 2 ? 1 : sizeof starts / sizeof starts[0]); s++)
      compare(a == 0 ? "paper-2" : a == 1 ? "beyond the stroke" : "out of reach", &m,
              &pp.profile, 10000.0, starts[s]);
  }
}

/* Random profiles near the workspace's edge, some failing. */
static void random_near_the_edge(void **state) {
  (void)state;
  tsk_model m;
  default_model(&m);
  srand(5);
  for (int trial = 0; trial < 16; trial++) {
    tsk_harmonic h[3][3];
    tsk_profile pr = {.duration_s = 10.0, .ramp_s = trial % 2 ? 0.1 : 0.0};
    for (int a = 0; a < 3; a++) {
      const double big = (a == 0 ? 0.8 : 0.1) * (0.2 + trial / 16.0);
      for (int i = 0; i < 3; i++)
        h[a][i] = (tsk_harmonic){big * rand() / RAND_MAX / 3, 0.5 + 40.0 * rand() / RAND_MAX,
                                 6.0 * rand() / RAND_MAX};
      pr.axis[a] = (tsk_axis){big * (rand() / (double)RAND_MAX - 0.5) / 2, h[a], 3};
    }
    compare("random", &m, &pr, 2000.0, 0);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(paper_and_past_limits),
      cmocka_unit_test(random_near_the_edge),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
