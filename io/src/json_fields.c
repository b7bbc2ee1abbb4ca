/* Typed reading of JSON object members, with messages naming the key path. */
#include "io_internal.h"
#include "trishake/io_json.h"

#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void tsio_json_ctx_init(tsio_json_ctx *c, const char *source, tsk_diag *diag) {
  c->source = source ? source : "<input>";
  c->path[0] = '\0';
  c->diag = diag;
}

int tsio_json_fail(const tsio_json_ctx *c, const char *key, const char *fmt, ...) {
  if (!c->diag) return TSK_EINVAL;
  char what[192];
  va_list ap;
  va_start(ap, fmt);
  (void)vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  const char *dot = c->path[0] && key ? "." : "";
  const char *k = key ? key : "";
  const char *sep = c->path[0] || key ? ": " : "";
  return tsk_diag_fail(c->diag, TSK_EINVAL, "%s: %s%s%s%s%s", c->source, c->path, dot, k, sep, what);
}

/* What a value is, for "must be a number, got string". */
static const char *tsio__type_name(const json_t *v) {
  switch (json_typeof(v)) {
  case JSON_OBJECT:
    return "an object";
  case JSON_ARRAY:
    return "an array";
  case JSON_STRING:
    return "a string";
  case JSON_INTEGER:
    return "an integer";
  case JSON_REAL:
    return "a real";
  case JSON_TRUE:
    return "true";
  case JSON_FALSE:
    return "false";
  case JSON_NULL:
    return "null";
  }
  return "an unknown value";
}

/* The member `key`, or NULL: then returns through *rc 0 (absent, optional)
 * or TSK_EINVAL (absent, required). */
static json_t *tsio__member(const tsio_json_ctx *c, json_t *obj, const char *key, bool required,
                            int *rc) {
  json_t *v = json_is_object(obj) ? json_object_get(obj, key) : NULL;
  if (v) return v;
  *rc = required ? tsio_json_fail(c, key, "required but missing") : 0;
  return NULL;
}

int tsio_json_check_keys(const tsio_json_ctx *c, json_t *obj, const char *const known[]) {
  if (!json_is_object(obj)) return tsio_json_fail(c, NULL, "must be an object");
  const char *key;
  json_t *v;
  json_object_foreach(obj, key, v) {
    (void)v;
    bool found = false;
    for (size_t i = 0; known[i] && !found; i++)
      found = strcmp(known[i], key) == 0;
    if (!found) return tsio_json_fail(c, key, "unknown key");
  }
  return TSK_OK;
}

/* One number, checked, without storing it: shared by the scalar and array
 * getters so both refuse the same things. */
static int tsio__number(const tsio_json_ctx *c, const json_t *v, const char *name, double *out) {
  if (!json_is_number(v))
    return tsio_json_fail(c, name, "must be a number, got %s", tsio__type_name(v));
  double x = json_number_value(v);
  /* jansson never produces NaN or inf from text, but a caller may hand us a
   * json_t it built; the check costs nothing. */
  if (!isfinite(x)) return tsio_json_fail(c, name, "must be finite");
  *out = x;
  return TSK_OK;
}

int tsio_json_get_number(const tsio_json_ctx *c, json_t *obj, const char *key, double *dst,
                         bool required) {
  int rc;
  json_t *v = tsio__member(c, obj, key, required, &rc);
  if (!v) return rc;
  double x;
  rc = tsio__number(c, v, key, &x);
  if (rc) return rc;
  *dst = x;
  return 1;
}

int tsio_json_get_numbers(const tsio_json_ctx *c, json_t *obj, const char *key, double *dst,
                          size_t n, bool required) {
  int rc;
  json_t *v = tsio__member(c, obj, key, required, &rc);
  if (!v) return rc;
  if (!json_is_array(v))
    return tsio_json_fail(c, key, "must be an array of %zu numbers, got %s", n, tsio__type_name(v));
  if (json_array_size(v) != n)
    return tsio_json_fail(c, key, "must be an array of %zu numbers, got %zu", n,
                          json_array_size(v));
  double tmp[16];
  if (n > sizeof tmp / sizeof tmp[0]) return tsio_json_fail(c, key, "array too long to read");
  for (size_t i = 0; i < n; i++) {
    char name[96];
    (void)snprintf(name, sizeof name, "%s[%zu]", key, i);
    rc = tsio__number(c, json_array_get(v, i), name, &tmp[i]);
    if (rc) return rc;
  }
  memcpy(dst, tmp, n * sizeof *dst);
  return 1;
}

int tsio_json_get_uint(const tsio_json_ctx *c, json_t *obj, const char *key, uint64_t min,
                       uint64_t max, uint64_t *dst, bool required) {
  int rc;
  json_t *v = tsio__member(c, obj, key, required, &rc);
  if (!v) return rc;
  if (!json_is_integer(v))
    return tsio_json_fail(c, key, "must be an integer in [%" PRIu64 ", %" PRIu64 "], got %s", min,
                          max, tsio__type_name(v));
  json_int_t x = json_integer_value(v);
  if (x < 0 || (uint64_t)x < min || (uint64_t)x > max)
    return tsio_json_fail(
        c, key, "must be an integer in [%" PRIu64 ", %" PRIu64 "], got %" JSON_INTEGER_FORMAT, min,
        max, x);
  *dst = (uint64_t)x;
  return 1;
}

int tsio_json_get_bool(const tsio_json_ctx *c, json_t *obj, const char *key, bool *dst,
                       bool required) {
  int rc;
  json_t *v = tsio__member(c, obj, key, required, &rc);
  if (!v) return rc;
  if (!json_is_boolean(v))
    return tsio_json_fail(c, key, "must be true or false, got %s", tsio__type_name(v));
  *dst = json_is_true(v);
  return 1;
}

int tsio_json_get_string(const tsio_json_ctx *c, json_t *obj, const char *key, char *buf,
                         size_t size, bool required) {
  int rc;
  json_t *v = tsio__member(c, obj, key, required, &rc);
  if (!v) return rc;
  if (!json_is_string(v))
    return tsio_json_fail(c, key, "must be a string, got %s", tsio__type_name(v));
  size_t len = json_string_length(v);
  if (size == 0 || len > size - 1)
    return tsio_json_fail(c, key, "must be at most %zu bytes long, got %zu", size ? size - 1 : 0,
                          len);
  const char *text = json_string_value(v);
  /* jansson refuses "\u0000" when parsing, but a json_t built in code may
   * hold one, and a C string would silently end there. */
  if (memchr(text, '\0', len)) return tsio_json_fail(c, key, "must not contain a NUL byte");
  memcpy(buf, text, len);
  buf[len] = '\0';
  return 1;
}

int tsio_json_get_object(const tsio_json_ctx *c, json_t *obj, const char *key, json_t **child,
                         tsio_json_ctx *child_ctx, bool required) {
  int rc;
  json_t *v = tsio__member(c, obj, key, required, &rc);
  if (!v) return rc;
  if (!json_is_object(v))
    return tsio_json_fail(c, key, "must be an object, got %s", tsio__type_name(v));
  tsio_json_ctx sub = *c;
  int n = snprintf(sub.path, sizeof sub.path, "%s%s%s", c->path, c->path[0] ? "." : "", key);
  if (n < 0 || (size_t)n >= sizeof sub.path) return tsio_json_fail(c, key, "nested too deeply");
  *child = v;
  *child_ctx = sub;
  return 1;
}
