/* trishake synth is repeatable: the same options and seed write the same
 * bytes; another seed writes another record. */
#include "rcli_test.h"

static char *synth_text(const char *dir, const char *name, const char *seed, const char *env) {
  char *path = cli_path(dir, name);
  const char *args[] = {"synth", "--seed", seed, "--duration", "6", "--dt", "0.01",
                        "--pga-g", "0.3", "--envelope", env, NULL};
  rcli_synth(args, path);
  char *text = cli_read_file(path, NULL);
  assert_non_null(text);
  assert_int_equal(remove(path), 0);
  free(path);
  return text;
}

static void test_same_seed_same_file(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  static const char *const envs[] = {"saragoni-hart", "jennings", "none"};
  for (size_t i = 0; i < 3; i++) {
    char *a = synth_text(dir, "a.AT2", "42", envs[i]);
    char *b = synth_text(dir, "b.AT2", "42", envs[i]);
    assert_string_equal(a, b);
    free(a);
    free(b);
  }
  assert_int_equal(rmdir(dir), 0);
  free(dir);
}

static void test_other_seed_other_file(void **state) {
  (void)state;
  char *dir = cli_tmpdir();
  char *a = synth_text(dir, "a.AT2", "42", "saragoni-hart");
  char *b = synth_text(dir, "b.AT2", "43", "saragoni-hart");
  /* Same header up to the name line, different samples. */
  assert_true(strlen(a) > 1000 && strcmp(a, b) != 0);
  const char *data_a = strstr(a, "SEC\n"), *data_b = strstr(b, "SEC\n");
  assert_non_null(data_a);
  assert_non_null(data_b);
  assert_true(strcmp(data_a, data_b) != 0);
  free(a);
  free(b);
  assert_int_equal(rmdir(dir), 0);
  free(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_same_seed_same_file),
      cmocka_unit_test(test_other_seed_other_file),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
