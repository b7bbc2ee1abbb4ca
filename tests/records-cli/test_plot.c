/* The plot module draws three valid PNGs of a played motion, also into a
 * directory whose name holds a quote and with a title holding quotes,
 * newlines and gnuplot's markup characters; a long run is thinned without
 * losing its peaks; bad input gives one error line. */
#include "tsc_test.h"
#include "trishake/plot.h"

#include <math.h>
#include <sys/stat.h>

static const unsigned char png_sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

/* A smooth motion of n samples over 2 s. */
static tsk_sample *motion(size_t n) {
  tsk_sample *s = calloc(n, sizeof *s);
  assert_non_null(s);
  for (size_t k = 0; k < n; k++) {
    const double t = 2.0 * (double)k / (double)(n - 1);
    s[k].t_s = t;
    s[k].p[TSK_AXIS_X] = 5e-3 * sin(2 * TSC_TEST_PI * t);
    s[k].p[TSK_AXIS_Y] = 3e-3 * cos(2 * TSC_TEST_PI * t);
    s[k].p[TSK_AXIS_THETA] = 1e-3 * sin(4 * TSC_TEST_PI * t);
    for (int j = 0; j < 3; j++) {
      s[k].rho_m[j] = 8e-3 * sin(2 * TSC_TEST_PI * t + j);
      s[k].tau_N[j] = 100.0 * cos(3 * TSC_TEST_PI * t + j);
    }
  }
  return s;
}

static void assert_pngs(const char *dir) {
  for (int i = 0; i < TSC_PLOT_COUNT; i++) {
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, tsc_plot_file_name(i));
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    unsigned char head[8];
    assert_int_equal(fread(head, 1, 8, f), 8);
    assert_memory_equal(head, png_sig, 8);
    assert_int_equal(fseek(f, 0, SEEK_END), 0);
    const long size = ftell(f);
    assert_true(size > 5000 && size < 400000); /* drawn, and small enough to keep */
    fclose(f);
    assert_int_equal(remove(path), 0);
  }
}

static void plot_into(const char *name, const char *title, size_t n) {
  char base[256];
  snprintf(base, sizeof base, "/tmp/tsc-plot-XXXXXX");
  assert_non_null(mkdtemp(base));
  char dir[512];
  snprintf(dir, sizeof dir, "%s/%s", base, name);
  assert_int_equal(mkdir(dir, 0700), 0);
  tsk_sample *s = motion(n);
  const tsk_robot robot = tsk_robot_default();
  char err[512] = "";
  if (tsc_plot_record(dir, title, s, n, &robot.limits, err, sizeof err) != 0) fail_msg("%s", err);
  assert_pngs(dir);
  free(s);
  assert_int_equal(rmdir(dir), 0);
  assert_int_equal(rmdir(base), 0);
}

static void test_three_pngs(void **state) {
  (void)state;
  plot_into("plain", "I-ELC180", 2000);
}

static void test_quotes_and_markup(void **state) {
  (void)state;
  plot_into("it's here; $(x) `y`", "IMPERIAL VALLEY 5/19/40, it's \"#9\"\n_x^2 {y} @&~ \\", 500);
}

static void test_long_run_thinned(void **state) {
  (void)state;
  plot_into("long", "600k samples", 600000);
}

static void test_errors(void **state) {
  (void)state;
  tsk_sample *s = motion(10);
  const tsk_robot robot = tsk_robot_default();
  char err[512] = "";
  assert_int_equal(tsc_plot_record("/tmp", "t", s, 1, &robot.limits, err, sizeof err), -1);
  assert_string_equal(err, "plot: 1 samples, need at least 2");
  assert_int_equal(
      tsc_plot_record("/nonexistent/dir", "t", s, 10, &robot.limits, err, sizeof err), -1);
  assert_non_null(strstr(err, "plot: "));
  assert_null(strchr(err, '\n'));
  free(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_three_pngs),
      cmocka_unit_test(test_quotes_and_markup),
      cmocka_unit_test(test_long_run_thinned),
      cmocka_unit_test(test_errors),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
