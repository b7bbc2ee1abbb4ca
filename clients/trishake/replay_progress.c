/* The campaign's progress bar on stderr (only when it is a terminal). */
#include "replay.h"

#include <stdio.h>
#include <string.h>

enum { TSC__BAR_WIDTH = 30 };

void tsc_replay_progress(tsc_replay_ctx *ctx, const char *name, double record_fraction) {
  if (!ctx->progress || ctx->count == 0) return;
  const double f = ((double)ctx->index + record_fraction) / (double)ctx->count;
  const int permille = (int)(f * 1000.0);
  if (permille == ctx->shown_permille) return;
  ctx->shown_permille = permille;
  char bar[TSC__BAR_WIDTH + 1];
  const int full = (int)(f * TSC__BAR_WIDTH);
  for (int i = 0; i < TSC__BAR_WIDTH; i++) bar[i] = i < full ? '#' : '-';
  bar[TSC__BAR_WIDTH] = '\0';
  const char *base = strrchr(name, '/');
  /* \033[K clears what a longer name left on the line. */
  (void)fprintf(stderr, "\r[%s] %3.0f%%  %zu/%zu  %.40s\033[K", bar, 100.0 * f, ctx->index + 1,
                ctx->count, base ? base + 1 : name);
  (void)fflush(stderr);
}

void tsc_replay_progress_done(tsc_replay_ctx *ctx) {
  if (ctx->progress) (void)fputc('\n', stderr);
  ctx->shown_permille = -1;
}
