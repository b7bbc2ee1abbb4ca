/* Helpers for the io tests: robot equality and throw-away files. */
#ifndef TSIO_TEST_UTIL_H
#define TSIO_TEST_UTIL_H

#define _POSIX_C_SOURCE 200809L /* mkdtemp */

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "trishake/io.h"

/* Field-by-field, exact: the tests assert that files carry doubles exactly. */
static inline void tsio_test_assert_robot_eq(const tsk_robot *a, const tsk_robot *b) {
#define EQ(f) assert_true(a->f == b->f)
  EQ(base_side_m);
  EQ(platform_side_m);
  EQ(link_length_m);
  EQ(link_com_m);
  EQ(slider_mass_kg);
  EQ(link_mass_kg);
  EQ(link_inertia_kgm2);
  EQ(platform_mass_kg);
  EQ(platform_inertia_kgm2);
  EQ(gravity_mps2[0]);
  EQ(gravity_mps2[1]);
  EQ(slider_damping_Nspm);
  EQ(limits.stroke_half_m);
  EQ(limits.force_peak_N);
  EQ(limits.speed_max_mps);
  EQ(limits.cos_phi_a_min);
  EQ(limits.cond_h_max);
#undef EQ
  /* and nothing the list above forgot */
  assert_memory_equal(a, b, sizeof *a);
}

/* A fresh directory for the test's files; the path is malloc'd. */
static inline char *tsio_test_tmpdir(void) {
  const char *base = getenv("TMPDIR");
  char tmpl[512];
  snprintf(tmpl, sizeof tmpl, "%s/tsio-test-XXXXXX", base && *base ? base : "/tmp");
  char *dir = mkdtemp(tmpl);
  assert_non_null(dir);
  char *copy = strdup(dir);
  assert_non_null(copy);
  return copy;
}

/* Writes `text` to dir/name; returns the malloc'd path. */
static inline char *tsio_test_write(const char *dir, const char *name, const char *text) {
  size_t n = strlen(dir) + strlen(name) + 2;
  char *path = malloc(n);
  assert_non_null(path);
  snprintf(path, n, "%s/%s", dir, name);
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  assert_int_equal(fputs(text, f) >= 0, 1);
  assert_int_equal(fclose(f), 0);
  return path;
}

/* msg starts with `prefix` and contains `part` (cmocka prints both on failure). */
static inline void tsio_test_assert_msg(const char *msg, const char *prefix, const char *part) {
  if (strncmp(msg, prefix, strlen(prefix)) != 0 || !strstr(msg, part)) {
    print_error("message: \"%s\"\nwanted prefix \"%s\" and \"%s\"\n", msg, prefix, part);
    fail();
  }
  /* one line */
  assert_null(strchr(msg, '\n'));
}

#endif
