/* tsr_load_motion: an acceleration file comes back processed, a
 * displacement file as read, a bad file as the reader's error. */
#include <math.h>

#include "rec_test.h"

static void acceleration_is_processed(void **state) {
  (void)state;
  tsr_record *disp = NULL, *acc = NULL, *expect = NULL;
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_load_motion(ELC_PATH, TSK_AXIS_Y, NULL, &disp, &diag), TSR_OK);
  assert_int_equal(disp->kind, TSR_DISPLACEMENT);
  assert_int_equal(disp->n, 4000);
  assert_non_null(disp->chan[TSK_AXIS_Y]);
  assert_int_equal(tsr_read_at2(ELC_PATH, TSK_AXIS_Y, &acc, NULL), TSR_OK);
  assert_int_equal(tsr_process(acc, NULL, &expect, NULL), TSR_OK);
  assert_memory_equal(disp->chan[TSK_AXIS_Y], expect->chan[TSK_AXIS_Y], 4000 * sizeof(double));
  assert_contains(disp->source, "high-pass 0.1 Hz");
  tsr_record_free(disp);
  tsr_record_free(acc);
  tsr_record_free(expect);
}

static void displacement_as_read(void **state) {
  (void)state;
  char path[128];
  rt_write_str(rt_file(rt_tmp(), "d.csv", path, sizeof path), "t_s,x_mm\n0,0\n0.1,2\n0.2,0\n");
  tsr_record *disp = NULL;
  assert_int_equal(tsr_load_motion(path, TSK_AXIS_Y, NULL, &disp, NULL), TSR_OK);
  assert_int_equal(disp->kind, TSR_DISPLACEMENT);
  assert_near(disp->chan[TSK_AXIS_X][1], 0.002, 1e-18);
  tsr_record_free(disp);
  rt_write_str(path, "t_s,x_mm\n0,0\n");
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_load_motion(path, TSK_AXIS_Y, NULL, &disp, &diag), TSR_EFORMAT);
  assert_null(disp);
  assert_ends_with(diag.msg, "d.csv:2: 1 data rows, need at least 2");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(acceleration_is_processed),
      cmocka_unit_test(displacement_as_read),
  };
  return cmocka_run_group_tests(tests, rt_group_setup, rt_group_teardown);
}
