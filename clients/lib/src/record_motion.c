/* A record from the command line to a motion source: load, view, scale,
 * spline. */
#include "client_internal.h"
#include "trishake/client_record.h"

#include <stdio.h>
#include <string.h>

/* The records library's codes in the exit table: the file's fault is bad
 * input, the machine's is an error. */
static int tsc__record_exit(int rc) {
  return rc == TSR_EIO || rc == TSR_ENOMEM ? TSC_EXIT_ERROR : TSC_EXIT_USAGE;
}

int tsc_record_load(const tsc_record_args *a, const char *path, tsr_record **disp, char *err,
                    size_t err_size) {
  *disp = NULL;
  tsr_process_opts po = tsr_process_defaults();
  po.corner_hz = a->corner_hz;
  tsk_diag diag = {{0}};
  tsr_record *rec = NULL;
  int rc = tsr_load_motion(path, a->axis, &po, &rec, &diag);
  if (rc == TSR_OK && a->lambda != 1.0) rc = tsr_record_similitude(rec, a->lambda, &diag);
  if (rc != TSR_OK) {
    tsr_record_free(rec);
    /* The reader's message already names the file (and the line). */
    (void)snprintf(err, err_size, "%s", diag.msg[0] ? diag.msg : tsr_strerror(rc));
    return tsc__record_exit(rc);
  }
  *disp = rec;
  return TSC_EXIT_OK;
}

int tsc_record_view(const tsc_profile_args *pa, const tsr_record *disp, tsc_profile_view *v,
                    char *err, size_t err_size) {
  if (!disp) return tsc_profile_args_view(pa, v, err, err_size);
  tsc_profile_args with_record = *pa; /* borrows the same harmonic arrays */
  if (!pa->duration_given) with_record.duration_s = tsr_record_duration_s(disp);
  return tsc__profile_view(&with_record, false, v, err, err_size);
}

void tsc_record_motion_free(tsc_record_motion *m) {
  tsr_evaluator_free(m->ev);
  tsr_spline_free(m->spline);
  tsr_record_free(m->disp);
  memset(m, 0, sizeof *m);
}

/* Spline and evaluator of m->disp as it stands. */
static int tsc__motion_spline(tsc_record_motion *m, tsk_diag *diag) {
  tsr_evaluator_free(m->ev);
  tsr_spline_free(m->spline);
  m->ev = NULL;
  m->spline = NULL;
  int rc = tsr_spline_create(m->disp, &m->spline, diag);
  if (rc == TSR_OK) rc = tsr_evaluator_create(m->spline, &m->ev, diag);
  return rc;
}

/* tsr_fit on the unscaled record; TSC_EXIT_* with err. */
static int tsc__motion_fit(tsc_record_motion *m, const tsc_record_args *a, const tsk_model *model,
                           const tsc_profile_view *v, char *err, size_t err_size) {
  tsr_fit_opts fo = tsr_fit_defaults();
  fo.margin = a->margin;
  fo.rate_hz = v->rate_hz; /* the samples that will be played are the ones checked */
  tsk_diag diag = {{0}};
  int rc = tsr_fit(model, &v->profile, m->ev, &fo, &m->fit, &diag);
  if (rc == TSR_ENOFIT) {
    const tsr_bound b = m->fit.bound;
    (void)snprintf(err, err_size, "--scale auto: no positive scale fits (%s): %s",
                   tsr_bound_name(b), diag.msg);
    return b == TSR_BOUND_WORKSPACE || b == TSR_BOUND_SINGULARITY ? TSC_EXIT_WORKSPACE
                                                                  : TSC_EXIT_USAGE;
  }
  if (rc != TSR_OK) {
    (void)snprintf(err, err_size, "--scale auto: %s", diag.msg[0] ? diag.msg : tsr_strerror(rc));
    return rc == TSR_EINVAL ? TSC_EXIT_USAGE : TSC_EXIT_ERROR;
  }
  m->fitted = true;
  m->margin = a->margin;
  m->scale = m->fit.gain;
  return TSC_EXIT_OK;
}

int tsc_record_motion_bind(tsc_record_motion *m, const tsc_record_args *a, tsr_record *disp,
                           const tsk_model *model, tsc_profile_view *v, char *err,
                           size_t err_size) {
  memset(m, 0, sizeof *m);
  m->disp = disp;
  m->scale = a->scale_auto ? 1.0 : a->scale;
  tsk_diag diag = {{0}};
  int st = TSC_EXIT_OK;
  if (a->scale_auto) {
    if (tsc__motion_spline(m, &diag) != TSR_OK) {
      (void)snprintf(err, err_size, "record: %s", diag.msg);
      st = TSC_EXIT_ERROR;
    }
    if (st == TSC_EXIT_OK) st = tsc__motion_fit(m, a, model, v, err, err_size);
  }
  /* The played spline is always rebuilt from the scaled samples at gain 1:
   * that is what a daemon gets on the wire and builds. */
  if (st == TSC_EXIT_OK && (tsr_record_scale(m->disp, m->scale, &diag) != TSR_OK ||
                            tsc__motion_spline(m, &diag) != TSR_OK)) {
    (void)snprintf(err, err_size, "record: %s", diag.msg);
    st = TSC_EXIT_ERROR;
  }
  if (st != TSC_EXIT_OK) {
    tsc_record_motion_free(m);
    return st;
  }
  v->profile.source = tsr_evaluator_source(m->ev);
  return TSC_EXIT_OK;
}

void tsc_record_describe_scale(const tsc_record_motion *m, char *buf, size_t size) {
  if (!m->fitted) {
    (void)snprintf(buf, size, "scale %.17g (given)", m->scale);
    return;
  }
  const tsr_fit_result *f = &m->fit;
  if (f->actuator >= 0)
    (void)snprintf(buf, size,
                   "scale %.17g (auto, margin %g; bounded by %s of actuator %d at %.4f of its "
                   "limit)",
                   m->scale, m->margin, tsr_bound_name(f->bound), f->actuator + 1, f->ratio);
  else
    (void)snprintf(buf, size, "scale %.17g (auto, margin %g; bounded by %s)", m->scale, m->margin,
                   tsr_bound_name(f->bound));
}
