/* The shipped robot file io/robots/paper-3prr.json is the paper's robot:
 * loading it gives exactly tsk_robot_default(), and it spells out every
 * field (a file relying on defaults would not document the robot). */
#include "io_test_util.h"
#include "trishake/io_json.h"

static void test_loads_to_default(void **state) {
  (void)state;
  tsk_robot r;
  memset(&r, 0xff, sizeof r);
  tsk_diag diag = {{0}};
  int rc = tsio_robot_load(TSIO_TEST_PAPER_ROBOT, &r, &diag);
  if (rc) print_error("%s\n", diag.msg);
  assert_int_equal(rc, TSK_OK);
  const tsk_robot def = tsk_robot_default();
  tsio_test_assert_robot_eq(&r, &def);
}

/* Every key the writer knows (all of tsk_robot) appears in the file. */
static void assert_has_all_keys(json_t *want, json_t *have, const char *path) {
  const char *key;
  json_t *v;
  json_object_foreach(want, key, v) {
    json_t *h = json_object_get(have, key);
    if (!h) {
      print_error("paper-3prr.json lacks %s%s\n", path, key);
      fail();
    }
    if (json_is_object(v)) assert_has_all_keys(v, h, "limits.");
  }
}

static void test_spells_out_every_field(void **state) {
  (void)state;
  char text[4096];
  const tsk_robot def = tsk_robot_default();
  int len = tsio_robot_to_json(&def, text, sizeof text);
  assert_true(len > 0 && (size_t)len < sizeof text);
  json_t *want = NULL, *have = NULL;
  tsk_diag diag;
  assert_int_equal(tsio_json_parse("to_json", text, (size_t)len, &want, &diag), TSK_OK);
  assert_int_equal(tsio_json_load_file(TSIO_TEST_PAPER_ROBOT, &have, &diag), TSK_OK);
  assert_has_all_keys(want, have, "");
  assert_int_equal(json_object_size(have), json_object_size(want));
  json_decref(want);
  json_decref(have);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_loads_to_default),
      cmocka_unit_test(test_spells_out_every_field),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
