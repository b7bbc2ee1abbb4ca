/*
 * fuzz_json_fields: the typed JSON getters every reader in trishake shares
 * (io/include/trishake/io_json.h), on an arbitrary document.
 *
 * tsio_json_parse the input; then, for every member of every object (nested
 * objects through tsio_json_get_object, up to a depth bound), call each
 * getter with that key and with a missing one, with several bounds and
 * buffer sizes, and check the header's contract:
 *   - a getter returns 1 (stored), 0 (absent, optional: *dst untouched) or
 *     TSK_EINVAL (diag filled, *dst untouched); nothing else;
 *   - a stored number is finite, a stored uint is within [min, max], a stored
 *     string is NUL-terminated, fits, and equals jansson's value;
 *   - get_numbers is all or nothing;
 *   - check_keys accepts exactly the objects whose keys are all known.
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "fuzz_util.h"
#include "trishake/io.h"
#include "trishake/io_json.h"

enum { MAX_DEPTH = 12, MAX_MEMBERS = 64 };
#define CANARY 0x5a

static void check_rc(int rc, const tsk_diag *d, const char *what) {
  TSF_CHECK(rc == 0 || rc == 1 || rc == TSK_EINVAL, "%s: unexpected return %d", what, rc);
  if (rc == TSK_EINVAL) {
    size_t n = strnlen(d->msg, sizeof d->msg);
    TSF_CHECK(n > 0 && n < sizeof d->msg, "%s: EINVAL with an empty or unterminated diag", what);
  }
}

static bool untouched(const void *p, size_t n) {
  const uint8_t *b = p;
  for (size_t i = 0; i < n; i++)
    if (b[i] != CANARY) return false;
  return true;
}

static void getters(const tsio_json_ctx *c, json_t *obj, const char *key, bool required) {
  tsk_diag *d = c->diag;
  json_t *v = json_object_get(obj, key);

  double x;
  memset(&x, CANARY, sizeof x);
  int rc = tsio_json_get_number(c, obj, key, &x, required);
  check_rc(rc, d, "get_number");
  if (rc == 1) {
    TSF_CHECK(isfinite(x), "get_number stored a non-finite value for \"%s\"", key);
    TSF_CHECK(v && json_is_number(v) && x == json_number_value(v), "get_number: wrong value");
  } else {
    TSF_CHECK(untouched(&x, sizeof x), "get_number touched *dst on %d", rc);
  }
  TSF_CHECK(rc != 0 || (!v && !required), "get_number: 0 for a present or required key");

  static const size_t ns[] = {0, 1, 2, 3, 5, 16, 17, 1000};
  for (size_t k = 0; k < sizeof ns / sizeof ns[0]; k++) {
    double arr[20];
    memset(arr, CANARY, sizeof arr);
    const size_t n = ns[k];
    double *dst = n <= 20 ? arr : NULL;
    if (!dst) {
      /* n > the getter's own scratch: it must refuse before writing. */
      if (!v || !json_is_array(v) || json_array_size(v) != n) continue;
      dst = arr; /* never written: the getter refuses n > 16 */
    }
    rc = tsio_json_get_numbers(c, obj, key, dst, n, required);
    check_rc(rc, d, "get_numbers");
    if (rc == 1) {
      TSF_CHECK(n <= 16, "get_numbers accepted n = %zu", n);
      TSF_CHECK(json_is_array(v) && json_array_size(v) == n, "get_numbers: wrong size stored");
      for (size_t i = 0; i < n; i++)
        TSF_CHECK(isfinite(arr[i]) && arr[i] == json_number_value(json_array_get(v, i)),
                  "get_numbers: element %zu wrong", i);
      TSF_CHECK(untouched(arr + n, sizeof arr - n * sizeof arr[0]), "get_numbers wrote past n");
    } else {
      TSF_CHECK(untouched(arr, sizeof arr), "get_numbers wrote on failure (%d)", rc);
    }
  }

  static const uint64_t bounds[][2] = {
      {0, UINT64_MAX}, {1, 232}, {5, 5}, {10, 3}, {0, 0}, {(uint64_t)INT64_MAX, UINT64_MAX}};
  for (size_t k = 0; k < sizeof bounds / sizeof bounds[0]; k++) {
    uint64_t u;
    memset(&u, CANARY, sizeof u);
    rc = tsio_json_get_uint(c, obj, key, bounds[k][0], bounds[k][1], &u, required);
    check_rc(rc, d, "get_uint");
    if (rc == 1) {
      TSF_CHECK(u >= bounds[k][0] && u <= bounds[k][1],
                "get_uint stored %" PRIu64 " outside [%" PRIu64 ", %" PRIu64 "]", u,
                bounds[k][0], bounds[k][1]);
      TSF_CHECK(json_is_integer(v) && (uint64_t)json_integer_value(v) == u, "get_uint: wrong value");
    } else {
      TSF_CHECK(untouched(&u, sizeof u), "get_uint touched *dst on %d", rc);
    }
  }

  bool bv;
  memset(&bv, CANARY, sizeof bv);
  rc = tsio_json_get_bool(c, obj, key, &bv, required);
  check_rc(rc, d, "get_bool");
  if (rc == 1) {
    TSF_CHECK(json_is_boolean(v) && bv == json_is_true(v), "get_bool: wrong value");
  } else {
    TSF_CHECK(untouched(&bv, sizeof bv), "get_bool touched *dst on %d", rc);
  }

  static const size_t sizes[] = {0, 1, 2, 8, 128, 512};
  for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
    char buf[520];
    memset(buf, CANARY, sizeof buf);
    const size_t size = sizes[k];
    rc = tsio_json_get_string(c, obj, key, size ? buf : NULL, size, required);
    check_rc(rc, d, "get_string");
    if (rc == 1) {
      TSF_CHECK(size > 0, "get_string stored into a 0-byte buffer");
      size_t len = strnlen(buf, size);
      TSF_CHECK(len < size, "get_string: no NUL within %zu bytes", size);
      TSF_CHECK(json_is_string(v) && json_string_length(v) == len &&
                    memcmp(json_string_value(v), buf, len) == 0,
                "get_string: stored text differs from the document's (data lost?)");
      TSF_CHECK(untouched(buf + len + 1, sizeof buf - len - 1), "get_string wrote past the NUL");
    } else {
      TSF_CHECK(untouched(buf, sizeof buf), "get_string wrote on failure (%d)", rc);
    }
  }
}

static void walk(const tsio_json_ctx *c, json_t *obj, int depth) {
  /* check_keys: all known when we list them all; the first refused when
   * one is left out. */
  const char *known[MAX_MEMBERS + 1];
  size_t nk = 0;
  const char *key;
  json_t *val;
  json_object_foreach(obj, key, val) {
    (void)val;
    if (nk == MAX_MEMBERS) break;
    known[nk++] = key;
  }
  known[nk] = NULL;
  int rc = tsio_json_check_keys(c, obj, known);
  if (json_object_size(obj) <= MAX_MEMBERS)
    TSF_CHECK(rc == TSK_OK, "check_keys refused a document whose keys are all known (%s)",
              c->diag->msg);
  else
    TSF_CHECK(rc == TSK_EINVAL, "check_keys accepted an unknown key");
  if (nk > 0) {
    rc = tsio_json_check_keys(c, obj, known + 1); /* the first key is now unknown */
    /* ...unless it is repeated later in the list (it cannot be: no duplicates) */
    TSF_CHECK(rc == TSK_EINVAL, "check_keys accepted key \"%s\" left out of the list", known[0]);
  }
  static const char *const none[] = {NULL};
  rc = tsio_json_check_keys(c, obj, none);
  TSF_CHECK(rc == (json_object_size(obj) ? TSK_EINVAL : TSK_OK), "check_keys with no keys: %d",
            rc);

  getters(c, obj, "\x01missing\x02", false);
  getters(c, obj, "\x01missing\x02", true);
  size_t n = 0;
  json_object_foreach(obj, key, val) {
    if (n++ == MAX_MEMBERS) break;
    getters(c, obj, key, n & 1);
    json_t *child = NULL;
    tsio_json_ctx sub;
    memset(&sub, CANARY, sizeof sub);
    rc = tsio_json_get_object(c, obj, key, &child, &sub, false);
    check_rc(rc, c->diag, "get_object");
    if (rc == 1) {
      TSF_CHECK(child == val && json_is_object(child), "get_object: wrong child");
      TSF_CHECK(strnlen(sub.path, sizeof sub.path) < sizeof sub.path, "child path unterminated");
      TSF_CHECK(sub.source == c->source && sub.diag == c->diag, "child ctx lost source or diag");
      if (depth < MAX_DEPTH) walk(&sub, child, depth + 1);
    } else {
      TSF_CHECK(untouched(&sub, sizeof sub), "get_object touched *child_ctx on %d", rc);
    }
    (void)tsio_json_fail(c, key, "fuzz %s %d", key, depth);
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  tsk_diag d;
  memset(&d, 0, sizeof d);
  json_t *root = (json_t *)&d; /* must become NULL on failure */
  const char *source = (size & 1) ? NULL : "fuzz.json";
  int rc = tsio_json_parse(source, (const char *)data, size, &root, &d);
  if (rc != TSK_OK) {
    TSF_CHECK(rc == TSK_EINVAL || rc == TSIO_ENOMEM, "tsio_json_parse: unexpected %d", rc);
    TSF_CHECK(root == NULL, "*root not NULL on failure");
    size_t n = strnlen(d.msg, sizeof d.msg);
    TSF_CHECK(n > 0 && n < sizeof d.msg, "parse error with an empty diag");
    return 0;
  }
  TSF_CHECK(root && json_is_object(root), "parse gave a non-object top level");
  tsio_json_ctx c;
  tsio_json_ctx_init(&c, source, &d);
  TSF_CHECK(strcmp(c.source, source ? source : "<input>") == 0 && c.path[0] == '\0',
            "ctx_init: wrong source or path");
  walk(&c, root, 0);
  /* The same with no diag at all. */
  tsio_json_ctx quiet;
  tsio_json_ctx_init(&quiet, source, NULL);
  (void)tsio_json_fail(&quiet, NULL, "x");
  json_decref(root);
  return 0;
}
