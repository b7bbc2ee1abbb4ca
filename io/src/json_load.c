/* Loading JSON text and files into jansson values, with positioned errors. */
#define _POSIX_C_SOURCE 200809L /* strerror_r (the XSI one, returning int) */

#include "io_internal.h"
#include "trishake/io_json.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *tsio__source_name(const char *source) { return source ? source : "<input>"; }

int tsio_json_parse(const char *source, const char *text, size_t len, json_t **root,
                    tsk_diag *diag) {
  source = tsio__source_name(source);
  *root = NULL;
  if (!text && len > 0) return tsk_diag_fail(diag, TSK_EINVAL, "%s: no text", source);
  json_error_t jerr;
  /* Duplicate keys are refused: with two "link_length_m" one would be
   * silently ignored, which is the mistake key checking exists to stop. */
  json_t *doc = json_loadb(text ? text : "", len, JSON_REJECT_DUPLICATES, &jerr);
  if (!doc) {
    if (json_error_code(&jerr) == json_error_out_of_memory)
      return tsk_diag_fail(diag, TSIO_ENOMEM, "%s: out of memory", source);
    if (jerr.line > 0)
      return tsk_diag_fail(diag, TSK_EINVAL, "%s:%d:%d: %s", source, jerr.line, jerr.column,
                        jerr.text);
    return tsk_diag_fail(diag, TSK_EINVAL, "%s: %s", source, jerr.text);
  }
  if (!json_is_object(doc)) {
    json_decref(doc);
    return tsk_diag_fail(diag, TSK_EINVAL, "%s: the top level must be a JSON object", source);
  }
  *root = doc;
  return TSK_OK;
}

/* Reads the whole file into a malloc'd buffer. Reads to EOF rather than
 * trusting a size from stat, so pipes and /dev/stdin work too. */
static int tsio__read_file(const char *path, char **text_out, size_t *len_out, tsk_diag *diag) {
  char why[128];
  FILE *f = fopen(path, "rb");
  if (!f) {
    int e = errno;
    if (strerror_r(e, why, sizeof why) != 0) (void)snprintf(why, sizeof why, "errno %d", e);
    return tsk_diag_fail(diag, TSIO_EIO, "%s: %s", path, why);
  }
  size_t cap = 4096, len = 0;
  char *buf = malloc(cap);
  int rc = buf ? TSK_OK : tsk_diag_fail(diag, TSIO_ENOMEM, "%s: out of memory", path);
  while (rc == TSK_OK) {
    if (len == cap) {
      if (cap > TSIO_JSON_FILE_MAX) {
        rc = tsk_diag_fail(diag, TSK_ERANGE, "%s: larger than %zu bytes", path,
                        (size_t)TSIO_JSON_FILE_MAX);
        break;
      }
      char *bigger = realloc(buf, cap * 2);
      if (!bigger) {
        rc = tsk_diag_fail(diag, TSIO_ENOMEM, "%s: out of memory", path);
        break;
      }
      buf = bigger;
      cap *= 2;
    }
    size_t got = fread(buf + len, 1, cap - len, f);
    len += got;
    if (got == 0) {
      if (ferror(f)) {
        int e = errno;
        if (strerror_r(e, why, sizeof why) != 0) (void)snprintf(why, sizeof why, "errno %d", e);
        rc = tsk_diag_fail(diag, TSIO_EIO, "%s: %s", path, why);
      }
      break;
    }
  }
  if (rc == TSK_OK && len > TSIO_JSON_FILE_MAX)
    rc =
        tsk_diag_fail(diag, TSK_ERANGE, "%s: larger than %zu bytes", path, (size_t)TSIO_JSON_FILE_MAX);
  (void)fclose(f); /* read-only: a close error cannot lose data */
  if (rc != TSK_OK) {
    free(buf);
    return rc;
  }
  *text_out = buf;
  *len_out = len;
  return TSK_OK;
}

int tsio_json_load_file(const char *path, json_t **root, tsk_diag *diag) {
  *root = NULL;
  if (!path) return tsk_diag_fail(diag, TSK_EINVAL, "no file name");
  char *text = NULL;
  size_t len = 0;
  int rc = tsio__read_file(path, &text, &len, diag);
  if (rc) return rc;
  rc = tsio_json_parse(path, text, len, root, diag);
  free(text);
  return rc;
}
