/* The typed JSON getters the robot reader and the daemon's config share:
 * present / absent / required, types, ranges, key paths in messages. */
#include "io_test_util.h"
#include "trishake/io_json.h"

typedef struct fixture {
  json_t *root;
  tsk_diag diag;
  tsio_json_ctx c;
} fixture;

static int setup(void **state) {
  static const char text[] =
      "{\"rate_hz\": 250, \"gain\": -1.5, \"name\": \"bench-1\", \"on\": true, \"n\": 7,"
      " \"dds\": {\"domain_id\": 300, \"qos\": {\"depth\": \"x\"}}, \"arr\": [1, 2, 3]}";
  fixture *f = calloc(1, sizeof *f);
  assert_non_null(f);
  assert_int_equal(tsio_json_parse("cfg.json", text, sizeof text - 1, &f->root, &f->diag), TSK_OK);
  tsio_json_ctx_init(&f->c, "cfg.json", &f->diag);
  *state = f;
  return 0;
}

static int teardown(void **state) {
  fixture *f = *state;
  json_decref(f->root);
  free(f);
  return 0;
}

static void test_number(void **state) {
  fixture *f = *state;
  double v = 42.0;
  assert_int_equal(tsio_json_get_number(&f->c, f->root, "gain", &v, true), 1);
  assert_true(v == -1.5);
  assert_int_equal(tsio_json_get_number(&f->c, f->root, "rate_hz", &v, true), 1);
  assert_true(v == 250.0);
  v = 42.0;
  assert_int_equal(tsio_json_get_number(&f->c, f->root, "absent", &v, false), 0);
  assert_true(v == 42.0);
  assert_int_equal(tsio_json_get_number(&f->c, f->root, "absent", &v, true), TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: absent: required but missing");
  assert_int_equal(tsio_json_get_number(&f->c, f->root, "name", &v, true), TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: name: must be a number, got a string");
  assert_true(v == 42.0);
}

static void test_uint(void **state) {
  fixture *f = *state;
  uint64_t n = 0;
  assert_int_equal(tsio_json_get_uint(&f->c, f->root, "n", 1, 10, &n, true), 1);
  assert_int_equal(n, 7);
  assert_int_equal(tsio_json_get_uint(&f->c, f->root, "n", 8, 10, &n, true), TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: n: must be an integer in [8, 10], got 7");
  assert_int_equal(tsio_json_get_uint(&f->c, f->root, "gain", 0, 10, &n, true), TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: gain: must be an integer in [0, 10], got a real");
  assert_int_equal(n, 7);
}

static void test_bool_and_string(void **state) {
  fixture *f = *state;
  bool on = false;
  assert_int_equal(tsio_json_get_bool(&f->c, f->root, "on", &on, true), 1);
  assert_true(on);
  assert_int_equal(tsio_json_get_bool(&f->c, f->root, "n", &on, true), TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: n: must be true or false, got an integer");

  char buf[8] = "";
  assert_int_equal(tsio_json_get_string(&f->c, f->root, "name", buf, sizeof buf, true), 1);
  assert_string_equal(buf, "bench-1");
  char tiny[7] = "keep";
  assert_int_equal(tsio_json_get_string(&f->c, f->root, "name", tiny, sizeof tiny, true),
                   TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: name: must be at most 6 bytes long, got 7");
  assert_string_equal(tiny, "keep");
}

static void test_nested_paths(void **state) {
  fixture *f = *state;
  json_t *dds = NULL, *qos = NULL;
  tsio_json_ctx dc, qc;
  assert_int_equal(tsio_json_get_object(&f->c, f->root, "dds", &dds, &dc, true), 1);
  assert_string_equal(dc.path, "dds");
  uint64_t id = 0;
  assert_int_equal(tsio_json_get_uint(&dc, dds, "domain_id", 0, 232, &id, true), TSK_EINVAL);
  assert_string_equal(f->diag.msg,
                      "cfg.json: dds.domain_id: must be an integer in [0, 232], got 300");
  assert_int_equal(tsio_json_get_object(&dc, dds, "qos", &qos, &qc, true), 1);
  double depth;
  assert_int_equal(tsio_json_get_number(&qc, qos, "depth", &depth, true), TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: dds.qos.depth: must be a number, got a string");
  assert_int_equal(tsio_json_fail(&qc, NULL, "too deep"), TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: dds.qos: too deep");
  assert_int_equal(tsio_json_get_object(&f->c, f->root, "gain", &dds, &dc, true), TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: gain: must be an object, got a real");
}

static void test_numbers_array(void **state) {
  fixture *f = *state;
  double v[3] = {0, 0, 0};
  assert_int_equal(tsio_json_get_numbers(&f->c, f->root, "arr", v, 3, true), 1);
  assert_true(v[0] == 1.0 && v[1] == 2.0 && v[2] == 3.0);
  double w[2] = {9, 9};
  assert_int_equal(tsio_json_get_numbers(&f->c, f->root, "arr", w, 2, true), TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: arr: must be an array of 2 numbers, got 3");
  assert_true(w[0] == 9.0 && w[1] == 9.0);
}

static void test_check_keys(void **state) {
  fixture *f = *state;
  static const char *const all[] = {"rate_hz", "gain", "name", "on", "n", "dds", "arr", NULL};
  assert_int_equal(tsio_json_check_keys(&f->c, f->root, all), TSK_OK);
  static const char *const some[] = {"rate_hz", "gain", "name", NULL};
  assert_int_equal(tsio_json_check_keys(&f->c, f->root, some), TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: on: unknown key");
  /* a key with control characters still gives a one-line message */
  json_t *odd = json_pack("{s:i}", "a\nb\tc", 1);
  assert_non_null(odd);
  assert_int_equal(tsio_json_check_keys(&f->c, odd, some), TSK_EINVAL);
  assert_string_equal(f->diag.msg, "cfg.json: a?b?c: unknown key");
  json_decref(odd);
  /* a NULL diag is allowed everywhere */
  tsio_json_ctx quiet;
  tsio_json_ctx_init(&quiet, NULL, NULL);
  assert_int_equal(tsio_json_check_keys(&quiet, f->root, some), TSK_EINVAL);
}

static void test_syntax_error_position(void **state) {
  (void)state;
  json_t *root = (json_t *)1;
  tsk_diag diag;
  static const char text[] = "{\n  \"a\": 1,\n  \"b\": ]\n}";
  assert_int_equal(tsio_json_parse("cfg.json", text, sizeof text - 1, &root, &diag), TSK_EINVAL);
  assert_null(root);
  tsio_test_assert_msg(diag.msg, "cfg.json:3:", "unexpected");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(test_number, setup, teardown),
      cmocka_unit_test_setup_teardown(test_uint, setup, teardown),
      cmocka_unit_test_setup_teardown(test_bool_and_string, setup, teardown),
      cmocka_unit_test_setup_teardown(test_nested_paths, setup, teardown),
      cmocka_unit_test_setup_teardown(test_numbers_array, setup, teardown),
      cmocka_unit_test_setup_teardown(test_check_keys, setup, teardown),
      cmocka_unit_test(test_syntax_error_position),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
