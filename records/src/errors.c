/* Error codes and the diag helper. */
#include "internal.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const struct {
  int code;
  const char *name, *text;
} tsr__errors[] = {
    {TSR_OK, "TSR_OK", "success"},
    {TSR_EINVAL, "TSR_EINVAL", "invalid argument"},
    {TSR_EIO, "TSR_EIO", "input/output error"},
    {TSR_EFORMAT, "TSR_EFORMAT", "malformed record file"},
    {TSR_ERANGE, "TSR_ERANGE", "size or value out of range"},
    {TSR_ENOMEM, "TSR_ENOMEM", "out of memory"},
    {TSR_ENOFIT, "TSR_ENOFIT", "no amplitude keeps the record within the limits"},
};

static int tsr__error_index(int err) {
  for (size_t i = 0; i < sizeof tsr__errors / sizeof tsr__errors[0]; i++)
    if (tsr__errors[i].code == err) return (int)i;
  return -1;
}

const char *tsr_strerror(int err) {
  const int i = tsr__error_index(err);
  if (i >= 0) return tsr__errors[i].text;
  return tsk_strerror(err); /* TSK_E* codes, "unknown error" otherwise */
}

const char *tsr_err_name(int err) {
  const int i = tsr__error_index(err);
  if (i >= 0) return tsr__errors[i].name;
  const char *name = tsk_err_name(err);
  return strcmp(name, "TSK_UNKNOWN") != 0 ? name : "TSR_UNKNOWN";
}

