/* Writers: the AT2 layout (what tsr_read_at2 takes) and CSV. */
#include "internal.h"

#include <errno.h>
#include <string.h>

/* Stream status after writing: TSR_OK or TSR_EIO naming label. */
static int tsr__stream_status(FILE *out, const char *label, tsk_diag *diag) {
  if (fflush(out) != 0 || ferror(out))
    return tsk_diag_fail(diag, TSR_EIO, "%s: write error: %s", label, strerror(errno));
  return TSR_OK;
}

static int tsr__check_record(const tsr_record *rec, FILE *out, const char *label, tsk_diag *diag) {
  if (!rec || !out || !label) return tsk_diag_fail(diag, TSR_EINVAL, "write: NULL argument");
  return TSR_OK;
}

int tsr_write_at2_stream(const tsr_record *rec, int axis, FILE *out, const char *label,
                         tsk_diag *diag) {
  int err = tsr__check_record(rec, out, label, diag);
  if (err) return err;
  if (!tsr__axis_ok(axis) || !rec->chan[axis])
    return tsk_diag_fail(diag, TSR_EINVAL, "%s: the record has no %s channel", label,
                     tsr__axis_name(axis));
  const int acc = rec->kind == TSR_ACCELERATION;
  const double from_si = acc ? 1.0 / TSR_G_MPS2 : 100.0;
  char name[sizeof rec->name];
  tsr__copy_str(name, sizeof name, rec->name[0] ? rec->name : "unnamed record");
  for (char *c = name; *c; c++)
    if (*c == '\n' || *c == '\r') *c = ' ';
  fprintf(out, "TRISHAKE RECORD, PEER NGA AT2 LAYOUT, AXIS %s\n%s\n", tsr__axis_name(axis), name);
  fprintf(out, "%s TIME SERIES IN UNITS OF %s\n", acc ? "ACCELERATION" : "DISPLACEMENT",
          acc ? "G" : "CM");
  fprintf(out, "NPTS= %zu, DT= %.17g SEC\n", rec->n, rec->dt_s);
  for (size_t k = 0; k < rec->n; k++)
    fprintf(out, "%16.7E%s", rec->chan[axis][k] * from_si,
            (k % 5 == 4 || k + 1 == rec->n) ? "\n" : "");
  return tsr__stream_status(out, label, diag);
}

int tsr_write_csv_stream(const tsr_record *rec, FILE *out, const char *label, tsk_diag *diag) {
  int err = tsr__check_record(rec, out, label, diag);
  if (err) return err;
  static const int order[3] = {TSK_AXIS_X, TSK_AXIS_Y, TSK_AXIS_THETA};
  const int acc = rec->kind == TSR_ACCELERATION;
  fputs("t_s", out);
  for (int i = 0; i < 3; i++) {
    const int a = order[i];
    if (!rec->chan[a]) continue;
    const char *unit = a == TSK_AXIS_THETA ? (acc ? "radps2" : "rad") : (acc ? "mps2" : "m");
    fprintf(out, ",%s_%s", tsr__axis_name(a), unit);
  }
  fputc('\n', out);
  for (size_t k = 0; k < rec->n; k++) {
    fprintf(out, "%.17g", (double)k * rec->dt_s);
    for (int i = 0; i < 3; i++)
      if (rec->chan[order[i]]) fprintf(out, ",%.17g", rec->chan[order[i]][k]);
    fputc('\n', out);
  }
  return tsr__stream_status(out, label, diag);
}

/* Opens path, writes with at2 (axis) or csv (axis < 0), closes. */
static int tsr__write_path(const tsr_record *rec, int axis, const char *path, tsk_diag *diag) {
  if (!path) return tsk_diag_fail(diag, TSR_EINVAL, "write: NULL path");
  FILE *out = fopen(path, "w");
  if (!out) return tsk_diag_fail(diag, TSR_EIO, "%s: cannot create: %s", path, strerror(errno));
  int err = axis < 0 ? tsr_write_csv_stream(rec, out, path, diag)
                     : tsr_write_at2_stream(rec, axis, out, path, diag);
  if (fclose(out) != 0 && !err)
    err = tsk_diag_fail(diag, TSR_EIO, "%s: write error: %s", path, strerror(errno));
  if (err) remove(path);
  return err;
}

int tsr_write_at2(const tsr_record *rec, int axis, const char *path, tsk_diag *diag) {
  if (!tsr__axis_ok(axis)) return tsk_diag_fail(diag, TSR_EINVAL, "write: axis %d", axis);
  return tsr__write_path(rec, axis, path, diag);
}

int tsr_write_csv(const tsr_record *rec, const char *path, tsk_diag *diag) {
  return tsr__write_path(rec, -1, path, diag);
}
