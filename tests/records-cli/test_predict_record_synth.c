/* trishake predict --record on a synthetic record made at test time
 * (trishake synth): complete, at rest at both ends, fitted to (1 - margin)
 * of the bounding limit; --lambda shortens it by sqrt(lambda); harmonics
 * with a ramp add to it and the fit still holds. */
#include "rcli_test.h"

typedef struct fixture {
  char *dir, *at2, *out;
} fixture;

static int setup(void **state) {
  static fixture f;
  f.dir = cli_tmpdir();
  f.at2 = cli_path(f.dir, "kt.AT2");
  f.out = cli_path(f.dir, "kt.csv");
  const char *args[] = {"synth", "--seed", "11", "--duration", "8", "--pga", "4", NULL};
  rcli_synth(args, f.at2);
  *state = &f;
  return 0;
}

static int teardown(void **state) {
  fixture *f = *state;
  (void)remove(f->out);
  assert_int_equal(remove(f->at2), 0);
  assert_int_equal(rmdir(f->dir), 0);
  free(f->out);
  free(f->at2);
  free(f->dir);
  return 0;
}

static void check(fixture *f, const char *const args[], size_t rows, double margin, bool rest) {
  rcli_csv csv;
  cli_result run;
  rcli_predict(args, f->out, TSC_EXIT_OK, &csv, &run);
  assert_int_equal(csv.rows, rows);
  if (rest) rcli_assert_rest_at_ends(&csv);
  rcli_assert_fitted(&csv, margin);
  assert_non_null(strstr(run.err, "(auto, margin"));
  rcli_csv_free(&csv);
  cli_result_free(&run);
}

static void test_record_alone(void **state) {
  fixture *f = *state;
  const char *args[] = {"predict", "--record", f->at2, NULL};
  check(f, args, 8000, 0.1, true);
}

static void test_lambda_and_margin(void **state) {
  fixture *f = *state;
  /* 1:4 similitude: time x 0.5, so 4 s at 1 kHz. */
  const char *args[] = {"predict", "--record", f->at2, "--lambda", "0.25", "--margin", "0.3",
                        "--corner-hz", "0.2", NULL};
  check(f, args, 4000, 0.3, true);
}

static void test_with_harmonics(void **state) {
  fixture *f = *state;
  const char *args[] = {"predict", "--record", f->at2, "--y", "1:2", "--theta", "0.1:3",
                        "--ramp", "0.5", "--rate", "2000", NULL};
  check(f, args, 16000, 0.1, true);
}

static void test_given_duration(void **state) {
  fixture *f = *state;
  /* Past the record's end the motion holds at rest. */
  const char *args[] = {"predict", "--record", f->at2, "--duration", "9", NULL};
  check(f, args, 9000, 0.1, true);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_record_alone),
      cmocka_unit_test(test_lambda_and_margin),
      cmocka_unit_test(test_with_harmonics),
      cmocka_unit_test(test_given_duration),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
