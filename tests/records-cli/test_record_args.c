/* The record option group: defaults, every option, and the errors (one
 * line naming the option); the view of a record alone and its default
 * duration. */
#include "tsc_test.h"
#include "trishake/client_record.h"

static void test_defaults(void **state) {
  (void)state;
  tsc_record_args a;
  tsc_record_args_init(&a);
  assert_null(a.path);
  assert_int_equal(a.axis, TSK_AXIS_X);
  assert_true(a.corner_hz == 0.1 && a.lambda == 1.0 && a.margin == 0.1);
  assert_true(a.scale_auto);
  assert_true(tsc_record_is_opt(TSC_OPT_RECORD) && tsc_record_is_opt(TSC_OPT_MARGIN));
  assert_false(tsc_record_is_opt(TSC_OPT_RATE) || tsc_record_is_opt(TSC_OPT_RECORD_END));
}

static void test_each_option(void **state) {
  (void)state;
  tsc_record_args a;
  tsc_record_args_init(&a);
  char err[256];
  assert_int_equal(tsc_record_opt(&a, TSC_OPT_RECORD, "r.AT2", err, sizeof err), TSC_EXIT_OK);
  assert_int_equal(tsc_record_opt(&a, TSC_OPT_RECORD_AXIS, "theta", err, sizeof err), 0);
  assert_int_equal(tsc_record_opt(&a, TSC_OPT_CORNER_HZ, "0.05", err, sizeof err), 0);
  assert_int_equal(tsc_record_opt(&a, TSC_OPT_LAMBDA, "0.1", err, sizeof err), 0);
  assert_int_equal(tsc_record_opt(&a, TSC_OPT_SCALE, "0.5", err, sizeof err), 0);
  assert_int_equal(tsc_record_opt(&a, TSC_OPT_MARGIN, "0", err, sizeof err), 0);
  assert_string_equal(a.path, "r.AT2");
  assert_int_equal(a.axis, TSK_AXIS_THETA);
  assert_true(a.corner_hz == 0.05 && a.lambda == 0.1 && a.margin == 0.0);
  assert_false(a.scale_auto);
  assert_true(a.scale == 0.5);
  assert_int_equal(tsc_record_opt(&a, TSC_OPT_SCALE, "auto", err, sizeof err), 0);
  assert_true(a.scale_auto);
}

static void test_errors(void **state) {
  (void)state;
  static const struct {
    int id;
    const char *arg, *msg;
  } cases[] = {
      {TSC_OPT_RECORD, "", "--record: needs a file name"},
      {TSC_OPT_RECORD_AXIS, "X", "--record-axis: must be x, y or theta, got 'X'"},
      {TSC_OPT_CORNER_HZ, "-1", "--corner-hz: must be finite and > 0, got '-1'"},
      {TSC_OPT_LAMBDA, "inf", "--lambda: must be finite and > 0, got 'inf'"},
      {TSC_OPT_SCALE, "1x", "--scale: not a number: '1x'"},
      {TSC_OPT_MARGIN, "1.5", "--margin: must be below 1, got '1.5'"},
      {TSC_OPT_RATE, "1", "option id 260 is not a record option"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    tsc_record_args a;
    tsc_record_args_init(&a);
    char err[256] = "";
    assert_int_equal(tsc_record_opt(&a, cases[i].id, cases[i].arg, err, sizeof err),
                     TSC_EXIT_USAGE);
    assert_string_equal(err, cases[i].msg);
  }
}

static void test_view_of_a_record(void **state) {
  (void)state;
  tsc_profile_args pa;
  tsc_profile_args_init(&pa);
  tsr_record *rec = NULL;
  assert_int_equal(tsr_record_create(501, 0.01, TSR_DISPLACEMENT, 1u << TSK_AXIS_X, &rec, NULL),
                   TSR_OK);
  tsc_profile_view v;
  char err[256];
  /* A record alone is motion enough; its 5 s are the default duration. */
  assert_int_equal(tsc_record_view(&pa, rec, &v, err, sizeof err), TSC_EXIT_OK);
  assert_true(v.profile.duration_s == 5.0);
  assert_int_equal(v.n_samples, 5000);
  assert_int_equal(tsc_profile_opt(&pa, TSC_OPT_DURATION, "2", err, sizeof err), TSC_EXIT_OK);
  assert_int_equal(tsc_record_view(&pa, rec, &v, err, sizeof err), TSC_EXIT_OK);
  assert_int_equal(v.n_samples, 2000);
  /* Without a record the profile options' own rule holds. */
  assert_int_equal(tsc_record_view(&pa, NULL, &v, err, sizeof err), TSC_EXIT_USAGE);
  assert_string_equal(err, "no motion: give --profile, --x, --y or --theta");
  tsr_record_free(rec);
  tsc_profile_args_free(&pa);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_defaults),
      cmocka_unit_test(test_each_option),
      cmocka_unit_test(test_errors),
      cmocka_unit_test(test_view_of_a_record),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
