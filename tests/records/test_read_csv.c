/* The CSV reader on good files: units to SI, column order, comments, CRLF,
 * small time jitter, a time origin other than 0. */
#include <math.h>

#include "rec_test.h"

static tsr_record *read_text(const char *text) {
  FILE *f = fmemopen((void *)text, strlen(text), "r");
  assert_non_null(f);
  tsr_record *rec = NULL;
  tsk_diag diag = {{0}};
  const int err = tsr_read_csv_stream(f, "mem.csv", &rec, &diag);
  fclose(f);
  if (err) fail_msg("%s", diag.msg);
  return rec;
}

static void acceleration_units(void **state) {
  (void)state;
  tsr_record *rec = read_text("t_s,x_g,y_gal\n0,1,100\n0.01,-0.5,-250\n0.02,0,2\n");
  assert_int_equal(rec->kind, TSR_ACCELERATION);
  assert_int_equal(rec->n, 3);
  assert_near(rec->dt_s, 0.01, 1e-17);
  assert_near(rec->chan[TSK_AXIS_X][0], 9.80665, 1e-15);
  assert_near(rec->chan[TSK_AXIS_X][1], -0.5 * 9.80665, 1e-15);
  assert_near(rec->chan[TSK_AXIS_Y][1], -2.5, 1e-15);
  assert_null(rec->chan[TSK_AXIS_THETA]);
  tsr_record_free(rec);
  rec = read_text("t_s,theta_degps2,x_mps2,y_cmps2\n0,180,1,1\n0.5,90,2,3\n");
  assert_near(rec->chan[TSK_AXIS_THETA][0], RT_PI, 1e-15);
  assert_near(rec->chan[TSK_AXIS_THETA][1], RT_PI / 2, 1e-15);
  assert_near(rec->chan[TSK_AXIS_X][1], 2.0, 0.0);
  assert_near(rec->chan[TSK_AXIS_Y][1], 0.03, 1e-17);
  tsr_record_free(rec);
}

static void displacement_units_any_order(void **state) {
  (void)state;
  tsr_record *rec = read_text(
      "# a comment\n"
      "t_s, y_mm , theta_deg,x_cm\r\n"
      "\r\n"
      "10.0, 1.5, 1, 2\r\n"
      "# between rows\n"
      "10.1, -3, -2, 0.5\r\n");
  assert_int_equal(rec->kind, TSR_DISPLACEMENT);
  assert_int_equal(rec->n, 2);
  assert_near(rec->dt_s, 0.1, 1e-15);
  assert_near(rec->chan[TSK_AXIS_Y][0], 1.5e-3, 1e-18);
  assert_near(rec->chan[TSK_AXIS_X][0], 0.02, 1e-18);
  assert_near(rec->chan[TSK_AXIS_THETA][1], -2.0 * RT_PI / 180.0, 1e-17);
  assert_near(rec->chan[TSK_AXIS_X][1], 0.005, 1e-18);
  tsr_record_free(rec);
  rec = read_text("t_s,x_m\n0,1\n1,2\n");
  assert_near(rec->chan[TSK_AXIS_X][1], 2.0, 0.0);
  tsr_record_free(rec);
}

/* Times rounded to 3 decimals at dt = 1/300 s: up to 0.15 dt off, accepted;
 * dt comes from the first and last rows. */
static void rounded_times_within_tolerance(void **state) {
  (void)state;
  char *text = malloc(64 * 400);
  assert_non_null(text);
  size_t len = (size_t)sprintf(text, "t_s,x_mm\n");
  for (int k = 0; k <= 300; k++) len += (size_t)sprintf(text + len, "%.3f,%d\n", k / 300.0, k);
  tsr_record *rec = read_text(text);
  free(text);
  assert_int_equal(rec->n, 301);
  assert_near(rec->dt_s, 1.0 / 300.0, 1e-15);
  assert_near(rec->chan[TSK_AXIS_X][300], 0.3, 1e-15);
  tsr_record_free(rec);
}

static void by_extension(void **state) {
  (void)state;
  rt_dir dir;
  rt_dir_make(&dir);
  char path[128];
  rt_write_str(rt_file(&dir, "motion.CSV", path, sizeof path), "t_s,y_m\n0,0\n0.5,1\n1,0\n");
  tsr_record *rec = NULL;
  assert_int_equal(tsr_read_file(path, TSK_AXIS_X, &rec, NULL), TSR_OK);
  assert_non_null(rec->chan[TSK_AXIS_Y]); /* the header says y; the axis argument is for AT2 */
  assert_string_equal(rec->name, "motion.CSV");
  tsr_record_free(rec);
  rt_dir_remove(&dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(acceleration_units),
      cmocka_unit_test(displacement_units_any_order),
      cmocka_unit_test(rounded_times_within_tolerance),
      cmocka_unit_test(by_extension),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
