/* SPEC = AMP:FREQ_HZ[:PHASE_DEG[:OFFSET]]: every good form and every bad one. */
#include "tsc_test.h"
#include "trishake/client.h"

static void test_good_forms(void **state) {
  (void)state;
  tsk_harmonic h;
  double off = 99.0;
  char err[160] = "";

  /* two fields: mm -> m, no phase, no offset */
  assert_int_equal(tsc_spec_parse(TSK_AXIS_X, "2:10", &h, &off, err, sizeof err), TSC_EXIT_OK);
  assert_close(h.amp, 2e-3, 1e-18);
  assert_true(h.freq_hz == 10.0);
  assert_true(h.phase_rad == 0.0);
  assert_true(off == 0.0);

  /* four fields, negative amplitude and offset, y in mm */
  assert_int_equal(tsc_spec_parse(TSK_AXIS_Y, "-4:2.5:-45:1.5", &h, &off, err, sizeof err),
                   TSC_EXIT_OK);
  assert_close(h.amp, -4e-3, 1e-18);
  assert_true(h.freq_hz == 2.5);
  assert_close(h.phase_rad, -TSC_TEST_PI / 4.0, 1e-15);
  assert_close(off, 1.5e-3, 1e-18);

  /* theta: amplitude and offset in degrees -> rad; exponent notation */
  assert_int_equal(tsc_spec_parse(TSK_AXIS_THETA, "3:1e1:90:-0.5", &h, &off, err, sizeof err),
                   TSC_EXIT_OK);
  assert_close(h.amp, 3.0 * TSC_TEST_PI / 180.0, 1e-15);
  assert_true(h.freq_hz == 10.0);
  assert_close(h.phase_rad, TSC_TEST_PI / 2.0, 1e-15);
  assert_close(off, -0.5 * TSC_TEST_PI / 180.0, 1e-15);

  /* three fields; zero frequency (a constant) is allowed */
  assert_int_equal(tsc_spec_parse(TSK_AXIS_X, "+1:0:30", &h, &off, err, sizeof err), TSC_EXIT_OK);
  assert_true(h.freq_hz == 0.0);
  assert_true(off == 0.0);
}

typedef struct bad_spec {
  const char *spec;
  const char *err; /* the exact message */
} bad_spec;

static const bad_spec bad[] = {
    {"", "AMP: empty"},
    {"2", "needs at least AMP:FREQ_HZ"},
    {":10", "AMP: empty"},
    {"2:", "FREQ_HZ: empty"},
    {"2::30", "FREQ_HZ: empty"},
    {"2:10:", "PHASE_DEG: empty"},
    {"2:10:30:", "OFFSET: empty"},
    {"2:10:30:1:5", "too many fields: at most AMP:FREQ_HZ:PHASE_DEG:OFFSET"},
    {"2:10:30:1:", "too many fields: at most AMP:FREQ_HZ:PHASE_DEG:OFFSET"},
    {"abc:10", "AMP: not a number: 'abc'"},
    {"2:10Hz", "FREQ_HZ: not a number: '10Hz'"},
    {"2:10:x", "PHASE_DEG: not a number: 'x'"},
    {"2:10:0:1mm", "OFFSET: not a number: '1mm'"},
    {" 2:10", "AMP: not a number: ' 2'"},
    {"2 :10", "AMP: not a number: '2 '"},
    {"2:1e", "FREQ_HZ: not a number: '1e'"},
    {"nan:10", "AMP: must be finite, got 'nan'"},
    {"2:inf", "FREQ_HZ: must be finite, got 'inf'"},
    {"2:10:NAN", "PHASE_DEG: must be finite, got 'NAN'"},
    {"1e999:10", "AMP: must be finite, got '1e999'"},
    {"2:-10", "FREQ_HZ: must be >= 0, got -10"},
};

static void test_bad_forms(void **state) {
  (void)state;
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    tsk_harmonic h = {7.0, 7.0, 7.0};
    double off = 7.0;
    char err[160] = "";
    int st = tsc_spec_parse(TSK_AXIS_X, bad[i].spec, &h, &off, err, sizeof err);
    if (st != TSC_EXIT_USAGE || strcmp(err, bad[i].err) != 0) {
      print_error("SPEC '%s': status %d, \"%s\"; want \"%s\"\n", bad[i].spec, st, err, bad[i].err);
      fail();
    }
    /* nothing stored on failure */
    assert_true(h.amp == 7.0 && h.freq_hz == 7.0 && h.phase_rad == 7.0 && off == 7.0);
  }
}

static void test_bad_axis(void **state) {
  (void)state;
  tsk_harmonic h;
  double off;
  char err[160];
  assert_int_equal(tsc_spec_parse(3, "1:1", &h, &off, err, sizeof err), TSC_EXIT_USAGE);
  assert_int_equal(tsc_spec_parse(TSK_AXIS_X, NULL, &h, &off, err, sizeof err), TSC_EXIT_USAGE);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_good_forms),
      cmocka_unit_test(test_bad_forms),
      cmocka_unit_test(test_bad_axis),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
