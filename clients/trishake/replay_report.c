/* The campaign's report: report.csv (one row per record) and report.json
 * (an array of one object per record, written with jansson). Both appear
 * only complete (tsc_output). */
#include "replay.h"

#include <jansson.h>

#include "trishake/plot.h"
#include <stdio.h>
#include <string.h>

#define TSC__G_MPS2 9.80665 /* standard gravity: PGA in g */

/* ------------------------------------------------------------------ JSON */

static json_t *tsc__json_triple(bool have, const double v[3]) {
  json_t *a = json_array();
  for (int j = 0; a && j < 3; j++)
    if (json_array_append_new(a, have ? json_real(v[j]) : json_null()) != 0) {
      json_decref(a);
      return NULL;
    }
  return a;
}

/* Text from files (an AT2's name line, a path) need not be UTF-8, which
 * JSON strings must be: such text is kept with '?' for every non-ASCII
 * byte rather than failing the report. */
static json_t *tsc__json_text(const char *s) {
  json_t *j = json_string(s);
  if (j) return j;
  char ascii[1024];
  size_t i = 0;
  for (; s[i] && i + 1 < sizeof ascii; i++) ascii[i] = (unsigned char)s[i] < 0x80 ? s[i] : '?';
  ascii[i] = '\0';
  return json_string(ascii);
}

/* "DIR/NAME" relative to the report, or null when the file was not made. */
static json_t *tsc__json_file(const tsc_replay_result *r, bool made, const char *name) {
  if (!made) return json_null();
  char rel[512];
  (void)snprintf(rel, sizeof rel, "%s/%s", r->subdir, name);
  return json_string(rel);
}

static json_t *tsc__json_num(bool have, double v) { return have ? json_real(v) : json_null(); }

/* The three plots, or null when they were not drawn. */
static json_t *tsc__json_plots(const tsc_replay_result *r) {
  if (!r->have_plots) return json_null();
  json_t *plots = json_array();
  for (int i = 0; plots && i < TSC_PLOT_COUNT; i++)
    if (json_array_append_new(plots, tsc__json_file(r, true, tsc_plot_file_name(i))) != 0) {
      json_decref(plots);
      plots = NULL;
    }
  return plots;
}

static json_t *tsc__json_record_fields(const tsc_replay_result *r) {
  const bool scaled = r->bound_by != NULL;
  /* "s?" tolerates a NULL string (null) and "o" steals each value; a NULL
   * value (no memory) makes json_pack fail, checked by the caller. */
  return json_pack("{s:o, s:o, s:s, s:s, s:s?, s:o, s:s?, s:o, s:o, s:o, s:f, s:o, s:o, s:o, "
                   "s:o, s:o, s:b, s:o, s:o, s:o}",
                   "record", tsc__json_text(r->record), "name",
                   r->loaded ? tsc__json_text(r->name) : json_null(), "dir", r->subdir, "mode",
                   r->mode, "request_id", r->submitted ? r->request_id : NULL, "scale",
                   tsc__json_num(scaled, r->scale), "bound_by", r->bound_by, "bound_actuator",
                   scaled ? json_integer(r->bound_actuator) : json_null(), "bound_ratio",
                   tsc__json_num(scaled, r->bound_ratio), "duration_s",
                   tsc__json_num(r->loaded, r->duration_s), "rate_hz", r->rate_hz, "ramp_s",
                   tsc__json_num(r->loaded, r->ramp_s), "samples",
                   r->submitted ? json_integer((json_int_t)r->samples) : json_null(),
                   "peak_rho_m", tsc__json_triple(r->have_peaks, r->peak_rho_m),
                   "peak_rhodot_mps", tsc__json_triple(r->have_peaks, r->peak_rhodot_mps),
                   "peak_tau_N", tsc__json_triple(r->have_peaks, r->peak_tau_N), "pass", r->pass,
                   "reason", tsc__json_text(r->reason), "results_csv",
                   tsc__json_file(r, r->have_csv, r->results_file), "plots", tsc__json_plots(r));
}

/* What every record of the campaign shares: the options that shape a
 * record's line, the bench, its robot and the versions. */
static json_t *tsc__json_context(const tsc_replay_ctx *ctx) {
  const tsc_record_args *a = &ctx->opts->record;
  const tsk_robot *rb = &ctx->server.robot;
  static const char *const axis[] = {"theta", "x", "y"};
  return json_pack(
      "{s:{s:f, s:f, s:o, s:s}, s:s, s:{s:f, s:f, s:f, s:f, s:f, s:f, s:f, s:f, s:f, s:{s:f, s:f, "
      "s:f, s:f, s:f}}, s:s, s:s}",
      "options", "lambda", a->lambda, "corner_hz", a->corner_hz, "margin",
      a->scale_auto ? json_real(a->margin) : json_null(), "record_axis", axis[a->axis], "bench",
      ctx->opts->target.bench, "robot", "base_side_m", rb->base_side_m, "platform_side_m",
      rb->platform_side_m, "link_length_m", rb->link_length_m, "link_com_m", rb->link_com_m,
      "slider_mass_kg", rb->slider_mass_kg, "link_mass_kg", rb->link_mass_kg, "link_inertia_kgm2",
      rb->link_inertia_kgm2, "platform_mass_kg", rb->platform_mass_kg, "platform_inertia_kgm2",
      rb->platform_inertia_kgm2, "limits", "stroke_half_m", rb->limits.stroke_half_m,
      "force_peak_N", rb->limits.force_peak_N, "speed_max_mps", rb->limits.speed_max_mps,
      "cos_phi_a_min", rb->limits.cos_phi_a_min, "cond_h_max", rb->limits.cond_h_max,
      "daemon_version", ctx->server.version, "client_version", TRISHAKE_VERSION);
}

/* The context, with null for the robot and the daemon when none answered. */
static json_t *tsc__json_context_known(const tsc_replay_ctx *ctx) {
  json_t *c = tsc__json_context(ctx);
  if (c && !ctx->server.version[0] &&
      (json_object_set_new(c, "robot", json_null()) ||
       json_object_set_new(c, "daemon_version", json_null()))) {
    json_decref(c);
    return NULL;
  }
  return c;
}

static json_t *tsc__json_record(const tsc_replay_ctx *ctx, const tsc_replay_result *r) {
  json_t *o = tsc__json_record_fields(r);
  json_t *common = tsc__json_context_known(ctx);
  if (!o || !common || json_object_update(o, common) != 0 ||
      json_object_set_new(o, "pga_g", tsc__json_num(r->have_motion, r->pga_mps2 / TSC__G_MPS2)) ||
      json_object_set_new(o, "pga_mps2", tsc__json_num(r->have_motion, r->pga_mps2)) ||
      json_object_set_new(o, "pgv_mps", tsc__json_num(r->have_motion, r->pgv_mps)) ||
      json_object_set_new(o, "pgd_m", tsc__json_num(r->have_motion, r->pgd_m)) ||
      json_object_set_new(o, "started_utc",
                          r->started_utc[0] ? json_string(r->started_utc) : json_null()) ||
      json_object_set_new(o, "ended_utc", r->ended_utc[0] ? json_string(r->ended_utc) : json_null()) ||
      json_object_set_new(o, "tracking_rms_m", tsc__json_triple(r->have_tracking, r->tracking_rms_m)) ||
      json_object_set_new(o, "tracking_peak_m",
                          tsc__json_triple(r->have_tracking, r->tracking_peak_m)) ||
      json_object_set_new(o, "achieved_pga_mps2",
                          tsc__json_num(r->have_tracking, r->achieved_pga_mps2)) ||
      json_object_set_new(o, "target_pga_mps2", tsc__json_num(r->have_tracking, r->target_pga_mps2)) ||
      json_object_set_new(o, "psa_ratio_min", tsc__json_num(r->have_psa_ratio, r->psa_ratio_min)) ||
      json_object_set_new(o, "psa_ratio_max", tsc__json_num(r->have_psa_ratio, r->psa_ratio_max)) ||
      json_object_set_new(o, "psa_cmd_over_record_min",
                          tsc__json_num(r->have_psa_cmd_over_record, r->psa_cmd_over_record_min)) ||
      json_object_set_new(o, "psa_cmd_over_record_max",
                          tsc__json_num(r->have_psa_cmd_over_record, r->psa_cmd_over_record_max)) ||
      json_object_set_new(o, "plot_tracking", tsc__json_file(r, r->have_tracking_plot, "tracking.png")) ||
      json_object_set_new(o, "plot_spectrum", tsc__json_file(r, r->have_spectrum_plot, "spectrum.png")) ||
      json_object_set_new(o, "measured_csv",
                          tsc__json_file(r, r->have_measured_csv, r->measured_file))) {
    json_decref(o);
    o = NULL;
  }
  json_decref(common);
  return o;
}

static int tsc__write_json(FILE *f, const tsc_replay_ctx *ctx, const tsc_replay_result *res,
                           size_t n) {
  json_t *all = json_array();
  int rc = all ? 0 : -1;
  for (size_t i = 0; i < n && rc == 0; i++) {
    json_t *o = tsc__json_record(ctx, &res[i]);
    rc = o ? json_array_append_new(all, o) : -1;
  }
  /* 17 significant digits: every double reads back exactly (the scale is
   * given back to `trishake predict --scale`). */
  if (rc == 0) rc = json_dumpf(all, f, JSON_INDENT(2) | JSON_REAL_PRECISION(17));
  if (rc == 0 && fputc('\n', f) == EOF) rc = -1;
  json_decref(all);
  return rc;
}

/* ------------------------------------------------------------------ CSV */

/* A text field, always quoted (paths and reasons may hold commas). */
static int tsc__csv_text(FILE *f, const char *s) {
  int bad = fputc('"', f) == EOF;
  for (; s && *s && !bad; s++) bad = (*s == '"' ? fputs("\"\"", f) : fputc(*s, f)) == EOF;
  return bad || fputc('"', f) == EOF ? -1 : 0;
}

static int tsc__csv_num(FILE *f, bool have, double v) {
  return (have ? fprintf(f, ",%.17g", v) : fprintf(f, ",")) < 0 ? -1 : 0;
}

static const char tsc__csv_header[] =
    "record,name,dir,mode,request_id,scale,bound_by,bound_actuator,bound_ratio,duration_s,"
    "rate_hz,ramp_s,samples,peak_rho1_m,peak_rho2_m,peak_rho3_m,peak_rhodot1_mps,"
    "peak_rhodot2_mps,peak_rhodot3_mps,peak_tau1_N,peak_tau2_N,peak_tau3_N,pass,reason,"
    "results_csv,plot_ground,plot_rho,plot_tau,pga_g,pgv_mps,pgd_m,started_utc,ended_utc,"
    "lambda,corner_hz,margin,record_axis,bench,daemon_version,client_version,"
    "tracking_rms1_m,tracking_rms2_m,tracking_rms3_m,tracking_peak1_m,tracking_peak2_m,"
    "tracking_peak3_m,achieved_pga_mps2,target_pga_mps2,psa_ratio_min,psa_ratio_max,measured_csv,"
    "plot_tracking,plot_spectrum,psa_cmd_over_record_min,psa_cmd_over_record_max\n";

/* A relative file path (quoted), empty when the file was not made. */
static int tsc__csv_file(FILE *f, const tsc_replay_result *r, bool made, const char *name) {
  if (fputc(',', f) == EOF) return -1;
  if (!made) return 0;
  char rel[512];
  (void)snprintf(rel, sizeof rel, "%s/%s", r->subdir, name);
  return tsc__csv_text(f, rel);
}

/* Empty fields where report.json has null. */
static int tsc__csv_row(FILE *f, const tsc_replay_ctx *ctx, const tsc_replay_result *r) {
  const tsc_record_args *a = &ctx->opts->record;
  static const char *const axis[] = {"theta", "x", "y"};
  const bool scaled = r->bound_by != NULL;
  int bad = tsc__csv_text(f, r->record) || fputc(',', f) == EOF;
  if (r->loaded) bad |= tsc__csv_text(f, r->name);
  bad |= fputc(',', f) == EOF || tsc__csv_text(f, r->subdir);
  bad |= fprintf(f, ",%s,", r->mode) < 0;
  if (r->submitted) bad |= tsc__csv_text(f, r->request_id);
  bad |= tsc__csv_num(f, scaled, r->scale);
  bad |= (scaled ? fprintf(f, ",%s,%d", r->bound_by, r->bound_actuator) : fprintf(f, ",,")) < 0;
  bad |= tsc__csv_num(f, scaled, r->bound_ratio);
  bad |= tsc__csv_num(f, r->loaded, r->duration_s);
  bad |= tsc__csv_num(f, true, r->rate_hz);
  bad |= tsc__csv_num(f, r->loaded, r->ramp_s);
  bad |= (r->submitted ? fprintf(f, ",%llu", (unsigned long long)r->samples) : fprintf(f, ",")) < 0;
  for (int j = 0; j < 3; j++) bad |= tsc__csv_num(f, r->have_peaks, r->peak_rho_m[j]);
  for (int j = 0; j < 3; j++) bad |= tsc__csv_num(f, r->have_peaks, r->peak_rhodot_mps[j]);
  for (int j = 0; j < 3; j++) bad |= tsc__csv_num(f, r->have_peaks, r->peak_tau_N[j]);
  bad |= fprintf(f, ",%s,", r->pass ? "true" : "false") < 0 || tsc__csv_text(f, r->reason);
  bad |= tsc__csv_file(f, r, r->have_csv, r->results_file);
  for (int i = 0; i < TSC_PLOT_COUNT; i++)
    bad |= tsc__csv_file(f, r, r->have_plots, tsc_plot_file_name(i));
  bad |= tsc__csv_num(f, r->have_motion, r->pga_mps2 / TSC__G_MPS2);
  bad |= tsc__csv_num(f, r->have_motion, r->pgv_mps);
  bad |= tsc__csv_num(f, r->have_motion, r->pgd_m);
  bad |= fprintf(f, ",%s,%s", r->started_utc, r->ended_utc) < 0;
  bad |= tsc__csv_num(f, true, a->lambda) || tsc__csv_num(f, true, a->corner_hz);
  bad |= tsc__csv_num(f, a->scale_auto, a->margin);
  bad |= fprintf(f, ",%s,", axis[a->axis]) < 0 || tsc__csv_text(f, ctx->opts->target.bench);
  bad |= fputc(',', f) == EOF || tsc__csv_text(f, ctx->server.version);
  bad |= fprintf(f, ",%s", TRISHAKE_VERSION) < 0;
  for (int j = 0; j < 3; j++) bad |= tsc__csv_num(f, r->have_tracking, r->tracking_rms_m[j]);
  for (int j = 0; j < 3; j++) bad |= tsc__csv_num(f, r->have_tracking, r->tracking_peak_m[j]);
  bad |= tsc__csv_num(f, r->have_tracking, r->achieved_pga_mps2);
  bad |= tsc__csv_num(f, r->have_tracking, r->target_pga_mps2);
  bad |= tsc__csv_num(f, r->have_psa_ratio, r->psa_ratio_min);
  bad |= tsc__csv_num(f, r->have_psa_ratio, r->psa_ratio_max);
  bad |= tsc__csv_file(f, r, r->have_measured_csv, r->measured_file);
  bad |= tsc__csv_file(f, r, r->have_tracking_plot, "tracking.png");
  bad |= tsc__csv_file(f, r, r->have_spectrum_plot, "spectrum.png");
  bad |= tsc__csv_num(f, r->have_psa_cmd_over_record, r->psa_cmd_over_record_min);
  bad |= tsc__csv_num(f, r->have_psa_cmd_over_record, r->psa_cmd_over_record_max);
  bad |= fputc('\n', f) == EOF;
  return bad ? -1 : 0;
}

static int tsc__write_csv(FILE *f, const tsc_replay_ctx *ctx, const tsc_replay_result *res,
                          size_t n) {
  int rc = fputs(tsc__csv_header, f) == EOF ? -1 : 0;
  for (size_t i = 0; i < n && rc == 0; i++) rc = tsc__csv_row(f, ctx, &res[i]);
  return rc;
}

/* ------------------------------------------------------------------ files */

static int tsc__report_file(const tsc_replay_ctx *ctx, const char *name,
                            int (*fill)(FILE *, const tsc_replay_ctx *, const tsc_replay_result *,
                                        size_t),
                            const tsc_replay_result *res, size_t n, char *err, size_t err_size) {
  char path[4200];
  (void)snprintf(path, sizeof path, "%s/%s", ctx->opts->out_dir, name);
  tsc_output out;
  if (tsc_output_open(&out, path, err, err_size) != TSC_EXIT_OK) return -1;
  if (fill(out.f, ctx, res, n) != 0) {
    tsc_output_discard(&out);
    (void)snprintf(err, err_size, "writing %s failed", path);
    return -1;
  }
  return tsc_output_commit(&out, err, err_size) == TSC_EXIT_OK ? 0 : -1;
}

int tsc_replay_report_write(const tsc_replay_ctx *ctx, const tsc_replay_result *res, size_t n,
                            char *err, size_t err_size) {
  if (tsc__report_file(ctx, "report.csv", tsc__write_csv, res, n, err, err_size) != 0) return -1;
  return tsc__report_file(ctx, "report.json", tsc__write_json, res, n, err, err_size);
}
