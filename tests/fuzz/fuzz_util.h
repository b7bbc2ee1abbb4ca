/*
 * Helpers shared by the fuzz harnesses (header only): a reader that takes
 * typed values off the fuzz input, and TSF_CHECK, which prints what broke and
 * aborts, so that libFuzzer (and the replay driver under CTest) reports the
 * input as a crash.
 */
#ifndef TSF_FUZZ_UTIL_H
#define TSF_FUZZ_UTIL_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TSF_CHECK(cond, ...)                                                                       \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      fprintf(stderr, "%s:%d: fuzz check failed: %s: ", __FILE__, __LINE__, #cond);                \
      fprintf(stderr, __VA_ARGS__);                                                                \
      fputc('\n', stderr);                                                                         \
      abort();                                                                                     \
    }                                                                                              \
  } while (0)

/* All n doubles finite. */
static inline int tsf_all_finite(const double *v, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

/* Index of the first non-finite double of v[0..n-1], or n. */
static inline size_t tsf_first_nonfinite(const double *v, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i])) return i;
  return n;
}

/* Consumes the fuzz input front to back; past the end every value is 0. */
typedef struct tsf_bytes {
  const uint8_t *p;
  size_t left;
} tsf_bytes;

static inline uint8_t tsf_u8(tsf_bytes *b) {
  if (!b->left) return 0;
  b->left--;
  return *b->p++;
}

static inline uint32_t tsf_u32(tsf_bytes *b) {
  uint32_t v = 0;
  for (int i = 0; i < 4; i++) v = (v << 8) | tsf_u8(b);
  return v;
}

/* Eight raw bytes as a double: every bit pattern (NaN, inf, denormals). */
static inline double tsf_raw_double(tsf_bytes *b) {
  uint8_t raw[8] = {0};
  for (int i = 0; i < 8; i++) raw[i] = tsf_u8(b);
  double d;
  memcpy(&d, raw, sizeof d);
  return d;
}

/* A double that is usually "interesting" for a physical model: one byte
 * picks a special value (0, -0, tiny, huge, NaN, inf, a denormal...), a
 * scaled small value, or eight raw bytes. `scale` is the size of a
 * reasonable value (e.g. 0.01 m). */
static inline double tsf_double(tsf_bytes *b, double scale) {
  uint8_t sel = tsf_u8(b);
  switch (sel & 0x0f) {
  case 0: return 0.0;
  case 1: return -0.0;
  case 2: return NAN;
  case 3: return (sel & 0x10) ? INFINITY : -INFINITY;
  case 4: return (sel & 0x10) ? 1e300 : -1e300;
  case 5: return (sel & 0x10) ? 4.9406564584124654e-324 : -2.2250738585072014e-308;
  case 6: return (sel & 0x10) ? 1.7976931348623157e308 : -1.7976931348623157e308;
  case 7: return (sel & 0x10) ? 1e-300 : 1e-12;
  case 8:
  case 9:
  case 10:
  case 11: {
    /* a value in (-scale, scale) */
    const unsigned hi = tsf_u8(b);
    const unsigned lo = tsf_u8(b);
    const double q = (double)(hi << 8 | lo) - 32768.0;
    return scale * q / 32768.0;
  }
  case 12: {
    /* scale times a power of ten in [1e-20, 1e20] */
    int e = (int)(tsf_u8(b) % 41) - 20;
    return ((sel & 0x10) ? -scale : scale) * pow(10.0, e);
  }
  default: return tsf_raw_double(b);
  }
}

/* A NUL-terminated copy of data[0..size-1] (the functions under test take C
 * strings; an embedded NUL just ends the string early). Never NULL unless
 * out of memory, which aborts. */
static inline char *tsf_strndup(const uint8_t *data, size_t size) {
  char *s = malloc(size + 1);
  TSF_CHECK(s != NULL, "out of memory for %zu bytes", size + 1);
  if (size) memcpy(s, data, size);
  s[size] = '\0';
  return s;
}

#endif /* TSF_FUZZ_UTIL_H */
