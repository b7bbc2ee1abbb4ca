/*
 * The lab as trishake-web knows it (prefix tsweb_lab): every bench's
 * server, latest state, table and request history, and the stream of
 * events the pages follow. One owner: the lab's lock guards all of it; the
 * DDS thread writes, the HTTP threads read. No I/O under the lock: events
 * are formatted before it is taken, and freed after it is let go.
 */
#ifndef TRISHAKE_WEB_LAB_H
#define TRISHAKE_WEB_LAB_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "trishake/ddsclient.h"

typedef struct tsweb_lab tsweb_lab;

/* At most this many benches are followed (more are counted, not shown). */
enum { TSWEB_BENCHES_MAX = 64 };
/* The stream's ring: a page that falls this many events behind resyncs. */
enum { TSWEB_EVENTS_MAX = 4096 };
/* A bench's states reach the stream at most this often (the page's rate). */
#define TSWEB_STATE_HZ_MAX 50.0

/* A table publishes its TableState every 0.1 s (and at each change): it is
 * silent when none came for tsc_server_silence_s of this rate. */
#define TSWEB_TABLE_STATE_HZ 10.0

/* A lab keeping `history` requests per bench (>= 1). NULL: no memory. */
tsweb_lab *tsweb_lab_new(unsigned history);
/* After every stream has ended (tsweb_lab_close, then the HTTP server stopped). */
void tsweb_lab_free(tsweb_lab *lab);

/* What the domain says (the DDS thread; wall_ns: the writer's timestamp). */
void tsweb_lab_info(tsweb_lab *lab, const tsdc_server_info *info, int64_t wall_ns);
void tsweb_lab_state(tsweb_lab *lab, const trishake_BenchState *st, int64_t wall_ns);
void tsweb_lab_status(tsweb_lab *lab, const trishake_RequestStatus *st, int64_t wall_ns);
void tsweb_lab_table(tsweb_lab *lab, const tsdc_table_info *t, int64_t wall_ns);

/* JSON texts (malloc'd, the caller frees; NULL: no memory).
 * benches: every bench with a server (status --json --long's fields, and
 * "table", "live", "server_silent", "table_silent" (a table seen, none of
 * its states since its silence time), "state_age_s", "table_age_s",
 * "history_size").
 * requests: the requests of `bench` seen, newest first; *known false (and
 * NULL) when no such bench. */
char *tsweb_lab_benches_json(tsweb_lab *lab);
char *tsweb_lab_requests_json(tsweb_lab *lab, const char *bench, bool *known);

/* The stream: *next is a reader's cursor (start at 0: from what comes
 * next). Waits up to wait_s for an event; returns 1 with *text (an SSE
 * event, malloc'd), 0 on timeout, -1 once the lab is closed. A reader left
 * behind by the ring gets a "resync" event and goes on from the oldest. */
int tsweb_lab_next_event(tsweb_lab *lab, uint64_t *next, double wait_s, char **text);
/* The newest state of request_id on bench `id` as the lab saw it, and the
 * time its server takes to end a run after an abort (its lead time and abort
 * ramp, s). Returns 1 (both set), 0 (a bench of that id with a server, but
 * no such request seen: *stop_s set) or -1 (no such bench). */
int tsweb_lab_request_state(tsweb_lab *lab, const char *id, const char *request_id,
                            trishake_RequestState *state, double *stop_s);
/* A "tick" event: the gateway's time, the benches whose server is silent
 * ("silent") and those whose table is ("table_silent"). */
char *tsweb_lab_tick(tsweb_lab *lab);
/* Ends every stream (their waits return -1). */
void tsweb_lab_close(tsweb_lab *lab);

/* Monotonic clock, s. */
double tsweb_now_s(void);

#endif
