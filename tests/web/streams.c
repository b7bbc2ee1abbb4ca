/*
 * web_streams URL N SECONDS MAX_GAP_MS: N clients on trishake-web's event
 * stream (bench/web/sse.h) until the gateway ends the streams, at most
 * SECONDS. Prints "ready" once every client has had a state event, then at
 * the end a line per client and a summary. Exit 0 when every client got
 * 200, state events with no gap over MAX_GAP_MS from its first to the end
 * of its stream, valid state JSON, no resync, and its stream ended by the
 * server; 1 otherwise (each failing client said why); 2 bad usage.
 */
#include <curl/curl.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "sse.h"

int main(int argc, char **argv) {
  char *e1 = NULL, *e2 = NULL, *e3 = NULL;
  const long n = argc == 5 ? strtol(argv[2], &e1, 10) : 0;
  const double secs = argc == 5 ? strtod(argv[3], &e2) : 0, gap_ms = argc == 5 ? strtod(argv[4], &e3) : 0;
  if (argc != 5 || *e1 || *e2 || *e3 || n < 1 || n > 400 || !(secs > 0) || !(gap_ms > 0)) {
    fprintf(stderr, "usage: web_streams URL N(1-400) SECONDS MAX_GAP_MS\n");
    return 2;
  }
  char err[256];
  tsb_sse_pool *p = tsb_sse_start(argv[1], (int)n, err, sizeof err);
  if (!p) {
    fprintf(stderr, "web_streams: %s\n", err);
    return 1;
  }
  const double t0 = tsb_mono_s();
  const struct timespec step = {0, 20 * 1000 * 1000};
  while (tsb_sse_ready(p) < n && tsb_mono_s() - t0 < 10) nanosleep(&step, NULL);
  if (tsb_sse_ready(p) == n) {
    printf("ready %ld clients in %.2f s\n", n, tsb_mono_s() - t0);
    fflush(stdout);
  }
  const int left = tsb_sse_wait(p, secs);
  tsb_sse_stop(p);
  int bad = 0;
  double worst_ms = 0;
  unsigned long long states = 0;
  int partial = 0;
  for (int i = 0; i < n; i++) {
    const tsb_sse_stats *s = tsb_sse_stats_of(p, i);
    /* the last stretch, from the last state to the stream's end, is a gap too */
    double g = s->max_gap_s, tail = s->ended_s - s->last_state_s;
    if (tail > g) g = tail;
    /* Ended by the server, cleanly: the chunked body's last chunk came
     * (the gateway lets its streams end before it stops). */
    const int ended = s->curl_result == CURLE_OK;
    const int ok = s->http_code == 200 && ended && !s->stopped && s->states > 0 &&
                   !s->malformed && s->resyncs == 0 && 1e3 * g <= gap_ms;
    printf("client %d: %s http %ld, %llu states, %llu events, %llu resyncs, max gap %.1f ms, "
           "stream %.1f s, end: %s\n",
           i, ok ? "ok" : "FAIL", s->http_code, (unsigned long long)s->states,
           (unsigned long long)s->events, (unsigned long long)s->resyncs, 1e3 * g,
           s->ended_s - s->first_state_s,
           s->stopped ? "still running at the time limit" : s->curl_result ? s->error : "clean");
    if (s->curl_result == CURLE_PARTIAL_FILE) partial++;
    bad += !ok;
    states += s->states;
    if (g > worst_ms / 1e3) worst_ms = 1e3 * g;
  }
  printf("clients: %ld, failed %d, %d still running at the limit, %d cut short of the last "
         "chunk; states %llu; worst gap %.1f ms (bound %.0f ms)\n",
         n, bad, left, partial, states, worst_ms, gap_ms);
  tsb_sse_free(p);
  return bad ? 1 : 0;
}
