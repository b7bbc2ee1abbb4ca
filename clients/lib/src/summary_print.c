/* The summary block a person reads on stderr after a prediction. */
#include "trishake/client.h"

#include <inttypes.h>
#include <stdio.h>

/* One table row: a label and three per-actuator values scaled to display
 * units, then the limit column (NULL: none). fprintf's results are folded
 * into `bad` so that one check at the end covers the whole block. */
static void tsc__row(FILE *f, int *bad, const char *label, const double v[3], double scale,
                     const char *limit) {
  if (fprintf(f, "  %-22s %12.4g %12.4g %12.4g%s%s\n", label, v[0] * scale, v[1] * scale,
              v[2] * scale, limit ? "   " : "", limit ? limit : "") < 0)
    *bad = 1;
}

static void tsc__margins(FILE *f, int *bad, const char *label, const double peak[3], double limit,
                         double scale) {
  const double m[3] = {limit - peak[0], limit - peak[1], limit - peak[2]};
  tsc__row(f, bad, label, m, scale, NULL);
}

int tsc_summary_print(FILE *f, const tsk_summary *s, const tsk_limits *lim, double rate_hz) {
  int bad = 0;
  const double last_t_s = s->n_samples ? (double)(s->n_samples - 1) / rate_hz : 0.0;
  if (fprintf(f, "summary: %" PRIu64 " samples at %g Hz, t = 0 .. %.6g s\n", s->n_samples, rate_hz,
              last_t_s) < 0 ||
      fprintf(f, "  %-22s %12s %12s %12s   %s\n", "", "actuator 1", "actuator 2", "actuator 3",
              "limit") < 0)
    bad = 1;

  char limit[48];
  (void)snprintf(limit, sizeof limit, "+-%.4g mm", lim->stroke_half_m * 1e3);
  tsc__row(f, &bad, "peak |rho| (mm)", s->peak_rho_m, 1e3, limit);
  tsc__row(f, &bad, "  at t (s)", s->peak_rho_t_s, 1.0, NULL);
  tsc__margins(f, &bad, "  margin (mm)", s->peak_rho_m, lim->stroke_half_m, 1e3);

  if (lim->speed_max_mps > 0.0)
    (void)snprintf(limit, sizeof limit, "%.4g mm/s", lim->speed_max_mps * 1e3);
  else
    (void)snprintf(limit, sizeof limit, "none");
  tsc__row(f, &bad, "peak |rhodot| (mm/s)", s->peak_rhodot_mps, 1e3, limit);
  tsc__row(f, &bad, "  at t (s)", s->peak_rhodot_t_s, 1.0, NULL);
  if (lim->speed_max_mps > 0.0)
    tsc__margins(f, &bad, "  margin (mm/s)", s->peak_rhodot_mps, lim->speed_max_mps, 1e3);

  (void)snprintf(limit, sizeof limit, "%.4g N", lim->force_peak_N);
  tsc__row(f, &bad, "peak |tau| (N)", s->peak_tau_N, 1.0, limit);
  tsc__row(f, &bad, "  at t (s)", s->peak_tau_t_s, 1.0, NULL);
  tsc__margins(f, &bad, "  margin (N)", s->peak_tau_N, lim->force_peak_N, 1.0);

  if (fprintf(f, "  min cos(phi_A) %.4g at t = %.6g s (limit >= %.4g, margin %.4g)\n",
              s->min_cos_phi_a, s->min_cos_phi_a_t_s, lim->cos_phi_a_min,
              s->min_cos_phi_a - lim->cos_phi_a_min) < 0 ||
      fprintf(f, "  max cond(H)    %.4g at t = %.6g s (limit <= %.4g, margin %.4g)\n",
              s->max_cond_h, s->max_cond_h_t_s, lim->cond_h_max,
              lim->cond_h_max - s->max_cond_h) < 0)
    bad = 1;

  if (s->n_violated == 0) {
    if (fputs("  limits: all respected\n", f) < 0) bad = 1;
    return bad ? -1 : 0;
  }
  if (fprintf(f, "  limits: %d broken\n", s->n_violated) < 0) bad = 1;
  for (int q = 0; q < TSK_NQUANTITIES; q++) {
    for (int j = 0; j < 3; j++) {
      if (!s->viol[q][j].present) continue;
      char what[160];
      (void)tsk_violation_describe(s, q, j, what, sizeof what);
      const char *first = (q == s->first_q && j == s->first_j) ? " (first)" : "";
      if (fprintf(f, "    %s%s\n", what, first) < 0) bad = 1;
    }
  }
  return bad ? -1 : 0;
}
