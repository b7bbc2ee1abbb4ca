/* The record type: create, free, copy, scale. */
#include "internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int tsr__axis_ok(int axis) {
  return axis == TSK_AXIS_THETA || axis == TSK_AXIS_X || axis == TSK_AXIS_Y;
}

const char *tsr__axis_name(int axis) {
  static const char *const names[3] = {"theta", "x", "y"};
  return tsr__axis_ok(axis) ? names[axis] : "?";
}

int tsr_record_create(size_t n, double dt_s, tsr_kind kind, unsigned axes, tsr_record **out,
                      tsk_diag *diag) {
  if (!out) return tsk_diag_fail(diag, TSR_EINVAL, "record: NULL output");
  *out = NULL;
  if (n < 2 || n > TSR_MAX_SAMPLES)
    return tsk_diag_fail(diag, n < 2 ? TSR_EINVAL : TSR_ERANGE, "record: %zu samples, need 2 to %u", n,
                     TSR_MAX_SAMPLES);
  if (!isfinite(dt_s) || !(dt_s > 0.0))
    return tsk_diag_fail(diag, TSR_EINVAL, "record: dt_s must be finite and > 0, got %g", dt_s);
  if (!isfinite(dt_s * (double)(n - 1)))
    return tsk_diag_fail(diag, TSR_ERANGE, "record: duration %zu x %g s is not finite", n - 1, dt_s);
  if (kind != TSR_ACCELERATION && kind != TSR_DISPLACEMENT)
    return tsk_diag_fail(diag, TSR_EINVAL, "record: unknown kind %d", (int)kind);
  if (axes == 0 || (axes & ~7u))
    return tsk_diag_fail(diag, TSR_EINVAL, "record: axes mask 0x%x, need bits of 1 << TSK_AXIS_*",
                     axes);
  tsr_record *rec = calloc(1, sizeof *rec);
  if (!rec) return tsk_diag_fail(diag, TSR_ENOMEM, "record: out of memory");
  rec->kind = kind;
  rec->dt_s = dt_s;
  rec->n = n;
  for (int a = 0; a < 3; a++) {
    if (!(axes & (1u << a))) continue;
    rec->chan[a] = calloc(n, sizeof(double));
    if (!rec->chan[a]) {
      tsr_record_free(rec);
      return tsk_diag_fail(diag, TSR_ENOMEM, "record: out of memory for %zu samples", n);
    }
  }
  *out = rec;
  return TSR_OK;
}

void tsr_record_free(tsr_record *rec) {
  if (!rec) return;
  for (int a = 0; a < 3; a++) free(rec->chan[a]);
  free(rec);
}

static unsigned tsr__axes_of(const tsr_record *rec) {
  unsigned axes = 0;
  for (int a = 0; a < 3; a++)
    if (rec->chan[a]) axes |= 1u << a;
  return axes;
}

int tsr_record_copy(const tsr_record *rec, tsr_record **out, tsk_diag *diag) {
  if (!rec) {
    if (out) *out = NULL;
    return tsk_diag_fail(diag, TSR_EINVAL, "record: NULL");
  }
  int err = tsr_record_create(rec->n, rec->dt_s, rec->kind, tsr__axes_of(rec), out, diag);
  if (err) return err;
  memcpy((*out)->name, rec->name, sizeof rec->name);
  memcpy((*out)->source, rec->source, sizeof rec->source);
  for (int a = 0; a < 3; a++)
    if (rec->chan[a]) memcpy((*out)->chan[a], rec->chan[a], rec->n * sizeof(double));
  return TSR_OK;
}

double tsr_record_duration_s(const tsr_record *rec) { return (double)(rec->n - 1) * rec->dt_s; }

double tsr_record_peak(const tsr_record *rec, int axis) {
  if (!tsr__axis_ok(axis) || !rec->chan[axis]) return 0.0;
  double peak = 0.0;
  for (size_t k = 0; k < rec->n; k++) peak = fmax(peak, fabs(rec->chan[axis][k]));
  return peak;
}

static void tsr__scale_channel(tsr_record *rec, int axis, double factor) {
  if (!rec->chan[axis]) return;
  for (size_t k = 0; k < rec->n; k++) rec->chan[axis][k] *= factor;
}

int tsr_record_scale(tsr_record *rec, double factor, tsk_diag *diag) {
  if (!rec || !isfinite(factor))
    return tsk_diag_fail(diag, TSR_EINVAL, "scale: factor must be finite, got %g", factor);
  for (int a = 0; a < 3; a++) tsr__scale_channel(rec, a, factor);
  return TSR_OK;
}

int tsr_record_similitude(tsr_record *rec, double length_factor, tsk_diag *diag) {
  if (!rec || !isfinite(length_factor) || !(length_factor > 0.0))
    return tsk_diag_fail(diag, TSR_EINVAL, "similitude: length factor must be finite and > 0, got %g",
                     length_factor);
  const double dt_s = rec->dt_s * sqrt(length_factor);
  if (!(dt_s > 0.0) || !isfinite(dt_s * (double)(rec->n - 1)))
    return tsk_diag_fail(diag, TSR_ERANGE, "similitude: dt %g s x sqrt(%g) is out of range", rec->dt_s,
                     length_factor);
  rec->dt_s = dt_s;
  if (rec->kind == TSR_DISPLACEMENT) {
    tsr__scale_channel(rec, TSK_AXIS_X, length_factor);
    tsr__scale_channel(rec, TSK_AXIS_Y, length_factor);
  } else {
    tsr__scale_channel(rec, TSK_AXIS_THETA, 1.0 / length_factor);
  }
  return TSR_OK;
}
