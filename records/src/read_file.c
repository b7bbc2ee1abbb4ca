/* Readers by path: open, read the stream, close. */
#include "internal.h"

#include <errno.h>
#include <string.h>

typedef int (*tsr__stream_reader)(FILE *in, const char *label, int axis, tsr_record **out,
                                  tsk_diag *diag);

static int tsr__csv_reader(FILE *in, const char *label, int axis, tsr_record **out,
                           tsk_diag *diag) {
  (void)axis;
  return tsr_read_csv_stream(in, label, out, diag);
}

static int tsr__read_path(const char *path, int axis, tsr__stream_reader reader, tsr_record **out,
                          tsk_diag *diag) {
  if (out) *out = NULL;
  if (!path) return tsk_diag_fail(diag, TSR_EINVAL, "read: NULL path");
  FILE *in = fopen(path, "rb");
  if (!in) return tsk_diag_fail(diag, TSR_EIO, "%s: cannot open: %s", path, strerror(errno));
  const int err = reader(in, path, axis, out, diag);
  fclose(in);
  return err;
}

int tsr_read_at2(const char *path, int axis, tsr_record **out, tsk_diag *diag) {
  return tsr__read_path(path, axis, tsr_read_at2_stream, out, diag);
}

int tsr_read_csv(const char *path, tsr_record **out, tsk_diag *diag) {
  return tsr__read_path(path, 0, tsr__csv_reader, out, diag);
}

int tsr_read_file(const char *path, int axis, tsr_record **out, tsk_diag *diag) {
  const char *dot = path ? strrchr(tsr__basename(path), '.') : NULL;
  const int is_csv = dot && strlen(dot) == 4 && tsr__contains_ci(dot, ".csv");
  return tsr__read_path(path, axis, is_csv ? tsr__csv_reader : tsr_read_at2_stream, out, diag);
}
