/* The CSV writer: exact header, column order (x, y, theta from p = [theta,
 * x, y]), shortest values that read back exactly, stream errors reported. */
#include "tsc_test.h"
#include "trishake/client.h"

#include <math.h>

static char *write_to_string(const tsk_sample *s, size_t n) {
  FILE *f = tmpfile();
  assert_non_null(f);
  assert_int_equal(tsc_csv_write_header(f), 0);
  assert_int_equal(tsc_csv_write_samples(f, s, n), 0);
  size_t len;
  char *text = tsc_test_slurp(f, &len);
  assert_true(len > 0);
  return text;
}

static tsk_sample numbered(double base) {
  tsk_sample s;
  memset(&s, 0, sizeof s);
  s.t_s = base + 0;
  s.p[TSK_AXIS_X] = base + 1;
  s.p[TSK_AXIS_Y] = base + 2;
  s.p[TSK_AXIS_THETA] = base + 3;
  for (int j = 0; j < 3; j++) {
    s.rho_m[j] = base + 4 + j;
    s.rhodot_mps[j] = base + 7 + j;
    s.rhoddot_mps2[j] = base + 10 + j;
    s.tau_N[j] = base + 13 + j;
  }
  return s;
}

static void test_header_and_order(void **state) {
  (void)state;
  tsk_sample s[2] = {numbered(0), numbered(100)};
  char *text = write_to_string(s, 2);
  assert_string_equal(text,
                      "t_s,x_m,y_m,theta_rad,rho1_m,rho2_m,rho3_m,rhodot1_mps,rhodot2_mps,"
                      "rhodot3_mps,rhoddot1_mps2,rhoddot2_mps2,rhoddot3_mps2,tau1_N,tau2_N,tau3_N\n"
                      "0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15\n"
                      "100,101,102,103,104,105,106,107,108,109,110,111,112,113,114,115\n");
  free(text);
}

static void test_values_read_back_exactly(void **state) {
  (void)state;
  tsk_sample s;
  memset(&s, 0, sizeof s);
  s.t_s = 0.1;
  s.p[TSK_AXIS_THETA] = 3.0 * 3.14159265358979323846 / 180.0;
  s.p[TSK_AXIS_X] = -1.0 / 3.0;
  s.p[TSK_AXIS_Y] = 1e-300;
  s.rho_m[1] = nextafter(0.01, 1.0);
  s.tau_N[2] = -261.99999999999997;
  char *text = write_to_string(&s, 1);
  const char *row = strchr(text, '\n') + 1;
  assert_int_equal(strncmp(row, "0.1,", 4), 0); /* shortest, not %.17g's 0.10000000000000001 */
  const double want[16] = {s.t_s, s.p[1], s.p[2], s.p[0], 0, s.rho_m[1], 0, 0,
                           0,     0,      0,      0,      0, 0,          0, s.tau_N[2]};
  const char *p = row;
  for (int c = 0; c < 16; c++) {
    char *end;
    double v = strtod(p, &end);
    assert_true(v == want[c]);
    assert_int_equal(*end, c < 15 ? ',' : '\n');
    p = end + 1;
  }
  assert_int_equal(*p, '\0');
  free(text);
}

static void test_stream_error(void **state) {
  (void)state;
  FILE *f = fopen("/dev/full", "w");
  if (!f) skip();
  assert_int_equal(setvbuf(f, NULL, _IONBF, 0), 0); /* make the failure visible at once */
  tsk_sample s = numbered(0);
  assert_int_equal(tsc_csv_write_header(f), -1);
  assert_int_equal(tsc_csv_write_samples(f, &s, 1), -1);
  fclose(f);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_header_and_order),
      cmocka_unit_test(test_values_read_back_exactly),
      cmocka_unit_test(test_stream_error),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
