/* A run's measured side in a replay (replay.h, "measured"): measured.csv/.h5,
 * the tracking figures, the response spectra and their pictures. */
#include "replay.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trishake/plot.h"

static void tsc__say(const tsc_replay_measured *m, const char *text) {
  tsc_replay_progress_done(m->ctx);
  (void)fprintf(stderr, "trishake replay: %s: measured: %s\n", m->name, text);
}

int tsc_replay_measured_open(tsc_replay_measured *m, tsc_replay_ctx *ctx, const char *name,
                             const char *dir, size_t n_samples, tsc_format format, bool compress,
                             const tsc_file_meta *meta, char *err, size_t err_size) {
  memset(m, 0, sizeof *m);
  m->ctx = ctx;
  m->name = name;
  m->hdf5 = format == TSC_FORMAT_HDF5;
  char path[4200];
  (void)snprintf(path, sizeof path, "%s/measured.%s", dir, m->hdf5 ? "h5" : "csv");
  m->ach_n = n_samples;
  if (!(m->ach = calloc(2 * (n_samples ? n_samples : 1), sizeof *m->ach))) {
    (void)snprintf(err, err_size, "out of memory");
    return -1;
  }
  if (tsc_measured_open_file(&m->writer, path, format, compress, meta, meta->rate_hz, err,
                             err_size) != TSC_EXIT_OK) {
    free(m->ach);
    m->ach = NULL;
    return -1;
  }
  return 0;
}

void tsc_replay_measured_commands(tsc_replay_measured *m, const tsk_sample *s, size_t n) {
  char err[256];
  if (m->failed || tsc_measured_commands(m->writer, s, n, err, sizeof err) == 0) return;
  tsc__say(m, err);
  m->failed = true;
}

int tsc_replay_measured_feedback(tsc_replay_measured *m, const trishake_FeedbackBlock *b) {
  if (m->failed) return 0;
  const tsc_feedback_view v = tsc_dds_feedback_view(b);
  /* The accelerations for the spectra (a malformed block is the writer's
   * to refuse: only whole ones count). */
  if (v.n_accel == 3 * v.count)
    for (uint32_t i = 0; i < v.count; i++) {
      const uint64_t k = v.first_sample + i;
      if (k >= m->ach_n) break;
      m->ach[2 * k] = v.accel[3 * i + 1];
      m->ach[2 * k + 1] = v.accel[3 * i + 2];
      m->ach_filled++;
    }
  char note[512];
  const int rc = tsc_measured_feedback(m->writer, &v, note, sizeof note);
  if (rc != 0) tsc__say(m, note);
  if (rc < 0) m->failed = true;
  return rc < 0 ? -1 : 0;
}

void tsc_replay_measured_free(tsc_replay_measured *m) {
  tsc_measured_free(m->writer); /* not finished: the file goes too */
  m->writer = NULL;
  free(m->ach);
  m->ach = NULL;
}

/* The peak horizontal acceleration of the commanded platform motion: the
 * second difference of its x and y (the wire carries no platform
 * acceleration), 0 for fewer than 3 samples. */
static double tsc__target_pga(const tsk_sample *s, size_t n, double rate_hz) {
  double peak = 0;
  for (size_t i = 1; i + 1 < n; i++) {
    const double ax = (s[i + 1].p[1] - 2 * s[i].p[1] + s[i - 1].p[1]) * rate_hz * rate_hz;
    const double ay = (s[i + 1].p[2] - 2 * s[i].p[2] + s[i - 1].p[2]) * rate_hz * rate_hz;
    const double a = hypot(ax, ay);
    if (a > peak) peak = a;
  }
  return peak;
}

/* The achieved over the commanded PSA into r, only when every sample was
 * measured. Returns 0, or -1 (said in r). */
static int tsc__psa_ratios(tsc_replay_measured *k, const tsk_sample *s, size_t n,
                           double rate_hz, tsc_replay_result *r) {
  if (!k->ach || k->ach_filled != n || n < 3) return 0;
  tsc_replay_spectra *sp = &k->spectra;
  char err[256];
  tsc_replay_spectra_init(sp);
  if (tsc_replay_psa_commanded(sp, s, n, rate_hz, sp->psa[0], err, sizeof err) != 0 ||
      tsc_replay_psa_measured(sp, k->ach, n, rate_hz, sp->psa[1], err, sizeof err) != 0) {
    if (r->pass) tsc_replay_fail(r, "%s", err);
    return -1;
  }
  r->have_psa_ratio = tsc_replay_spectra_ratio(sp, &r->psa_ratio_min, &r->psa_ratio_max);
  k->have_psa = true;
  return 0;
}

void tsc_replay_measured_finish(tsc_replay_measured *k, const tsk_sample *s, size_t n,
                                double rate_hz, tsc_replay_result *r) {
  tsc_measured_stats st;
  char err[512];
  const int rc = tsc_measured_finish(k->writer, &st, err, sizeof err);
  if (rc != 0 || k->failed || st.rows == 0) {
    tsc_measured_free(k->writer); /* removes the file */
    k->writer = NULL;
    if (rc != 0) tsc__say(k, err);
    if ((rc != 0 || k->failed) && r->pass) tsc_replay_fail(r, "%s not written", r->measured_file);
    return;
  }
  const int commit = tsc_measured_commit(k->writer, err, sizeof err);
  tsc_measured_free(k->writer);
  k->writer = NULL;
  if (commit != TSC_EXIT_OK) {
    tsc__say(k, err);
    if (r->pass) tsc_replay_fail(r, "%s", err);
    return;
  }
  r->have_measured_csv = true;
  r->have_tracking = true;
  memcpy(r->tracking_rms_m, st.err_rms_m, sizeof r->tracking_rms_m);
  memcpy(r->tracking_peak_m, st.err_peak_m, sizeof r->tracking_peak_m);
  r->achieved_pga_mps2 = st.accel_peak_mps2;
  r->target_pga_mps2 = tsc__target_pga(s, n, rate_hz);
  if (st.gap_blocks > 0 && r->pass)
    tsc_replay_fail(r, "measured: %llu feedback blocks (%llu samples) never came",
                    (unsigned long long)st.gap_blocks, (unsigned long long)st.gap_samples);
  if (st.gap_blocks == 0 && st.ignored_blocks == 0) (void)tsc__psa_ratios(k, s, n, rate_hz, r);
}

void tsc_replay_measured_plot(const tsc_replay_measured *k, const char *dir, const char *title,
                              tsc_replay_result *r) {
  char path[4200], err[512];
  if (r->have_measured_csv) {
    (void)snprintf(path, sizeof path, "%s/%s", dir, r->measured_file);
    r->have_tracking_plot =
        tsc_plot_tracking(dir, title, path, k->hdf5 ? TSC_FORMAT_HDF5 : TSC_FORMAT_CSV, err,
                          sizeof err) == 0;
    if (!r->have_tracking_plot && r->pass) tsc_replay_fail(r, "%s", err);
  }
  if (k->have_psa) {
    r->have_spectrum_plot =
        tsc_replay_spectra_plot(&k->spectra, "commanded", "achieved", dir, title, err,
                                sizeof err) == 0;
    if (!r->have_spectrum_plot && r->pass) tsc_replay_fail(r, "%s", err);
  }
}

