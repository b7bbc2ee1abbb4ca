/* See rcli_test.h. */
#include "rcli_test.h"

#include <math.h>

static void rcli_with_out(const char *const args[], const char *out_path, const char **argv,
                          size_t cap) {
  size_t n = 0;
  for (; args[n]; n++) {
    assert_true(n + 3 < cap);
    argv[n] = args[n];
  }
  argv[n++] = "--out";
  argv[n++] = out_path;
  argv[n] = NULL;
}

void rcli_predict(const char *const args[], const char *out_path, int status, rcli_csv *csv,
                  cli_result *run) {
  const char *argv[48];
  rcli_with_out(args, out_path, argv, sizeof argv / sizeof argv[0]);
  cli_run(argv, run);
  if (run->status != status) {
    print_error("exit %d, want %d; stderr:\n%s\n", run->status, status, run->err);
    fail();
  }
  csv->rows = 0;
  csv->v = NULL;
  if (status != TSC_EXIT_OK && status != TSC_EXIT_LIMIT) return;
  char *text = cli_read_file(out_path, NULL);
  assert_non_null(text);
  csv->rows = cli_parse_csv(text, TSC_CSV_HEADER, RCLI_NCOLS, &csv->v);
  free(text);
}

void rcli_csv_free(rcli_csv *csv) {
  free(csv->v);
  csv->v = NULL;
}

void rcli_assert_rest_at_ends(const rcli_csv *csv) {
  assert_true(csv->rows >= 2);
  const size_t rows[2] = {0, csv->rows - 1};
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 3; j++) {
      assert_close(RCLI_AT(csv, rows[i], RCLI_RHO + j), 0.0, 1e-6);
      assert_close(RCLI_AT(csv, rows[i], RCLI_RHODOT + j), 0.0, 1e-3);
    }
}

double rcli_peak(const rcli_csv *csv, int col) {
  double peak = 0.0;
  for (size_t r = 0; r < csv->rows; r++)
    for (int j = 0; j < 3; j++) peak = fmax(peak, fabs(RCLI_AT(csv, r, col + j)));
  return peak;
}

double rcli_reported_scale(const char *err) {
  const char *p = strstr(err, ": scale ");
  assert_non_null(p);
  char *end = NULL;
  const double k = strtod(p + 8, &end);
  assert_true(end != p + 8 && k > 0.0);
  return k;
}

void rcli_synth(const char *const args[], const char *path) {
  const char *argv[48];
  rcli_with_out(args, path, argv, sizeof argv / sizeof argv[0]);
  cli_result r;
  cli_run(argv, &r);
  if (r.status != 0) {
    print_error("synth: exit %d: %s\n", r.status, r.err);
    fail();
  }
  cli_result_free(&r);
}

void rcli_assert_fitted(const rcli_csv *csv, double margin) {
  const double allowed = 1.0 - margin;
  const double stroke = rcli_peak(csv, RCLI_RHO) / RCLI_STROKE_M;
  const double force = rcli_peak(csv, RCLI_TAU) / RCLI_FORCE_N;
  assert_true(stroke <= allowed * (1.0 + 1e-12));
  assert_true(force <= allowed * (1.0 + 1e-12));
  const double bound = fmax(stroke, force);
  if (bound < allowed * (1.0 - 2e-3)) {
    print_error("bounding ratio %.6f, want %.6f (stroke %.6f, force %.6f)\n", bound, allowed,
                stroke, force);
    fail();
  }
}
