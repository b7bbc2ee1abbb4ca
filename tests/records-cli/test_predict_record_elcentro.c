/* trishake predict --record on the shared El Centro record (read in place):
 * a complete CSV over the record's length, at rest at both ends, scaled by
 * --scale auto so that every limit is kept and the bounding one (stroke)
 * reaches (1 - margin) of its limit. */
#include "rcli_test.h"

static void predict_elcentro(const char *margin, double m, int rate_hz) {
  char *dir = cli_tmpdir();
  char *out = cli_path(dir, "elc.csv");
  char rate[16];
  snprintf(rate, sizeof rate, "%d", rate_hz);
  const char *args[] = {"predict", "--record", RCLI_ELC_PATH, "--margin", margin, "--rate", rate,
                        NULL};
  rcli_csv csv;
  cli_result run;
  rcli_predict(args, out, TSC_EXIT_OK, &csv, &run);
  /* 4000 samples at 0.01 s: 39.99 s, so round(39.99 rate) rows. */
  assert_int_equal(csv.rows, (size_t)(39.99 * rate_hz + 0.5));
  assert_close(RCLI_AT(&csv, csv.rows - 1, RCLI_T), (double)(csv.rows - 1) / rate_hz, 1e-12);
  rcli_assert_rest_at_ends(&csv);
  rcli_assert_fitted(&csv, m);
  assert_non_null(strstr(run.err, "bounded by stroke"));
  assert_non_null(strstr(run.err, "limits: all respected"));
  assert_true(rcli_reported_scale(run.err) < 1.0);
  rcli_csv_free(&csv);
  cli_result_free(&run);
  assert_int_equal(remove(out), 0);
  assert_int_equal(rmdir(dir), 0);
  free(out);
  free(dir);
}

static void test_default_margin(void **state) {
  (void)state;
  predict_elcentro("0.1", 0.1, 1000);
}

static void test_wider_margin_higher_rate(void **state) {
  (void)state;
  predict_elcentro("0.25", 0.25, 2000);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_default_margin),
      cmocka_unit_test(test_wider_margin_higher_rate),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
