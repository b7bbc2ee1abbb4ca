/*
 * fuzz_robot_json: tsio_robot_parse (io/include/trishake/io.h) on arbitrary
 * text. Checks:
 *   - failure: a negative code the header lists, a non-empty one-line diag;
 *   - success: the robot passes tsk_robot_validate and tsk_model_init, its
 *     reference posture (p = 0) solves to finite values, and
 *     tsio_robot_to_json prints it so that tsio_robot_parse gives the same
 *     robot back bit for bit (the header's promise).
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "fuzz_util.h"
#include "trishake/io.h"

static void check_diag(const tsk_diag *d, int rc) {
  size_t n = strnlen(d->msg, sizeof d->msg);
  TSF_CHECK(n < sizeof d->msg, "diag not NUL-terminated (rc %d)", rc);
  TSF_CHECK(n > 0, "error %d (%s) with an empty diag", rc, tsio_strerror(rc));
}

static void check_robot_finite(const tsk_robot *r) {
  TSF_CHECK(tsf_all_finite((const double *)r, sizeof *r / sizeof(double)),
            "accepted robot has a non-finite field");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  tsk_robot r;
  memset(&r, 0x5a, sizeof r);
  tsk_robot before = r;
  tsk_diag d;
  memset(&d, 0, sizeof d);
  int rc = tsio_robot_parse((const char *)data, size, &r, &d);
  if (rc != TSK_OK) {
    TSF_CHECK(rc == TSK_EINVAL || rc == TSK_EWORKSPACE || rc == TSIO_ENOMEM,
              "unexpected code %d: %s", rc, d.msg);
    TSF_CHECK(memcmp(&r, &before, sizeof r) == 0, "*out changed on failure (%d)", rc);
    check_diag(&d, rc);
    /* NULL diag must be accepted too. */
    TSF_CHECK(tsio_robot_parse((const char *)data, size, &r, NULL) == rc,
              "a NULL diag changes the result");
    return 0;
  }
  check_robot_finite(&r);
  tsk_diag why;
  TSF_CHECK(tsk_robot_validate(&r, &why) == TSK_OK, "accepted robot fails validation: %s",
            why.msg);
  tsk_model m;
  TSF_CHECK(tsk_model_init(&m, &r, &why) == TSK_OK, "accepted robot fails model_init: %s",
            why.msg);
  const double p0[3] = {0, 0, 0};
  tsk_posture pos;
  rc = tsk_posture_solve(&m, p0, &pos, &why);
  TSF_CHECK(rc == TSK_OK, "accepted robot: reference posture fails: %d %s", rc, why.msg);
  TSF_CHECK(tsf_all_finite((const double *)&pos, sizeof pos / sizeof(double)),
            "reference posture not finite");

  /* Round trip: print, parse, compare bit for bit. */
  char small[8];
  int len = tsio_robot_to_json(&r, small, sizeof small);
  TSF_CHECK(len > 0, "to_json of an accepted robot failed: %d", len);
  char *text = malloc((size_t)len + 1);
  TSF_CHECK(text != NULL, "out of memory");
  int len2 = tsio_robot_to_json(&r, text, (size_t)len + 1);
  TSF_CHECK(len2 == len, "to_json lengths differ: %d then %d", len, len2);
  TSF_CHECK(strlen(text) == (size_t)len, "to_json wrote %zu bytes, said %d", strlen(text), len);
  TSF_CHECK(strlen(small) == sizeof small - 1, "truncated to_json is not a NUL-terminated prefix");
  tsk_robot back;
  rc = tsio_robot_parse(text, (size_t)len, &back, &why);
  TSF_CHECK(rc == TSK_OK, "printed robot does not parse back: %d %s\n%s", rc, why.msg, text);
  TSF_CHECK(memcmp(&back, &r, sizeof r) == 0, "printed robot reads back different:\n%s", text);
  free(text);
  return 0;
}
