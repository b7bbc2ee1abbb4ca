/* The AT2 reader on good files: the shared El Centro record (older header),
 * the NGA-West2 header, a DT2 displacement file, and streams. */
#include <math.h>

#include "rec_test.h"

static void elcentro_reads_whole(void **state) {
  (void)state;
  tsr_record *rec = NULL;
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_read_at2(ELC_PATH, TSK_AXIS_X, &rec, &diag), TSR_OK);
  assert_int_equal(rec->n, 4000);
  assert_near(rec->dt_s, 0.01, 0.0);
  assert_int_equal(rec->kind, TSR_ACCELERATION);
  assert_non_null(rec->chan[TSK_AXIS_X]);
  assert_null(rec->chan[TSK_AXIS_Y]);
  assert_null(rec->chan[TSK_AXIS_THETA]);
  /* first and last values of the file, in g -> m/s^2 */
  assert_near(rec->chan[TSK_AXIS_X][0], -0.640318e-2 * 9.80665, 1e-15);
  assert_near(rec->chan[TSK_AXIS_X][4], 0.689038e-2 * 9.80665, 1e-15);
  size_t len;
  char *text = rt_slurp(ELC_PATH, &len);
  char *last = strrchr(text, 'E'); /* the last value's exponent */
  while (last > text && last[-1] != ' ') last--;
  const double last_g = strtod(last, NULL);
  free(text);
  assert_near(rec->chan[TSK_AXIS_X][3999], last_g * 9.80665, 1e-15);
  /* El Centro 1940 N-S: PGA about 0.31 g */
  const double pga_g = tsr_record_peak(rec, TSK_AXIS_X) / 9.80665;
  assert_true(pga_g > 0.28 && pga_g < 0.35);
  assert_contains(rec->name, "EL CENTRO ARRAY #9");
  assert_string_equal(rec->source, ELC_PATH);
  tsr_record_free(rec);
}

static void axis_is_the_callers(void **state) {
  (void)state;
  tsr_record *rec = NULL;
  assert_int_equal(tsr_read_at2(ELC_PATH, TSK_AXIS_THETA, &rec, NULL), TSR_OK);
  assert_non_null(rec->chan[TSK_AXIS_THETA]);
  assert_null(rec->chan[TSK_AXIS_X]);
  tsr_record_free(rec);
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_read_at2(ELC_PATH, 3, &rec, &diag), TSR_EINVAL);
  assert_null(rec);
}

static const char nga2[] =
    "PEER NGA STRONG MOTION DATABASE RECORD\n"
    "Imperial Valley-02, 5/19/1940, El Centro Array #9, 180\n"
    "ACCELERATION TIME SERIES IN UNITS OF G\n"
    "NPTS=    7, DT=   .0050 SEC\n"
    "  .1000000E-01  -.2000000E-01   .3000000E-01   .4000000E-01   .5000000E-01\r\n"
    "\n"
    "  -.6000000E-01  .7E-1\n";

static void nga_west2_header(void **state) {
  (void)state;
  rt_dir dir;
  rt_dir_make(&dir);
  char path[128];
  rt_write_str(rt_file(&dir, "nga2.AT2", path, sizeof path), nga2);
  tsr_record *rec = NULL;
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_read_at2(path, TSK_AXIS_Y, &rec, &diag), TSR_OK);
  assert_int_equal(rec->n, 7);
  assert_near(rec->dt_s, 0.005, 1e-18);
  const double g_mps2[7] = {0.01, -0.02, 0.03, 0.04, 0.05, -0.06, 0.07};
  for (int k = 0; k < 7; k++) assert_near(rec->chan[TSK_AXIS_Y][k], g_mps2[k] * TSR_G_MPS2, 1e-15);
  assert_string_equal(rec->name, "Imperial Valley-02, 5/19/1940, El Centro Array #9, 180");
  tsr_record_free(rec);
  rt_dir_remove(&dir);
}

static void displacement_dt2_in_cm(void **state) {
  (void)state;
  static const char dt2[] =
      "PEER NGA STRONG MOTION DATABASE RECORD\nsome station\n"
      "DISPLACEMENT TIME SERIES IN UNITS OF CM\n"
      "3 0.02 NPTS, DT\n1.5 -2.0 0.25\n";
  FILE *f = fmemopen((void *)dt2, sizeof dt2 - 1, "r");
  assert_non_null(f);
  tsr_record *rec = NULL;
  assert_int_equal(tsr_read_at2_stream(f, "mem.DT2", TSK_AXIS_X, &rec, NULL), TSR_OK);
  fclose(f);
  assert_int_equal(rec->kind, TSR_DISPLACEMENT);
  assert_near(rec->chan[TSK_AXIS_X][0], 0.015, 1e-17);
  assert_near(rec->chan[TSK_AXIS_X][1], -0.02, 1e-17);
  assert_near(rec->chan[TSK_AXIS_X][2], 0.0025, 1e-18);
  assert_near(tsr_record_duration_s(rec), 0.04, 1e-17);
  tsr_record_free(rec);
}

static void missing_file_is_eio(void **state) {
  (void)state;
  tsr_record *rec = (tsr_record *)1;
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_read_file("/nonexistent/x.AT2", TSK_AXIS_X, &rec, &diag), TSR_EIO);
  assert_null(rec);
  assert_contains(diag.msg, "/nonexistent/x.AT2: cannot open");
  assert_string_equal(tsr_err_name(TSR_EIO), "TSR_EIO");
  assert_string_equal(tsr_err_name(TSK_EWORKSPACE), "TSK_EWORKSPACE");
  assert_string_equal(tsr_err_name(-99), "TSR_UNKNOWN");
  assert_string_not_equal(tsr_strerror(TSR_EFORMAT), tsr_strerror(TSR_EIO));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(elcentro_reads_whole), cmocka_unit_test(axis_is_the_callers),
      cmocka_unit_test(nga_west2_header),     cmocka_unit_test(displacement_dt2_in_cm),
      cmocka_unit_test(missing_file_is_eio),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
