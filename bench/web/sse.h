/*
 * Clients of trishake-web's event stream, GET /api/stream (prefix
 * tsb_sse), for bench-web and the stream tests: a pool of N clients on
 * libcurl, all driven by one thread of the pool's, splitting the
 * Server-Sent Events and timing every "state" event against the state's
 * own time (its wall_ms, the daemon's source timestamp).
 */
#ifndef TRISHAKE_BENCH_SSE_H
#define TRISHAKE_BENCH_SSE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct tsb_sse_pool tsb_sse_pool;

/* What one client saw (the clocks are CLOCK_MONOTONIC, s). */
typedef struct tsb_sse_stats {
  long http_code;      /* the response's status (0: none came) */
  int curl_result;     /* the transfer's end (a CURLcode; 0: the server ended it cleanly) */
  bool stopped;        /* ended by tsb_sse_stop, not by the server or an error */
  bool malformed;      /* a state event whose data was no JSON with wall_ms */
  uint64_t states;     /* "state" events */
  uint64_t events;     /* every event, ticks included */
  uint64_t resyncs;    /* "resync" events: the client fell behind the ring */
  double first_state_s, last_state_s, ended_s;
  double max_gap_s;    /* longest time between two state events */
  char error[256];     /* libcurl's words on a failed transfer */
} tsb_sse_stats;

/* Starts n clients (n >= 1) of url (http://HOST:PORT/api/stream). Call
 * from one thread before any other libcurl use (it initialises libcurl).
 * NULL with err on failure (nothing left running). */
tsb_sse_pool *tsb_sse_start(const char *url, int n, char *err, size_t err_size);

/* How many clients have had a state event so far. */
int tsb_sse_ready(tsb_sse_pool *p);

/* From now on (on) or no more (off), the clients keep each state event's
 * delay: the wall clock at its arrival minus its wall_ms, ms. */
void tsb_sse_record(tsb_sse_pool *p, bool on);

/* The delays kept so far by every client, appended to *v (realloc'd, the
 * caller frees; *n its length) and forgotten. Returns 0, -1 on no memory. */
int tsb_sse_take_delays(tsb_sse_pool *p, double **v, size_t *n);

/* Waits up to timeout_s for every client to end by itself (the server
 * closing its streams). Returns how many are still running. */
int tsb_sse_wait(tsb_sse_pool *p, double timeout_s);

/* Ends every client still running and joins them all. */
void tsb_sse_stop(tsb_sse_pool *p);

/* Client i's figures (after tsb_sse_stop). */
const tsb_sse_stats *tsb_sse_stats_of(const tsb_sse_pool *p, int i);

/* After tsb_sse_stop. */
void tsb_sse_free(tsb_sse_pool *p);

/* CLOCK_MONOTONIC and CLOCK_REALTIME, s. */
double tsb_mono_s(void);
double tsb_wall_s(void);

#endif
