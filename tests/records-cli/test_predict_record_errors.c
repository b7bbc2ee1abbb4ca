/* Bad records and record options: one line "trishake predict: ..." on
 * stderr (for a malformed file the reader's "FILE:LINE: what"), no CSV, and
 * exit 2 (bad input) or 1 (the file cannot be opened). */
#include "rcli_test.h"

static const char bad_at2[] = "PEER NGA STRONG MOTION DATABASE RECORD\n"
                              "TEST RECORD\n"
                              "ACCELERATION TIME HISTORY IN UNITS OF G\n"
                              "6    0.0100    NPTS, DT\n"
                              "  0.1E-02  0.2E-02  0.3E-02\n"
                              "\n"
                              "  0.4E-02  0.5x3E-02  0.6E-02\n";

static const char bad_csv[] = "t_s,x_mps2\n"
                              "0,0.1\n"
                              "0.01,abc\n"
                              "0.02,0.3\n";

static const char short_at2[] = "PEER\nTEST\nACCELERATION TIME HISTORY IN UNITS OF G\n"
                                "5    0.0100    NPTS, DT\n  0.1E-02  0.2E-02\n";

static void expect(const char *const args[], int status, const char *part) {
  cli_result r;
  cli_run(args, &r);
  if (r.status != status) {
    print_error("exit %d, want %d: %s\n", r.status, status, r.err);
    fail();
  }
  assert_string_equal(r.out, "");
  cli_assert_one_line(r.err, "trishake predict: ", part);
  cli_result_free(&r);
}

static void test_bad_files(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  char *at2 = cli_path(dir, "bad.AT2"), *csv = cli_path(dir, "bad.csv");
  char *shrt = cli_path(dir, "short.AT2"), *missing = cli_path(dir, "missing.AT2");
  cli_write_file(at2, bad_at2);
  cli_write_file(csv, bad_csv);
  cli_write_file(shrt, short_at2);
  char want[512];

  snprintf(want, sizeof want, "%s:7: ", at2);
  const char *a1[] = {"predict", "--record", at2, NULL};
  expect(a1, TSC_EXIT_USAGE, want);

  snprintf(want, sizeof want, "%s:3: ", csv);
  const char *a2[] = {"predict", "--record", csv, NULL};
  expect(a2, TSC_EXIT_USAGE, want);

  snprintf(want, sizeof want, "%s:", shrt);
  const char *a3[] = {"predict", "--record", shrt, NULL};
  expect(a3, TSC_EXIT_USAGE, want);

  const char *a4[] = {"predict", "--record", missing, NULL};
  expect(a4, TSC_EXIT_ERROR, missing);

  assert_int_equal(remove(at2), 0);
  assert_int_equal(remove(csv), 0);
  assert_int_equal(remove(shrt), 0);
  assert_int_equal(rmdir(dir), 0);
  free(dir);
  free(at2);
  free(csv);
  free(shrt);
  free(missing);
}

static void test_bad_options(void **state) {
  (void)state;
  static const struct {
    const char *opt, *value, *part;
  } cases[] = {
      {"--record-axis", "z", "--record-axis: must be x, y or theta, got 'z'"},
      {"--scale", "0", "--scale: must be finite and > 0"},
      {"--scale", "fit", "--scale: not a number: 'fit'"},
      {"--margin", "1", "--margin: must be below 1"},
      {"--margin", "-0.1", "--margin: must be finite and >= 0"},
      {"--lambda", "0", "--lambda: must be finite and > 0"},
      {"--corner-hz", "0", "--corner-hz: must be finite and > 0"},
      /* The record is at 100 Hz: the corner must stay below 25 Hz. */
      {"--corner-hz", "40", "corner_hz must be > 0 and < 25"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const char *args[] = {"predict", "--record", RCLI_ELC_PATH, cases[i].opt, cases[i].value, NULL};
    expect(args, TSC_EXIT_USAGE, cases[i].part);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_bad_files),
      cmocka_unit_test(test_bad_options),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
