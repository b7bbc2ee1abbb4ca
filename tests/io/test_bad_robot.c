/* Every kind of bad robot file is refused with one line that names the file,
 * the line (for malformed JSON) or the key path, and what is wrong. */
#include "io_test_util.h"

typedef struct bad_case {
  const char *what;
  const char *text;
  int rc;
  const char *after_path; /* the message is "<path>" + this ... */
  const char *contains;   /* ... and contains this */
} bad_case;

static const bad_case cases[] = {
    {"unknown key", "{\"link_lenght_m\": 0.16}", TSK_EINVAL, ": link_lenght_m: unknown key", ""},
    {"unknown key in limits", "{\"limits\": {\"stroke_half\": 0.01}}", TSK_EINVAL,
     ": limits.stroke_half: unknown key", ""},
    {"string for a number", "{\n  \"base_side_m\": 0.4,\n  \"link_length_m\": \"0.16\"\n}",
     TSK_EINVAL, ": link_length_m: must be a number, got a string", ""},
    {"null for a number", "{\"platform_mass_kg\": null}", TSK_EINVAL,
     ": platform_mass_kg: must be a number, got null", ""},
    {"boolean for a limit", "{\"limits\": {\"cond_h_max\": true}}", TSK_EINVAL,
     ": limits.cond_h_max: must be a number, got true", ""},
    {"NaN (not JSON)", "{\n  \"base_side_m\": 0.4,\n  \"link_length_m\": NaN\n}", TSK_EINVAL,
     ":3:", "invalid token"},
    {"infinite number", "{\n  \"link_length_m\": 1e999\n}", TSK_EINVAL, ":2:", "overflow"},
    {"negative mass", "{\"link_mass_kg\": -0.5}", TSK_EINVAL, ": link_mass_kg: ", "-0.5"},
    {"truncated JSON", "{\n  \"base_side_m\": 0.4,\n  \"limits\": {\n", TSK_EINVAL,
     ":4:", "end of file"},
    {"empty file", "", TSK_EINVAL, ":", "expected"},
    {"link too short for the geometry", "{\"link_length_m\": 0.05, \"link_com_m\": 0.025}",
     TSK_EWORKSPACE, ": link_length_m: ", "reach"},
    {"limits not an object", "{\"limits\": 262}", TSK_EINVAL,
     ": limits: must be an object, got an integer", ""},
    {"gravity of the wrong length", "{\"gravity_mps2\": [0]}", TSK_EINVAL,
     ": gravity_mps2: must be an array of 2 numbers, got 1", ""},
    {"gravity with a string", "{\"gravity_mps2\": [0, \"x\"]}", TSK_EINVAL,
     ": gravity_mps2[1]: must be a number, got a string", ""},
    {"duplicate key", "{\"link_mass_kg\": 0.6,\n \"link_mass_kg\": 0.7}", TSK_EINVAL,
     ":2:", "duplicate"},
    {"top level not an object", "[0.4, 0.11]", TSK_EINVAL, ": the top level must be a JSON object",
     ""},
};

static void test_each_bad_file(void **state) {
  (void)state;
  char *dir = tsio_test_tmpdir();
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const bad_case *c = &cases[i];
    char *path = tsio_test_write(dir, "robot.json", c->text);
    tsk_robot r = tsk_robot_default();
    tsk_diag diag = {{0}};
    int rc = tsio_robot_load(path, &r, &diag);
    print_message("%s: %s\n", c->what, diag.msg);
    assert_int_equal(rc, c->rc);
    char prefix[600];
    snprintf(prefix, sizeof prefix, "%s%s", path, c->after_path);
    tsio_test_assert_msg(diag.msg, prefix, c->contains);
    assert_int_equal(remove(path), 0);
    free(path);
  }
  assert_int_equal(rmdir(dir), 0);
  free(dir);
}

static void test_missing_file(void **state) {
  (void)state;
  char *dir = tsio_test_tmpdir();
  char path[600];
  snprintf(path, sizeof path, "%s/absent.json", dir);
  tsk_robot r;
  tsk_diag diag = {{0}};
  assert_int_equal(tsio_robot_load(path, &r, &diag), TSIO_EIO);
  char prefix[640];
  snprintf(prefix, sizeof prefix, "%s: ", path);
  tsio_test_assert_msg(diag.msg, prefix, "No such file");
  /* a directory is not a robot file either */
  assert_int_equal(tsio_robot_load(dir, &r, &diag), TSIO_EIO);
  tsio_test_assert_msg(diag.msg, dir, "directory");
  assert_string_equal(tsio_strerror(TSIO_EIO), "cannot read file");
  assert_int_equal(rmdir(dir), 0);
  free(dir);
}

/* Text (not a file) is named "<input>" in messages. */
static void test_parse_names_input(void **state) {
  (void)state;
  const char *text = "{\"limits\": {\"force_peak_N\": \"262\"}}";
  tsk_robot r;
  tsk_diag diag = {{0}};
  assert_int_equal(tsio_robot_parse(text, strlen(text), &r, &diag), TSK_EINVAL);
  assert_string_equal(diag.msg, "<input>: limits.force_peak_N: must be a number, got a string");
  /* len is honoured: the text need not be NUL-terminated */
  assert_int_equal(tsio_robot_parse("{}xyz", 2, &r, &diag), TSK_OK);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_each_bad_file),
      cmocka_unit_test(test_missing_file),
      cmocka_unit_test(test_parse_names_input),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
