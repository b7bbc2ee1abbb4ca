/* Similitude and amplitude scaling of records. */
#include <math.h>

#include "rec_test.h"

static tsr_record *three_channels(tsr_kind kind) {
  tsr_record *rec = NULL;
  assert_int_equal(tsr_record_create(1000, 0.01, kind, 7u, &rec, NULL), TSR_OK);
  for (size_t k = 0; k < rec->n; k++)
    for (int a = 0; a < 3; a++) rec->chan[a][k] = sin(0.01 * (double)(k * (size_t)(a + 1)));
  return rec;
}

/* Length x lambda, time x sqrt(lambda): displacement x lambda, angles kept;
 * acceleration kept, angular acceleration / lambda. */
static void similitude_rules(void **state) {
  (void)state;
  const double lambda = 0.04; /* 1:25 */
  tsr_record *d = three_channels(TSR_DISPLACEMENT), *d0 = NULL;
  assert_int_equal(tsr_record_copy(d, &d0, NULL), TSR_OK);
  assert_int_equal(tsr_record_similitude(d, lambda, NULL), TSR_OK);
  assert_near(d->dt_s, 0.01 * 0.2, 1e-17);
  assert_int_equal(d->n, d0->n);
  for (size_t k = 0; k < d->n; k++) {
    assert_near(d->chan[TSK_AXIS_X][k], lambda * d0->chan[TSK_AXIS_X][k], 1e-16);
    assert_near(d->chan[TSK_AXIS_Y][k], lambda * d0->chan[TSK_AXIS_Y][k], 1e-16);
    assert_true(d->chan[TSK_AXIS_THETA][k] == d0->chan[TSK_AXIS_THETA][k]);
  }
  tsr_record *a = three_channels(TSR_ACCELERATION);
  assert_int_equal(tsr_record_similitude(a, lambda, NULL), TSR_OK);
  for (size_t k = 0; k < a->n; k++) {
    assert_true(a->chan[TSK_AXIS_X][k] == d0->chan[TSK_AXIS_X][k]);
    assert_near(a->chan[TSK_AXIS_THETA][k], d0->chan[TSK_AXIS_THETA][k] / lambda, 1e-12);
  }
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_record_similitude(a, 0.0, &diag), TSR_EINVAL);
  assert_int_equal(tsr_record_similitude(a, NAN, &diag), TSR_EINVAL);
  assert_int_equal(tsr_record_scale(a, INFINITY, &diag), TSR_EINVAL);
  tsr_record_free(a);
  tsr_record_free(d);
  tsr_record_free(d0);
}

/* Similitude commutes with processing when the processing's own times
 * scale too (corner / sqrt(lambda), tapers x sqrt(lambda)): scaling El
 * Centro's acceleration then processing gives lambda x the processed
 * displacement at the scaled times. */
static void similitude_commutes_with_processing(void **state) {
  (void)state;
  const double lambda = 0.1, s = sqrt(lambda);
  tsr_record *acc = NULL, *acc_s = NULL, *disp = NULL, *disp_s = NULL;
  assert_int_equal(tsr_read_at2(ELC_PATH, TSK_AXIS_X, &acc, NULL), TSR_OK);
  assert_int_equal(tsr_record_copy(acc, &acc_s, NULL), TSR_OK);
  assert_int_equal(tsr_record_similitude(acc_s, lambda, NULL), TSR_OK);
  const tsr_process_opts o = tsr_process_defaults();
  tsr_process_opts o_s = o;
  o_s.corner_hz /= s;
  o_s.taper_s *= s;
  o_s.rest_taper_s *= s;
  assert_int_equal(tsr_process(acc, &o, &disp, NULL), TSR_OK);
  assert_int_equal(tsr_process(acc_s, &o_s, &disp_s, NULL), TSR_OK);
  const double pgd = tsr_record_peak(disp, TSK_AXIS_X);
  double err = 0.0;
  for (size_t k = 0; k < disp->n; k++)
    err = fmax(err, fabs(disp_s->chan[TSK_AXIS_X][k] - lambda * disp->chan[TSK_AXIS_X][k]));
  print_message("similitude after processing vs before: %.3g of lambda x PGD (tolerance 1e-9)\n",
                err / (lambda * pgd));
  assert_true(err <= 1e-9 * lambda * pgd);
  assert_int_equal(tsr_record_scale(disp, -3.0, NULL), TSR_OK);
  assert_near(tsr_record_peak(disp, TSK_AXIS_X), 3.0 * pgd, 1e-15);
  tsr_record_free(acc);
  tsr_record_free(acc_s);
  tsr_record_free(disp);
  tsr_record_free(disp_s);
}

static void create_checks(void **state) {
  (void)state;
  tsr_record *rec = (tsr_record *)&rec;
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_record_create(1, 0.01, TSR_ACCELERATION, 1u, &rec, &diag), TSR_EINVAL);
  assert_null(rec);
  assert_int_equal(
      tsr_record_create((size_t)TSR_MAX_SAMPLES + 1, 0.01, TSR_ACCELERATION, 1u, &rec, &diag),
      TSR_ERANGE);
  assert_int_equal(tsr_record_create(10, 0.0, TSR_ACCELERATION, 1u, &rec, &diag), TSR_EINVAL);
  assert_int_equal(tsr_record_create(10, 0.01, TSR_ACCELERATION, 0u, &rec, &diag), TSR_EINVAL);
  assert_int_equal(tsr_record_create(10, 0.01, TSR_ACCELERATION, 8u, &rec, &diag), TSR_EINVAL);
  assert_int_equal(tsr_record_create(10, 0.01, (tsr_kind)7, 1u, &rec, &diag), TSR_EINVAL);
  tsr_record_free(NULL);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(similitude_rules),
      cmocka_unit_test(similitude_commutes_with_processing),
      cmocka_unit_test(create_checks),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
