/* Line-oriented input with line numbers for messages. */
#include "internal.h"

#include <errno.h>
#include <stdarg.h>
#include <string.h>

int tsr__lines_fail(const tsr__lines *lr, tsk_diag *diag, int err, const char *fmt, ...) {
  if (diag) {
    int len = snprintf(diag->msg, sizeof diag->msg, "%s:%lu: ", lr->label, lr->lineno);
    if (len < 0) len = 0;
    if ((size_t)len < sizeof diag->msg) {
      va_list ap;
      va_start(ap, fmt);
      vsnprintf(diag->msg + len, sizeof diag->msg - (size_t)len, fmt, ap);
      va_end(ap);
    }
  }
  return err;
}

int tsr__lines_next(tsr__lines *lr, tsk_diag *diag) {
  size_t len = 0;
  int c;
  while ((c = getc(lr->in)) != EOF && c != '\n') {
    if (c == '\0') {
      lr->lineno++;
      return tsr__lines_fail(lr, diag, TSR_EFORMAT, "NUL byte in a text file");
    }
    if (len == TSR__LINE_MAX) {
      lr->lineno++;
      return tsr__lines_fail(lr, diag, TSR_EFORMAT, "line longer than %d characters",
                             TSR__LINE_MAX);
    }
    lr->buf[len++] = (char)c;
  }
  if (ferror(lr->in)) {
    lr->lineno++;
    return tsr__lines_fail(lr, diag, TSR_EIO, "read error: %s", strerror(errno));
  }
  if (c == EOF && len == 0) return 0;
  if (len > 0 && lr->buf[len - 1] == '\r') len--;
  lr->buf[len] = '\0';
  lr->lineno++;
  return 1;
}
