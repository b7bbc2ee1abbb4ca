/* A profile that breaks a limit still gets its whole prediction written,
 * the summary lists the violation, and the exit status is 3. */
#include "tsc_test.h"
#include "cli_run.h"
#include "trishake/client.h"

#include <math.h>

/* 40 Hz, 3 mm on x: about (2 pi 40)^2 * 3 mm = 190 m/s^2 of platform
 * acceleration, far beyond what 262 N actuators give on ~5 kg of moving
 * mass, while the displacements stay well inside the stroke. */
static void test_force_limit(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  char *file = cli_path(dir, "hard.csv"), *tmp = cli_path(dir, "hard.csv.tmp");
  const char *const args[] = {"predict",    "--x", "3:40",  "--y", "3:40:90",
                              "--duration", "0.5", "--out", file,  NULL};
  cli_result r;
  cli_run(args, &r);
  print_message("%s", r.err);
  assert_int_equal(r.status, TSC_EXIT_LIMIT);
  assert_non_null(strstr(r.err, "limits: "));
  assert_non_null(strstr(r.err, " broken"));
  assert_non_null(strstr(r.err, "reaches"));
  assert_non_null(strstr(r.err, "limit 262 N"));

  /* the CSV is complete: under its final name, every row there */
  assert_false(cli_exists(tmp));
  char *text = cli_read_file(file, NULL);
  assert_non_null(text);
  double *v;
  size_t rows = cli_parse_csv(text, TSC_CSV_HEADER, 16, &v);
  assert_int_equal(rows, 500);
  double peak_tau = 0.0;
  for (size_t k = 0; k < rows; k++)
    for (int j = 0; j < 3; j++)
      peak_tau = fmax(peak_tau, fabs(v[k * 16 + 13 + j]));
  assert_true(peak_tau > 262.0); /* the CSV shows the violation the status reports */
  free(v);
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
      cmocka_unit_test(test_force_limit),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
