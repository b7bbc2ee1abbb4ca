/* Writing robot files: tsk_robot -> JSON text that tsio_robot_parse reads
 * back to the same doubles. Formatted here rather than through json_dumps:
 * jansson prints every real with one fixed precision (0.4 as
 * 0.40000000000000002 at the 17 digits exactness needs), while a person
 * reads these files. */
#include "io_internal.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

/* snprintf-style accumulation: keeps counting once the buffer is full. */
typedef struct tsio__out {
  char *buf;
  size_t size;
  size_t len;
} tsio__out;

static void tsio__put(tsio__out *o, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void tsio__put(tsio__out *o, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  char *at = o->len < o->size ? o->buf + o->len : NULL;
  size_t room = o->len < o->size ? o->size - o->len : 0;
  int n = vsnprintf(at, room, fmt, ap);
  va_end(ap);
  if (n > 0) o->len += (size_t)n;
}

/* The shortest %.Ng (N = 1..17) that strtod reads back as v: 17 significant
 * digits always round-trip a double. */
static void tsio__shortest(double v, char out[32]) {
  /* "-0" is a JSON integer, which reads back as +0: write a real. */
  if (v == 0.0 && signbit(v)) {
    (void)snprintf(out, 32, "-0.0");
    return;
  }
  for (int prec = 1; prec <= 17; prec++) {
    (void)snprintf(out, 32, "%.*g", prec, v);
    if (strtod(out, NULL) == v) return;
  }
}

/* Members are written as ",\n" + member after the first, so the last one
 * carries no trailing comma (JSON allows none). */
static void tsio__member(tsio__out *o, int *n_written, const char *indent, const char *name,
                         const char *value) {
  tsio__put(o, "%s%s\"%s\": %s", *n_written ? ",\n" : "", indent, name, value);
  ++*n_written;
}

static void tsio__number(tsio__out *o, int *n_written, const char *indent, const char *name,
                         double v) {
  char num[32];
  tsio__shortest(v, num);
  tsio__member(o, n_written, indent, name, num);
}

int tsio_robot_to_json(const tsk_robot *r, char *buf, size_t size) {
  if (!r) return TSK_EINVAL;
  /* JSON has no NaN or infinity: refuse rather than write an unreadable file. */
  bool finite = isfinite(r->gravity_mps2[0]) && isfinite(r->gravity_mps2[1]);
#define TSIO__CHECK(f) finite = finite && isfinite(r->f);
#define TSIO__CHECK_LIMIT(f) finite = finite && isfinite(r->limits.f);
  TSIO__ROBOT_NUMBERS(TSIO__CHECK)
  TSIO__ROBOT_NUMBERS_AFTER_GRAVITY(TSIO__CHECK)
  TSIO__LIMITS_NUMBERS(TSIO__CHECK_LIMIT)
#undef TSIO__CHECK
#undef TSIO__CHECK_LIMIT
  if (!finite) return TSK_EINVAL;

  tsio__out o = {buf, buf ? size : 0, 0};
  if (o.size > 0) buf[0] = '\0';
  int n_top = 0, n_lim = 0;
  tsio__put(&o, "{\n");
#define TSIO__WRITE(f) tsio__number(&o, &n_top, "  ", #f, r->f);
  TSIO__ROBOT_NUMBERS(TSIO__WRITE)
  char g0[32], g1[32], gravity[72];
  tsio__shortest(r->gravity_mps2[0], g0);
  tsio__shortest(r->gravity_mps2[1], g1);
  (void)snprintf(gravity, sizeof gravity, "[%s, %s]", g0, g1);
  tsio__member(&o, &n_top, "  ", "gravity_mps2", gravity);
  TSIO__ROBOT_NUMBERS_AFTER_GRAVITY(TSIO__WRITE)
#undef TSIO__WRITE
  tsio__member(&o, &n_top, "  ", "limits", "{\n");
#define TSIO__WRITE(f) tsio__number(&o, &n_lim, "    ", #f, r->limits.f);
  TSIO__LIMITS_NUMBERS(TSIO__WRITE)
#undef TSIO__WRITE
  tsio__put(&o, "\n  }\n}\n");
  if (o.len > INT_MAX) return TSK_ERANGE;
  return (int)o.len;
}
