/* The AT2 trishake synth writes reads back with the records reader: the
 * asked-for length, spacing and peak ground acceleration; stdout works as
 * the output; bad options are refused with exit 2. */
#include "rcli_test.h"

#include <math.h>

#include "trishake/records.h"

static void test_reads_back(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  char *path = cli_path(dir, "k.AT2");
  const char *args[] = {"synth", "--seed", "5", "--duration", "4", "--dt", "0.01", "--pga",
                        "2.5", "--omega-g", "20", "--zeta-g", "0.4", "--envelope", "jennings",
                        NULL};
  rcli_synth(args, path);
  tsr_record *rec = NULL;
  tsk_diag diag = {{0}};
  if (tsr_read_at2(path, TSK_AXIS_X, &rec, &diag) != TSR_OK) fail_msg("%s", diag.msg);
  assert_int_equal(rec->kind, TSR_ACCELERATION);
  assert_int_equal(rec->n, 401);
  assert_close(rec->dt_s, 0.01, 1e-15);
  /* 8 significant digits in g. */
  assert_close(tsr_record_peak(rec, TSK_AXIS_X), 2.5, 2.5e-7);
  assert_non_null(strstr(rec->name, "kanai-tajimi"));
  assert_non_null(strstr(rec->name, "seed=5"));
  tsr_record_free(rec);
  assert_int_equal(remove(path), 0);
  assert_int_equal(rmdir(dir), 0);
  free(path);
  free(dir);
}

static void test_stdout(void **state) {
  (void)state;
  const char *args[] = {"synth", "--duration", "1", NULL};
  cli_result r;
  cli_run(args, &r);
  assert_int_equal(r.status, 0);
  assert_non_null(strstr(r.out, "ACCELERATION TIME SERIES IN UNITS OF G\nNPTS= 201,"));
  cli_result_free(&r);
}

static void test_bad_options(void **state) {
  (void)state;
  static const struct {
    const char *args[6];
    const char *part;
  } cases[] = {
      {{"synth", "--seed", "-1", NULL}, "--seed: must be a non-negative integer"},
      {{"synth", "--seed", "1x", NULL}, "--seed: must be a non-negative integer"},
      {{"synth", "--dt", "0", NULL}, "--dt: must be finite and > 0"},
      {{"synth", "--pga", "1", "--pga-g", "0.1", NULL}, "give one of --pga and --pga-g"},
      {{"synth", "--envelope", "boxcar", NULL}, "--envelope: must be saragoni-hart"},
      {{"synth", "--zeta-g", "nan", NULL}, "--zeta-g: must be finite and > 0"},
      {{"synth", "--duration", "1e9", NULL}, "synth"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    cli_result r;
    cli_run(cases[i].args, &r);
    assert_int_equal(r.status, TSC_EXIT_USAGE);
    assert_string_equal(r.out, "");
    cli_assert_one_line(r.err, "trishake synth: ", cases[i].part);
    cli_result_free(&r);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_reads_back),
      cmocka_unit_test(test_stdout),
      cmocka_unit_test(test_bad_options),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
