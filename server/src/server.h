/* The daemon's state shared by its threads. One mutex (lock) guards the
 * queues, the running run and the bench snapshot; DDS calls that may take
 * time (writes, waits) are made outside it. */
#ifndef TSD_SERVER_H
#define TSD_SERVER_H

#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>

#include "config.h"
#include "idset.h"
#include "log.h"
#include "trishake/wire.h"

typedef struct tsd_route tsd_route;

/* Extra fields of one status (publish.h). */
typedef struct tsd_status_extra {
  uint64_t samples_done;
  uint64_t samples_total; /* 0: the request's n_samples */
  bool with_summary;      /* fill Summary from the request's summary */
  uint32_t queue_position; /* REQ_QUEUED: 1 = next */
} tsd_status_extra;

/* The latest status of a request that is not final yet, so that a renewed
 * status writer can carry it on (publish.c). */
typedef struct tsd_last_status {
  trishake_RequestState state;
  trishake_Reason reason;
  char *message; /* malloc'd, or NULL */
  tsd_status_extra extra;
  uint32_t status_seq; /* not r->status_seq: that one moves on before a renewal carries this */
} tsd_last_status;

/* One request, owned by exactly one thread at a time (main thread, then a
 * queue, then a worker or the run thread), which frees it. */
typedef struct tsd_request {
  char bench_id[TSD_ID_MAX];
  char request_id[TSD_ID_MAX];
  char client_name[TSD_ID_MAX];
  char reply_partition[TSD_ID_MAX];
  trishake_Mode mode;
  double rate_hz;
  uint64_t n_samples;
  tsk_profile profile; /* axis harm point into harm[] */
  tsk_harmonic *harm[3];
  struct tsr_spline *rec_spline;   /* a sampled record (record_play.c), or NULL */
  struct tsr_evaluator *rec_eval;  /* its evaluator: profile.source */
  bool server_ramp;    /* the server gave it its default ramp */
  tsk_summary summary; /* of the validation pass */
  dds_instance_handle_t requester; /* publication handle of the client's writer */
  double received_s;               /* monotonic, when the dispatcher took it */
  uint32_t status_seq;             /* guarded by tsd_server.status_lock */
  /* While its status is not final: linked in tsd_server.active_statuses
   * with that status (guarded by tsd_server.status_lock). */
  struct tsd_server *status_owner; /* non-NULL while linked */
  tsd_last_status last_status;
  struct tsd_request *active_prev, *active_next;
  bool abort_requested;            /* guarded by tsd_server.lock */
  struct tsd_request *next;        /* queue link */
} tsd_request;

/* A FIFO of requests. */
typedef struct tsd_queue {
  tsd_request *head, *tail;
  uint32_t length;
} tsd_queue;

/* What BenchState shows, updated by the run thread. */
typedef struct tsd_bench {
  trishake_BenchMode mode;
  char request_id[TSD_ID_MAX];
  uint64_t samples_done, samples_total;
  /* The run's recent samples, so that the monitor can show the one due
   * now: sample k sits at ring[k % ring_size] for k_lo <= k < k_hi. */
  tsk_sample *ring;
  uint32_t ring_size;
  uint64_t k_lo, k_hi;
  double t_start_s, rate_hz; /* sample k is due at t_start_s + k / rate_hz */
  tsk_sample last;           /* the last sample shown (rest when idle) */
} tsd_bench;

typedef struct tsd_server {
  tsd_config cfg;
  tsd_log log;
  tsk_model model;
  double started_wall_s;

  dds_entity_t pp;
  dds_entity_t topics[TSW_NTOPICS];
  dds_entity_t rd_request, rd_control;
  dds_entity_t wr_status, wr_cmd, wr_force, wr_state, wr_info, wr_reply;
  dds_entity_t waitset, guard;

  pthread_mutex_t lock;
  pthread_cond_t cond; /* queues changed, abort, shutdown */
  pthread_cond_t predict_cond; /* predict_q changed, shutdown: one worker per request */
  bool stopping;
  tsd_queue predict_q;  /* predictions waiting for a worker */
  tsd_queue validate_q; /* runs waiting for their prediction pass */
  tsd_queue run_q;      /* validated runs waiting for the bench */
  uint32_t runs_pending; /* validate_q + run_q: what queue_max bounds */
  tsd_request *running;
  tsd_request *live_predicts[64]; /* being delivered, for abort-by-id */
  tsd_bench bench;
  size_t cache_free_bytes; /* what predictions may still keep (cache_mb) */
  struct tsd_region *cache_pool; /* kept-prediction memory not in use (cache.h) */
  struct tsd_pass_pool *pass_pool; /* pass helper threads (pass.h) */
  tsd_idset ids; /* request ids seen (duplicates); main thread only */

  /* Statuses: every write to the status writer, status_seq, the
   * terminal-instance ring and the writer's renewal (publish.c). */
  pthread_mutex_t status_lock;
  dds_entity_t wr_status_prev;    /* the previous status writer, or 0 */
  uint32_t status_written;        /* on wr_status since it was created */
  tsd_request *active_statuses;   /* requests whose status is not final */
  char done_ids[256][TSD_ID_MAX]; /* recent finished requests' status instances */
  unsigned done_next, done_count;

  tsw_lost_writers lost; /* clients' request writers gone (rd_request's listener) */

  pthread_mutex_t routes_lock;
  tsd_route *routes;

  pthread_t *workers;
  uint32_t n_workers;
  pthread_t validator, runner, monitor, signals;
} tsd_server;

/* Monotonic clock, seconds. */
double tsd_now_s(void);

/* Queues (caller holds srv->lock). */
void tsd_queue_push(tsd_queue *q, tsd_request *r);
tsd_request *tsd_queue_pop(tsd_queue *q);
/* Removes `r` if it is in q; returns whether it was. */
bool tsd_queue_remove(tsd_queue *q, tsd_request *r);

tsd_request *tsd_request_new(void);
/* Frees r (unlinking its status from srv->active_statuses if a final
 * status never came). */
void tsd_request_free(tsd_request *r);

/* r's latest status while it is not final (caller holds
 * srv->status_lock): links r into srv->active_statuses, or updates it;
 * tsd_status_unlink takes it out (no-op when not linked). */
void tsd_status_link(tsd_server *srv, tsd_request *r, trishake_RequestState state,
                     trishake_Reason reason, const char *message, const tsd_status_extra *extra);
void tsd_status_unlink(tsd_request *r);

/* Waits on srv->cond (predict workers: srv->predict_cond) for at most
 * timeout_s (caller holds srv->lock). */
void tsd_cond_wait_s(tsd_server *srv, double timeout_s);
void tsd_cond_wait_predict_s(tsd_server *srv, double timeout_s);

#endif
