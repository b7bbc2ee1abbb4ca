/* Error codes: descriptions and names, one table for both. */
#include "internal.h"

#include <stdio.h>

static const struct {
  int code;
  const char *name;
  const char *text;
} tsk__errors[] = {
    {TSK_OK, "TSK_OK", "success"},
    {TSK_EINVAL, "TSK_EINVAL", "invalid argument"},
    {TSK_EWORKSPACE, "TSK_EWORKSPACE", "pose outside the workspace"},
    {TSK_ESINGULAR, "TSK_ESINGULAR", "singular posture"},
    {TSK_ENOCONVERGE, "TSK_ENOCONVERGE", "forward displacement did not converge"},
    {TSK_ENOASSEMBLY, "TSK_ENOASSEMBLY", "no assembly reaches these actuator positions"},
    {TSK_ERANGE, "TSK_ERANGE", "value out of range"},
};

const char *tsk_strerror(int err) {
  for (size_t i = 0; i < sizeof tsk__errors / sizeof tsk__errors[0]; i++)
    if (tsk__errors[i].code == err) return tsk__errors[i].text;
  return "unknown error";
}

const char *tsk_err_name(int err) {
  for (size_t i = 0; i < sizeof tsk__errors / sizeof tsk__errors[0]; i++)
    if (tsk__errors[i].code == err) return tsk__errors[i].name;
  return "TSK_UNKNOWN";
}

int tsk_diag_fail(tsk_diag *diag, int err, const char *fmt, ...) {
  if (diag) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(diag->msg, sizeof diag->msg, fmt, ap);
    va_end(ap);
    /* One line, whatever the input held: a key or value quoted from a file
     * may carry control characters (a newline would split a log line). */
    for (char *p = diag->msg; *p; p++)
      if ((unsigned char)*p < 0x20 || *p == 0x7f)
        *p = '?';
  }
  return err;
}
