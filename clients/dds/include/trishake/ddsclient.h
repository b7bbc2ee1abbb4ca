/*
 * trishake DDS client library (prefix tsdc_): talking to trishaked. One
 * session = one participant with the topics, readers and writers a command
 * needs (QoS from trishake_wire, the same the daemon uses).
 *
 * Errors: functions that can fail return a tsdc_outcome or a negative value
 * and write one line into `err` (no trailing newline, no program prefix).
 * Every wait is bounded by a deadline the caller gives.
 */
#ifndef TRISHAKE_DDSCLIENT_H
#define TRISHAKE_DDSCLIENT_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "trishake/model.h"
#include "trishake/client.h"
#include "trishake/wire.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { TSDC_ID_MAX = 128 };

/* What a session creates. */
enum {
  TSDC_USE_SUBMIT = 1,  /* request writer, status and result readers */
  TSDC_USE_MONITOR = 2, /* bench-state, status and table-state readers */
  TSDC_USE_INFO = 4,    /* server-info reader (always useful: readiness) */
  TSDC_USE_CONTROL = 8, /* control writer, reply reader */
  TSDC_USE_FEEDBACK = 16, /* FeedbackBlock reader (submit --measured) */
  TSDC_USE_TABLE = 32,    /* TableState reader (USE_MONITOR has it too) */
};

typedef struct tsdc_session {
  char bench_id[TSDC_ID_MAX];
  char client_name[TSDC_ID_MAX];
  char reply_partition[TSDC_ID_MAX];
  dds_entity_t pp, topics[TSW_NTOPICS], sub;
  dds_entity_t pub; /* of the request and control writers: pp, or the bench partition's */
  dds_entity_t wr_request, wr_control;
  dds_entity_t rd_status, rd_cmd, rd_force, rd_state, rd_info, rd_reply;
  dds_entity_t rd_table, rd_feedback; /* TableState (monitor), FeedbackBlock */
  unsigned id_counter;
  tsw_liveliness *alive; /* asserts the writers' liveliness (sessions that write) */
  tsc_silence silence;    /* of the bench's server (tsdc_server_gone) */
  bool server_gone;       /* tsdc_server_gone said so: close without lingering */
  double info_rate_hz;    /* its server's monitor_rate_hz, once known */
} tsdc_session;

/* tsdc_session_open's refusal: the permissions of --secure do not grant a
 * writer or reader the session needs (a monitor's identity asked to abort). */
enum { TSDC_DENIED = -2 };

/* Opens a session on `domain` for bench `bench_id`; `client_kind` names the
 * client in its client_name ("submit" -> "trishake-submit@host:pid");
 * `secure_dir` (NULL or "": none) holds DDS Security credentials (README.md,
 * "Security"). Returns 0, TSDC_DENIED with err, or -1 with err (any other
 * failure). */
int tsdc_session_open(tsdc_session *s, uint32_t domain, const char *bench_id,
                      const char *client_kind, unsigned use, const char *secure_dir, char *err,
                      size_t err_size);
/* Deletes the participant (and everything in it). */
void tsdc_session_close(tsdc_session *s);

/* A fresh id: "<host>-<pid>-<n>-<random>", unique across processes. */
void tsdc_make_id(tsdc_session *s, char *buf, size_t size);

typedef enum tsdc_outcome {
  TSDC_OK = 0,       /* done (a predict may still have violations) */
  TSDC_REJECTED,     /* the server refused it; nothing was sent */
  TSDC_ABORTED,      /* REQ_ABORTED or REQ_FAILED */
  TSDC_TIMEOUT,      /* no server, no answer in time, or the server went away */
  TSDC_ERROR,        /* lost or malformed data, a callback failed, DDS error */
} tsdc_outcome;

/* What a server says about itself (from its ServerInfo). */
typedef struct tsdc_server_info {
  char bench_id[TSDC_ID_MAX], host[256], version[64];
  uint32_t pid;
  double started_s, monitor_rate_hz, lead_time_s, default_ramp_s, abort_ramp_s;
  double max_rate_hz, max_duration_s;
  uint32_t block_size, queue_max, max_harmonics;
  tsk_limits limits;
  trishake_RobotDescription robot; /* the robot it serves (plain values) */
} tsdc_server_info;

void tsdc_server_info_from_wire(const trishake_ServerInfo *w, tsdc_server_info *out);

/* Waits until the server of the session's bench is known (its ServerInfo
 * arrived) and, for the parts the session uses, the writers and readers
 * are matched. Returns TSDC_OK (info filled if not NULL) or TSDC_TIMEOUT. */
tsdc_outcome tsdc_wait_server(tsdc_session *s, double timeout_s, tsdc_server_info *info,
                              char *err, size_t err_size);

/* Waits (at most timeout_s) until the session's FeedbackBlock reader
 * (TSDC_USE_FEEDBACK) has matched a writer: a table's feedback is volatile,
 * so what it sends before the match is lost to this reader. Gives up after
 * 2 s when no table's TableState writer has matched either (no table on
 * the domain). Returns whether it matched. */
bool tsdc_wait_feedback(tsdc_session *s, double timeout_s);

/* Whether the server of the session's bench, known before (tsdc_wait_server
 * or a monitor that saw its ServerInfo), has gone: its BenchState stream
 * has been silent for tsc_server_silence_s (trishake/client.h): it died
 * (SIGKILL, a lost host) or stopped. Any other sample of that server
 * counts as a sign of life too (tsdc_note_alive), and a time in which this
 * process itself did not run (a gap between looks) is not counted as
 * silence. Call it often (every 0.1 s); not for TSDC_ANY_BENCH. */
bool tsdc_server_gone(tsdc_session *s);
/* A sample of the session's bench's server arrived (a status, a block). */
void tsdc_note_alive(tsdc_session *s);

/* What to check when no server answers, for an error message: "on domain
 * 0 (benches seen there: ...); CYCLONEDDS_URI is ...; the daemon and this
 * client need ...". */
void tsdc_discovery_hint(tsdc_session *s, char *buf, size_t size);

/* Every ServerInfo on the domain (any bench), waiting up to wait_s for the
 * first (0: just what is there after a short discovery pause of
 * settle_s). Calls `each` per server; returns how many, or -1. */
int tsdc_list_servers(tsdc_session *s, double wait_s, double settle_s,
                      void (*each)(void *ctx, const tsdc_server_info *info), void *ctx);

/* What a table says about itself (from its TableState). */
typedef struct tsdc_table_info {
  char bench_id[TSDC_ID_MAX], host[256], version[64], plant[64];
  char request_id[TSDC_ID_MAX], message[512];
  uint32_t pid;
  trishake_TableMode mode;
  trishake_Reason fault;
  uint64_t samples_executed, late_samples, underruns;
  trishake_TableParams params;
} tsdc_table_info;

void tsdc_table_info_from_wire(const trishake_TableState *w, tsdc_table_info *out);

/* Every table's latest TableState on the domain (durable: a table that
 * runs is there at once; the session needs TSDC_USE_TABLE), waiting
 * settle_s for them to arrive. Calls `each` per table of `bench` (NULL:
 * any); returns how many. */
int tsdc_list_tables(tsdc_session *s, const char *bench, double settle_s,
                     void (*each)(void *ctx, const tsdc_table_info *t), void *ctx);

/* ------------------------------------------------------------------ */
/* Submit and collect                                                   */

/* A uniformly sampled displacement for ProfileRequest.record, added to the
 * harmonics; the daemon plays it through the records library's splines
 * (the same a local `trishake predict --record` builds). */
typedef struct tsdc_record {
  double dt_s;           /* > 0 */
  size_t n;              /* samples of each present channel, >= 2 */
  const double *chan[3]; /* by TSK_AXIS_*, SI; NULL: absent. Borrowed, not copied */
} tsdc_record;

typedef struct tsdc_submit_opts {
  trishake_Mode mode;
  const tsk_profile *profile; /* harmonics only (source must be empty) */
  const tsdc_record *record;  /* NULL: none */
  double rate_hz;
  double timeout_s;           /* the whole request, from submission */
  const char *request_id;     /* NULL: a fresh one */
  /* Non-NULL: the caller's signal flag (the session needs TSDC_USE_CONTROL
   * too). Once it is non-zero the request is aborted on the server and its
   * final status awaited for at most stop_wait_s more (the server's abort
   * ramp and a margin); once it is 2 or more, tsdc_submit returns at once.
   * Either way the outcome is TSDC_ABORTED with `interrupted` set. */
  const volatile sig_atomic_t *stop;
  double stop_wait_s;
  /* With a feedback callback (the session needs TSDC_USE_FEEDBACK): how
   * long after the request ended to wait for the table's last feedback
   * (the block marked last, or this long with none). */
  double feedback_wait_s;
} tsdc_submit_opts;

typedef struct tsdc_callbacks {
  /* Rows in sample order, complete (command and force parts). Non-zero
   * return: stop with TSDC_ERROR. NULL: the blocks are still checked,
   * matched and counted (samples_received), but not rebuilt into rows. */
  int (*rows)(void *ctx, const tsk_sample *s, size_t n);
  /* Every status of this request, in order of arrival. */
  void (*status)(void *ctx, const trishake_RequestStatus *st);
  /* Each CommandBlock as it arrives (CLOCK_MONOTONIC time, s). */
  void (*block)(void *ctx, uint32_t block_seq, uint64_t first_sample, uint32_t count,
                double arrival_s);
  /* Each FeedbackBlock of this request as it arrives (NULL: none taken).
   * Non-zero return: stop with TSDC_ERROR. */
  int (*feedback)(void *ctx, const trishake_FeedbackBlock *b);
  void *ctx;
} tsdc_callbacks;

typedef struct tsdc_submit_result {
  char request_id[TSDC_ID_MAX];
  trishake_RequestState state;
  trishake_Reason reason;
  char message[1024];
  uint64_t samples_total, samples_received;
  uint32_t n_violations;
  bool server_ramp;
  double ramp_s;
  double submitted_s;   /* CLOCK_MONOTONIC when the request was written */
  double first_block_s; /* when its first CommandBlock arrived (0: none) */
  bool complete;        /* every block up to the last arrived, in order */
  bool interrupted;     /* *opts.stop ended it (the abort was sent if anything was) */
  bool final_seen;      /* a final status arrived */
  uint64_t feedback_blocks; /* FeedbackBlocks of it delivered */
  bool feedback_last;       /* the one marked last among them */
  trishake_RequestSummary summary; /* of the final status (measured fields included) */
} tsdc_submit_result;

/* Submits one request and collects its results: blocks reassembled in
 * order (CommandBlock + ForceBlock by block_seq; a gap is an error), until
 * the last block and a final status. The server must be known
 * (tsdc_wait_server) first. */
tsdc_outcome tsdc_submit(tsdc_session *s, const tsdc_submit_opts *o, const tsdc_callbacks *cb,
                         tsdc_submit_result *res, char *err, size_t err_size);

/* ------------------------------------------------------------------ */
/* Monitor, abort                                                       */

/* wall_ns: when the daemon wrote the sample (its source timestamp), ns
 * since the epoch. Each wait's statuses come in that order (those replayed
 * to a monitor that joins late too). */
typedef struct tsdc_monitor_callbacks {
  void (*state)(void *ctx, const trishake_BenchState *st, int64_t wall_ns);
  void (*status)(void *ctx, const trishake_RequestStatus *st, int64_t wall_ns);
  void (*info)(void *ctx, const tsdc_server_info *info, int64_t wall_ns);
  /* Every TableState of the bench (may be NULL). */
  void (*table)(void *ctx, const trishake_TableState *t, int64_t wall_ns);
  /* Once, when a monitor of one bench has seen no server for
   * TSDC_MONITOR_NO_SERVER_S: why, with what to check (may be NULL). */
  void (*no_server)(void *ctx, const char *why);
  void *ctx;
} tsdc_monitor_callbacks;

/* How long a monitor of one bench waits for a server before it says so. */
#define TSDC_MONITOR_NO_SERVER_S 3.0

/* A session's bench id "*" (TSDC_ANY_BENCH) monitors every bench on the
 * domain; true when `bench_id` is one the pattern takes. */
#define TSDC_ANY_BENCH "*"
bool tsdc_bench_matches(const char *pattern, const char *bench_id);

/* The latest BenchState mode (trishake_BenchMode) of each of n benches, -1
 * where none arrived within wait_s (the session needs TSDC_USE_MONITOR).
 * Returns how many are known. */
int tsdc_bench_modes(tsdc_session *s, double wait_s, int n, const char *const *bench_ids,
                     int *modes);

/* Delivers the bench's states and every request status for duration_s
 * (<= 0: until *stop becomes non-zero; stop may be NULL then only the
 * duration ends it). For one bench: TSDC_TIMEOUT when its server, once seen,
 * goes, or when duration_s passed without it (err says what to check). */
tsdc_outcome tsdc_monitor(tsdc_session *s, double duration_s, const volatile sig_atomic_t *stop,
                          const tsdc_monitor_callbacks *cb, char *err, size_t err_size);

/* What the daemon last said about one request. */
typedef struct tsdc_request_state {
  trishake_RequestState state;
  trishake_Reason reason;
  uint32_t status_seq;
  uint64_t samples_done, samples_total;
  char client_name[TSDC_ID_MAX];
  char message[1024];
  tsc_tracking tracking; /* the summary's measured fields (0 samples: none) */
} tsdc_request_state;

/* The newest status of request_id on the session's bench (the session
 * needs TSDC_USE_MONITOR). Statuses are durable: the daemon keeps the last
 * of each live request and of its 256 most recent finished ones, among them
 * those a restarted daemon reports interrupted. Waits up to wait_s for a
 * final one; returns TSDC_OK with *out (the newest seen, final or not) or
 * TSDC_TIMEOUT when none arrived. */
tsdc_outcome tsdc_request_status(tsdc_session *s, const char *request_id, double wait_s,
                                 tsdc_request_state *out, char *err, size_t err_size);

typedef struct tsdc_abort_result {
  bool ok;
  uint32_t n_affected;
  char message[256];
} tsdc_abort_result;

/* A request that is not final yet, from its newest status. */
typedef struct tsdc_live_request {
  char request_id[TSDC_ID_MAX];
  char client_name[TSDC_ID_MAX];
  trishake_Mode mode;
  trishake_RequestState state;
  uint32_t queue_position; /* 1 = next; 0 when not queued */
  uint64_t samples_done, samples_total;
} tsdc_live_request;

/* The live requests of the session's bench (needs TSDC_USE_MONITOR), from
 * the durable statuses collected for settle_s: up to max into out, running
 * first, then the queue in order. Returns how many there are (may exceed
 * max). Marks the statuses read: tsdc_request_status then sees only newer
 * ones. */
int tsdc_live_requests(tsdc_session *s, double settle_s, tsdc_live_request *out, int max);

/* Whether a request in state st has ended (REJECTED, DONE, ABORTED, FAILED). */
bool tsdc_state_final(trishake_RequestState st);
/* The live request a status describes; the order tsdc_live_requests lists
 * them in (qsort's comparison of two tsdc_live_request). */
void tsdc_live_request_from_status(const trishake_RequestStatus *st, tsdc_live_request *r);
int tsdc_live_request_cmp(const void *a, const void *b);

/* Aborts request_id (NULL or "": everything on the bench) and waits up to
 * timeout_s for the server's reply. */
tsdc_outcome tsdc_abort(tsdc_session *s, const char *request_id, double timeout_s,
                        tsdc_abort_result *res, char *err, size_t err_size);

/* Monotonic clock, s. */
double tsdc_now_s(void);

#ifdef __cplusplus
}
#endif

#endif /* TRISHAKE_DDSCLIENT_H */
