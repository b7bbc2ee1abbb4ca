/* PEER .AT2 / .DT2 reader: four header lines, then NPTS values. */
#include "internal.h"

#include <ctype.h>
#include <math.h>
#include <string.h>

/* Line 3: what the values are and the factor to SI. */
static int tsr__at2_units(tsr__lines *lr, tsr_kind *kind, double *to_si, tsk_diag *diag) {
  const char *s = lr->buf;
  if (tsr__contains_ci(s, "ACCELERATION") && tsr__contains_ci(s, "UNITS OF G")) {
    *kind = TSR_ACCELERATION;
    *to_si = TSR_G_MPS2;
    return TSR_OK;
  }
  if (tsr__contains_ci(s, "DISPLACEMENT") && tsr__contains_ci(s, "UNITS OF CM")) {
    *kind = TSR_DISPLACEMENT;
    *to_si = 0.01;
    return TSR_OK;
  }
  return tsr__lines_fail(lr, diag, TSR_EFORMAT,
                         "units line must say \"ACCELERATION ... IN UNITS OF G\" or "
                         "\"DISPLACEMENT ... IN UNITS OF CM\", got \"%.60s\"",
                         s);
}

static int tsr__is_word(const char *tok, const char *word) {
  size_t i = 0;
  for (; tok[i] && word[i]; i++)
    if (toupper((unsigned char)tok[i]) != word[i]) return 0;
  return tok[i] == '\0' && word[i] == '\0';
}

/* Line 4, either "4000 0.0100 NPTS, DT" or "NPTS= 4000, DT= .0100 SEC": the
 * line is cut at white space, ',' and '=' into at most 8 tokens. */
static int tsr__at2_npts_dt(tsr__lines *lr, double *npts, double *dt, tsk_diag *diag) {
  char line[TSR__LINE_MAX + 1];
  memcpy(line, lr->buf, sizeof line);
  char *tok[8];
  int nt = 0;
  char *save = NULL;
  for (char *t = strtok_r(line, " \t,=", &save); t; t = strtok_r(NULL, " \t,=", &save)) {
    if (nt == 8) return tsr__lines_fail(lr, diag, TSR_EFORMAT, "NPTS, DT line: too many fields");
    tok[nt++] = t;
  }
  const char *s_npts = NULL, *s_dt = NULL;
  if (nt >= 2 && tsr__is_word(tok[0], "NPTS")) { /* NGA-West2 */
    int i = 0;
    for (; i + 1 < nt; i += 2) {
      if (tsr__is_word(tok[i], "NPTS"))
        s_npts = tok[i + 1];
      else if (tsr__is_word(tok[i], "DT"))
        s_dt = tok[i + 1];
      else
        break;
    }
    if (i < nt && (tsr__is_word(tok[i], "SEC") || tsr__is_word(tok[i], "S"))) i++;
    if (i < nt)
      return tsr__lines_fail(lr, diag, TSR_EFORMAT, "NPTS, DT line: unexpected \"%s\"", tok[i]);
  } else if (nt == 2 || (nt == 4 && tsr__is_word(tok[2], "NPTS") && tsr__is_word(tok[3], "DT"))) {
    s_npts = tok[0]; /* older PEER */
    s_dt = tok[1];
  }
  if (!s_npts || !s_dt)
    return tsr__lines_fail(lr, diag, TSR_EFORMAT,
                           "expected \"NPTS, DT\" as \"4000 0.0100 NPTS, DT\" or "
                           "\"NPTS= 4000, DT= .0100 SEC\", got \"%.60s\"",
                           lr->buf);
  if (tsr__parse_double(s_npts, npts) != 0 || *npts != floor(*npts))
    return tsr__lines_fail(lr, diag, TSR_EFORMAT, "NPTS is not a whole number: \"%s\"", s_npts);
  if (*npts < 2.0)
    return tsr__lines_fail(lr, diag, TSR_EFORMAT, "NPTS = %.0f, need at least 2", *npts);
  if (*npts > (double)TSR_MAX_SAMPLES)
    return tsr__lines_fail(lr, diag, TSR_ERANGE, "NPTS = %.6g exceeds the limit of %u samples",
                           *npts, TSR_MAX_SAMPLES);
  if (tsr__parse_double(s_dt, dt) != 0)
    return tsr__lines_fail(lr, diag, TSR_EFORMAT, "DT is not a number: \"%s\"", s_dt);
  if (!(*dt > 0.0)) return tsr__lines_fail(lr, diag, TSR_EFORMAT, "DT = %g s, must be > 0", *dt);
  if (!isfinite(*dt * (*npts - 1.0)))
    return tsr__lines_fail(lr, diag, TSR_ERANGE, "NPTS = %.0f at DT = %g s: the duration is not "
                           "finite", *npts, *dt);
  return TSR_OK;
}

/* Reads the values after the header into vals, exactly npts of them, each
 * finite once multiplied by to_si. */
static int tsr__at2_values(tsr__lines *lr, size_t npts, double to_si, tsr__vec *vals,
                           tsk_diag *diag) {
  const unsigned long header_line = lr->lineno;
  int got;
  while ((got = tsr__lines_next(lr, diag)) == 1) {
    char *save = NULL;
    for (char *t = strtok_r(lr->buf, " \t", &save); t; t = strtok_r(NULL, " \t", &save)) {
      double v;
      const int bad = tsr__parse_double(t, &v);
      if (bad)
        return tsr__lines_fail(lr, diag, TSR_EFORMAT, "%s: \"%.40s\"",
                               bad == -1 ? "not a number" : "not a finite number", t);
      if (!isfinite(v * to_si))
        return tsr__lines_fail(lr, diag, TSR_ERANGE, "%g overflows when converted to SI units",
                               v);
      if (vals->n == npts)
        return tsr__lines_fail(lr, diag, TSR_EFORMAT, "more values than NPTS = %zu (line %lu)",
                               npts, header_line);
      const int err = tsr__vec_push(vals, v);
      if (err) return tsr__lines_fail(lr, diag, err, "%s", tsr_strerror(err));
    }
  }
  if (got < 0) return got;
  if (vals->n < npts)
    return tsr__lines_fail(lr, diag, TSR_EFORMAT, "truncated: %zu values, NPTS = %zu (line %lu)",
                           vals->n, npts, header_line);
  return TSR_OK;
}

static int tsr__at2_header(tsr__lines *lr, char title[], size_t title_size, tsr_kind *kind,
                           double *to_si, double *npts, double *dt, tsk_diag *diag) {
  static const char *const what[4] = {"title", "event and station", "units", "NPTS, DT"};
  for (int i = 0; i < 4; i++) {
    const int got = tsr__lines_next(lr, diag);
    if (got < 0) return got;
    if (got == 0) {
      if (lr->lineno == 0) lr->lineno = 1;
      return tsr__lines_fail(lr, diag, TSR_EFORMAT, "%s: header line %d of 4 (%s) missing",
                             i == 0 ? "empty file" : "truncated header", i + 1, what[i]);
    }
    int err = TSR_OK;
    if (i == 1) tsr__copy_str(title, title_size, tsr__trim(lr->buf));
    if (i == 2) err = tsr__at2_units(lr, kind, to_si, diag);
    if (i == 3) err = tsr__at2_npts_dt(lr, npts, dt, diag);
    if (err) return err;
  }
  return TSR_OK;
}

int tsr_read_at2_stream(FILE *in, const char *label, int axis, tsr_record **out, tsk_diag *diag) {
  if (!out) return tsk_diag_fail(diag, TSR_EINVAL, "read: NULL output");
  *out = NULL;
  if (!in || !label) return tsk_diag_fail(diag, TSR_EINVAL, "read: NULL stream or label");
  if (!tsr__axis_ok(axis))
    return tsk_diag_fail(diag, TSR_EINVAL, "%s: axis %d, need TSK_AXIS_THETA, _X or _Y", label, axis);
  tsr__lines lr = {.in = in, .label = label};
  char title[sizeof((tsr_record *)0)->name];
  tsr_kind kind = TSR_ACCELERATION;
  double to_si = 1.0, npts = 0.0, dt = 0.0;
  int err = tsr__at2_header(&lr, title, sizeof title, &kind, &to_si, &npts, &dt, diag);
  if (err) return err;
  tsr__vec vals = {0};
  err = tsr__at2_values(&lr, (size_t)npts, to_si, &vals, diag);
  if (!err) err = tsr_record_create(vals.n, dt, kind, 1u << axis, out, diag);
  if (!err) {
    for (size_t k = 0; k < vals.n; k++) (*out)->chan[axis][k] = vals.v[k] * to_si;
    tsr__copy_str((*out)->name, sizeof(*out)->name, title);
    tsr__copy_str((*out)->source, sizeof(*out)->source, label);
  }
  tsr__vec_free(&vals);
  return err;
}
