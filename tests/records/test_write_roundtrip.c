/* Writers: what tsr_write_at2 / tsr_write_csv produce reads back the same. */
#include <math.h>

#include "rec_test.h"

static void at2_roundtrip(void **state) {
  (void)state;
  char path[128];
  tsr_record *elc = NULL, *back = NULL;
  assert_int_equal(tsr_read_at2(ELC_PATH, TSK_AXIS_Y, &elc, NULL), TSR_OK);
  tsk_diag diag = {{0}};
  assert_int_equal(
      tsr_write_at2(elc, TSK_AXIS_Y, rt_file(rt_tmp(), "copy.AT2", path, sizeof path), &diag),
      TSR_OK);
  assert_int_equal(tsr_read_at2(path, TSK_AXIS_Y, &back, &diag), TSR_OK);
  assert_int_equal(back->n, elc->n);
  assert_true(back->dt_s == elc->dt_s);
  assert_string_equal(back->name, elc->name);
  for (size_t k = 0; k < elc->n; k++) /* 8 significant digits written */
    assert_near(back->chan[TSK_AXIS_Y][k], elc->chan[TSK_AXIS_Y][k],
                5e-8 * fabs(elc->chan[TSK_AXIS_Y][k]));
  /* the writer uses the NGA-West2 header */
  char *text = rt_slurp(path, NULL);
  assert_non_null(strstr(text, "\nNPTS= 4000, DT= 0.01 SEC\n"));
  free(text);
  /* no such channel: an error, and no file left */
  assert_int_equal(
      tsr_write_at2(elc, TSK_AXIS_X, rt_file(rt_tmp(), "none.AT2", path, sizeof path), &diag),
      TSR_EINVAL);
  assert_int_equal(access(path, F_OK), -1);
  assert_int_equal(tsr_write_at2(elc, TSK_AXIS_Y, "/nonexistent/dir/x.AT2", &diag), TSR_EIO);
  assert_contains(diag.msg, "/nonexistent/dir/x.AT2: cannot create");
  tsr_record_free(back);
  tsr_record_free(elc);
}

static void csv_roundtrip_exact(void **state) {
  (void)state;
  char path[128];
  tsr_record *rec = NULL, *back = NULL;
  assert_int_equal(tsr_record_create(50, 1.0 / 3.0, TSR_DISPLACEMENT,
                                     (1u << TSK_AXIS_X) | (1u << TSK_AXIS_THETA), &rec, NULL),
                   TSR_OK);
  for (size_t k = 0; k < rec->n; k++) {
    rec->chan[TSK_AXIS_X][k] = sin(0.1 * (double)k) * 1e-3;
    rec->chan[TSK_AXIS_THETA][k] = cos(0.3 * (double)k) / 7.0;
  }
  assert_int_equal(tsr_write_csv(rec, rt_file(rt_tmp(), "r.csv", path, sizeof path), NULL), TSR_OK);
  char *text = rt_slurp(path, NULL);
  assert_true(strncmp(text, "t_s,x_m,theta_rad\n", 18) == 0);
  free(text);
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_read_csv(path, &back, &diag), TSR_OK);
  assert_int_equal(back->kind, TSR_DISPLACEMENT);
  assert_near(back->dt_s, rec->dt_s, 1e-16);
  for (size_t k = 0; k < rec->n; k++) { /* 17 digits: exact */
    assert_true(back->chan[TSK_AXIS_X][k] == rec->chan[TSK_AXIS_X][k]);
    assert_true(back->chan[TSK_AXIS_THETA][k] == rec->chan[TSK_AXIS_THETA][k]);
  }
  tsr_record_free(back);
  tsr_record_free(rec);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(at2_roundtrip),
      cmocka_unit_test(csv_roundtrip_exact),
  };
  return cmocka_run_group_tests(tests, rt_group_setup, rt_group_teardown);
}
