/* Synthetic records are repeatable: the same options and seed give the same
 * record bit for bit, another seed another record; PGA as asked; they go
 * through the AT2 writer and reader (what `trishake synth` will do). */
#include <math.h>

#include "rec_test.h"

static tsr_record *synth(uint64_t seed, tsr_envelope env) {
  tsr_synth_opts o = tsr_synth_defaults();
  o.seed = seed;
  o.envelope = env;
  tsr_record *rec = NULL;
  tsk_diag diag = {{0}};
  if (tsr_synth_kanai_tajimi(&o, TSK_AXIS_Y, &rec, &diag)) fail_msg("%s", diag.msg);
  return rec;
}

static void same_seed_same_record(void **state) {
  (void)state;
  for (int env = TSR_ENV_SARAGONI_HART; env <= TSR_ENV_NONE; env++) {
    tsr_record *a = synth(42, (tsr_envelope)env), *b = synth(42, (tsr_envelope)env);
    assert_int_equal(a->n, 4001); /* 20 s at 5 ms, both ends */
    assert_int_equal(b->n, a->n);
    assert_memory_equal(a->chan[TSK_AXIS_Y], b->chan[TSK_AXIS_Y], a->n * sizeof(double));
    assert_string_equal(a->source, b->source);
    tsr_record_free(a);
    tsr_record_free(b);
  }
}

static void other_seed_other_record(void **state) {
  (void)state;
  tsr_record *a = synth(1, TSR_ENV_SARAGONI_HART), *b = synth(2, TSR_ENV_SARAGONI_HART);
  size_t differ = 0;
  double dot = 0.0, na = 0.0, nb = 0.0;
  for (size_t k = 0; k < a->n; k++) {
    const double x = a->chan[TSK_AXIS_Y][k], y = b->chan[TSK_AXIS_Y][k];
    differ += x != y;
    dot += x * y, na += x * x, nb += y * y;
  }
  const double corr = dot / sqrt(na * nb);
  print_message("seeds 1 and 2: %zu of %zu samples differ, correlation %.3f (|corr| < 0.2)\n",
                differ, a->n, corr);
  assert_true(differ >= a->n - 1); /* all but t = 0, where the envelope is 0 */
  assert_true(fabs(corr) < 0.2);
  assert_contains(a->name, "seed=1");
  tsr_record_free(a);
  tsr_record_free(b);
}

static void pga_and_start_at_rest(void **state) {
  (void)state;
  tsr_record *a = synth(7, TSR_ENV_JENNINGS);
  assert_near(tsr_record_peak(a, TSK_AXIS_Y), 3.0, 1e-12);
  assert_true(a->chan[TSK_AXIS_Y][0] == 0.0);
  assert_int_equal(a->kind, TSR_ACCELERATION);
  assert_null(a->chan[TSK_AXIS_X]);
  tsr_record_free(a);
}

static void writes_and_reads_back(void **state) {
  (void)state;
  rt_dir dir;
  rt_dir_make(&dir);
  char path[128];
  tsr_record *a = synth(3, TSR_ENV_SARAGONI_HART), *b = NULL;
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_write_at2(a, TSK_AXIS_Y, rt_file(&dir, "kt.AT2", path, sizeof path), &diag),
                   TSR_OK);
  assert_int_equal(tsr_read_at2(path, TSK_AXIS_X, &b, &diag), TSR_OK);
  assert_int_equal(b->n, a->n);
  assert_true(b->dt_s == a->dt_s);
  for (size_t k = 0; k < a->n; k++)
    assert_near(b->chan[TSK_AXIS_X][k], a->chan[TSK_AXIS_Y][k], 5e-8 * 3.0);
  tsr_record_free(a);
  tsr_record_free(b);
  rt_dir_remove(&dir);
}

static void bad_options(void **state) {
  (void)state;
  tsr_record *rec = (tsr_record *)&rec;
  tsk_diag diag = {{0}};
  tsr_synth_opts o = tsr_synth_defaults();
  o.zeta_g = 0.0;
  assert_int_equal(tsr_synth_kanai_tajimi(&o, TSK_AXIS_X, &rec, &diag), TSR_EINVAL);
  assert_null(rec);
  assert_contains(diag.msg, "zeta_g");
  o = tsr_synth_defaults();
  o.omega_g_radps = 400.0; /* above half Nyquist at 5 ms */
  assert_int_equal(tsr_synth_kanai_tajimi(&o, TSK_AXIS_X, &rec, &diag), TSR_EINVAL);
  o = tsr_synth_defaults();
  o.pga_mps2 = 0.0;
  o.s0_m2ps3 = -1.0;
  assert_int_equal(tsr_synth_kanai_tajimi(&o, TSK_AXIS_X, &rec, &diag), TSR_EINVAL);
  o = tsr_synth_defaults();
  o.duration_s = 1e9;
  assert_int_equal(tsr_synth_kanai_tajimi(&o, TSK_AXIS_X, &rec, &diag), TSR_ERANGE);
  o = tsr_synth_defaults();
  o.rise_frac = 0.5; /* after strong_frac */
  assert_int_equal(tsr_synth_kanai_tajimi(&o, TSK_AXIS_X, &rec, &diag), TSR_EINVAL);
  assert_int_equal(tsr_synth_kanai_tajimi(NULL, 5, &rec, &diag), TSR_EINVAL);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(same_seed_same_record), cmocka_unit_test(other_seed_other_record),
      cmocka_unit_test(pga_and_start_at_rest), cmocka_unit_test(writes_and_reads_back),
      cmocka_unit_test(bad_options),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
