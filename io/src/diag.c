/* One-line diagnostics for trishake_io. */
#include "io_internal.h"

#include <stdarg.h>
#include <stdio.h>

int tsio__fail(tsk_diag *diag, int err, const char *fmt, ...) {
  if (diag) {
    va_list ap;
    va_start(ap, fmt);
    /* A message longer than tsk_diag.msg is cut: a diag is one line for a
     * person, and its start names the source and key. */
    (void)vsnprintf(diag->msg, sizeof diag->msg, fmt, ap);
    va_end(ap);
  }
  return err;
}
