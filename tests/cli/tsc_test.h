/* Common includes for the client tests (cmocka wants these first). */
#ifndef TSC_TEST_H
#define TSC_TEST_H

#define _POSIX_C_SOURCE 200809L

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <unistd.h>

#include <cmocka.h>

#define TSC_TEST_PI 3.14159265358979323846

/* |a - b| <= tol, printing both on failure. */
#define assert_close(a, b, tol)                                                                    \
  do {                                                                                             \
    const double a_ = (a), b_ = (b);                                                               \
    if (!(a_ - b_ <= (tol) && b_ - a_ <= (tol))) {                                                 \
      print_error("%s = %.17g, want %.17g (tol %g)\n", #a, a_, b_, (double)(tol));                 \
      fail();                                                                                      \
    }                                                                                              \
  } while (0)

/* What stream f holds from its start to where it stands, NUL-terminated
 * (malloc'd); *len its length. Closes f. */
static inline char *tsc_test_slurp(FILE *f, size_t *len) {
  assert_int_equal(fflush(f), 0);
  const long n = ftell(f);
  assert_true(n >= 0);
  rewind(f);
  char *text = malloc((size_t)n + 1);
  assert_non_null(text);
  assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
  text[n] = '\0';
  fclose(f);
  *len = (size_t)n;
  return text;
}

#endif
