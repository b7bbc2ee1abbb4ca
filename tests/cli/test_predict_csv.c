/* trishake predict writes the CSV: exact header, round(duration * rate)
 * rows at t = k / rate, pose columns equal to the profile's formula. */
#include "tsc_test.h"
#include "cli_run.h"
#include "trishake/client.h"

#include <math.h>

enum { NCOLS = 16, COL_T = 0, COL_X = 1, COL_Y = 2, COL_THETA = 3 };

static const char header[] =
    "t_s,x_m,y_m,theta_rad,rho1_m,rho2_m,rho3_m,rhodot1_mps,rhodot2_mps,rhodot3_mps,"
    "rhoddot1_mps2,rhoddot2_mps2,rhoddot3_mps2,tau1_N,tau2_N,tau3_N\n";

/* Runs predict (CSV on stdout), expects success; returns rows and values. */
static size_t predict(const char *const args[], double **v) {
  cli_result r;
  cli_run(args, &r);
  if (r.status != 0) print_error("stderr: %s\n", r.err);
  assert_int_equal(r.status, 0);
  assert_non_null(strstr(r.err, "limits: all respected"));
  size_t rows = cli_parse_csv(r.out, header, NCOLS, v);
  cli_result_free(&r);
  return rows;
}

static void test_paper_1(void **state) {
  (void)state;
  const char *const args[] = {"predict", "--profile", "paper-1", NULL};
  double *v;
  size_t rows = predict(args, &v);
  assert_int_equal(rows, 600); /* round(0.6 s * 1000 Hz) */

  /* the first row, t = 0: x = 1 - 2 sin(pi/4) mm, y = 2 + 4 sin(-pi/4) mm, theta = 0 */
  assert_true(v[COL_T] == 0.0);
  assert_close(v[COL_X], (1.0 - 2.0 * sin(TSC_TEST_PI / 4)) * 1e-3, 1e-15);
  assert_close(v[COL_Y], (2.0 + 4.0 * sin(-TSC_TEST_PI / 4)) * 1e-3, 1e-15);
  assert_close(v[COL_THETA], 0.0, 1e-15);

  /* every row: t = k / rate and the pose of eq. 33 */
  for (size_t k = 0; k < rows; k++) {
    const double *row = &v[k * NCOLS];
    const double t = (double)k / 1000.0;
    assert_true(row[COL_T] == t);
    assert_close(row[COL_X], (-2.0 * sin(20 * TSC_TEST_PI * t + TSC_TEST_PI / 4) + 1.0) * 1e-3,
                 1e-15);
    assert_close(row[COL_Y], (4.0 * sin(20 * TSC_TEST_PI * t - TSC_TEST_PI / 4) + 2.0) * 1e-3,
                 1e-15);
    assert_close(row[COL_THETA], 3.0 * TSC_TEST_PI / 180 * sin(20 * TSC_TEST_PI * t), 1e-15);
    /* every other column is a finite number */
    for (int c = 4; c < NCOLS; c++)
      assert_true(isfinite(row[c]));
  }
  free(v);
}

static void test_paper_2_theta(void **state) {
  (void)state;
  const char *const args[] = {"predict", "--profile", "paper-2", "--out", "-", NULL};
  double *v;
  size_t rows = predict(args, &v);
  assert_int_equal(rows, 600);
  for (size_t k = 0; k < rows; k++) {
    const double t = (double)k / 1000.0;
    assert_close(v[k * NCOLS + COL_THETA], 3.0 * TSC_TEST_PI / 180 * sin(10 * TSC_TEST_PI * t),
                 1e-15);
  }
  free(v);
}

/* Row counts follow round(duration * rate), halves rounding up. */
static void test_row_counts(void **state) {
  (void)state;
  static const struct {
    const char *rate, *duration;
    size_t rows;
  } cases[] = {{"2000", "0.25", 500}, {"300", "0.25", 75}, {"4", "0.625", 3}};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const char *const args[] = {
        "predict", "--x", "1:2", "--rate", cases[i].rate, "--duration", cases[i].duration, NULL};
    double *v;
    assert_int_equal(predict(args, &v), cases[i].rows);
    for (size_t k = 0; k < cases[i].rows; k++)
      assert_true(v[k * NCOLS + COL_T] == (double)k / atof(cases[i].rate));
    free(v);
  }
}

/* SPECs in mm and degrees become SI columns; offsets add; --x adds to a
 * named profile. */
static void test_specs_in_si(void **state) {
  (void)state;
  const char *const args[] = {"predict", "--x",      "1:5:90:0.5", "--x", "0:0:0:0.25",
                              "--theta", "2:1:0:-1", "--duration", "0.1", NULL};
  double *v;
  size_t rows = predict(args, &v);
  assert_int_equal(rows, 100);
  for (size_t k = 0; k < rows; k++) {
    const double t = (double)k / 1000.0, *row = &v[k * NCOLS];
    assert_close(row[COL_X], 1e-3 * sin(10 * TSC_TEST_PI * t + TSC_TEST_PI / 2) + 0.75e-3, 1e-15);
    assert_true(row[COL_Y] == 0.0);
    assert_close(row[COL_THETA], (2.0 * sin(2 * TSC_TEST_PI * t) - 1.0) * TSC_TEST_PI / 180, 1e-15);
  }
  free(v);

  const char *const both[] = {"predict", "--profile", "paper-1", "--y", "1:20", NULL};
  rows = predict(both, &v);
  for (size_t k = 0; k < rows; k++) {
    const double t = (double)k / 1000.0;
    assert_close(
        v[k * NCOLS + COL_Y],
        (4.0 * sin(20 * TSC_TEST_PI * t - TSC_TEST_PI / 4) + 2.0 + sin(40 * TSC_TEST_PI * t)) *
            1e-3,
        1e-15);
  }
  free(v);
}

/* --out FILE: the same CSV as stdout, and no FILE.tmp left behind. */
static void test_out_file(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  char *file = cli_path(dir, "p1.csv"), *tmp = cli_path(dir, "p1.csv.tmp");
  const char *const to_file[] = {"predict", "--profile", "paper-1", "--out", file, NULL};
  cli_result r;
  cli_run(to_file, &r);
  assert_int_equal(r.status, 0);
  assert_int_equal(r.out_len, 0);
  cli_result_free(&r);
  const char *const to_stdout[] = {"predict", "--profile", "paper-1", NULL};
  cli_run(to_stdout, &r);
  size_t len;
  char *text = cli_read_file(file, &len);
  assert_non_null(text);
  assert_int_equal(len, r.out_len);
  assert_memory_equal(text, r.out, len);
  assert_false(cli_exists(tmp));
  free(text);
  cli_result_free(&r);
  assert_int_equal(remove(file), 0);
  assert_int_equal(rmdir(dir), 0);
  free(file);
  free(tmp);
  free(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_paper_1),    cmocka_unit_test(test_paper_2_theta),
      cmocka_unit_test(test_row_counts), cmocka_unit_test(test_specs_in_si),
      cmocka_unit_test(test_out_file),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
