/* The parallel prediction pass (see pass.h). A job is cut into chunks of
 * consecutive samples; the predict worker and any idle helper claim chunks
 * in increasing order from one atomic counter, each into its own summary,
 * so that every thread sees its samples in time order. */
#include "pass.h"

#include "record_play.h"

#include "threads.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "trishake/records.h"

enum { MAX_THREADS = 16 };

struct tsd_pass_job {
  struct tsd_pass_job *next; /* in the pool's open list */
  const tsk_model *model;
  const tsk_profile *profile;
  /* A sampled record's spline (NULL: none): its evaluator belongs to one
   * thread, so each helper evaluates through one of its own (same spline,
   * same gain, so the same doubles). */
  const struct tsr_spline *spline;
  double gain;
  double rate_hz;
  uint64_t n, n_chunks;
  uint32_t chunk;
  const tsd_plan *plan;
  double *packed;
  atomic_uint_fast64_t next_chunk;
  atomic_uint_fast64_t fail_chunk; /* lowest chunk that failed, UINT64_MAX: none */
  const atomic_bool *abort_flag, *stop_flag; /* the request's, the server's */
  atomic_bool stopped;             /* a flag was seen: the pass gave up */
  uint32_t joined, active;         /* guarded by the pool lock */
  tsk_summary part[MAX_THREADS];   /* part[0]: the worker's */
};

struct tsd_pass_pool {
  pthread_mutex_t lock;
  pthread_cond_t work, done;
  bool stopping;
  struct tsd_pass_job *open; /* jobs helpers may join */
  uint32_t idle;             /* helpers waiting for work */
  pthread_t *threads;
  uint32_t n;
};

/* ------------------------------------------------------------------ */
/* Plan and columns                                                     */

void tsd_plan_init(tsd_plan *p, uint64_t n, uint32_t first, uint32_t rest) {
  p->n = n;
  p->first = first ? first : 1;
  p->rest = rest ? rest : p->first;
}

uint64_t tsd_plan_blocks(const tsd_plan *p) {
  if (p->n <= p->first)
    return 1;
  return 1 + (p->n - p->first + p->rest - 1) / p->rest;
}

uint64_t tsd_plan_start(const tsd_plan *p, uint64_t b) {
  return b == 0 ? 0 : p->first + (b - 1) * (uint64_t)p->rest;
}

uint32_t tsd_plan_count(const tsd_plan *p, uint64_t b) {
  uint64_t s = tsd_plan_start(p, b), e = s + (b == 0 ? p->first : p->rest);
  return (uint32_t)((e < p->n ? e : p->n) - s);
}

/* The block holding sample k. */
static uint64_t plan_block_of(const tsd_plan *p, uint64_t k) {
  return k < p->first ? 0 : 1 + (k - p->first) / p->rest;
}

tsk_columns tsd_packed_columns(double *block, uint32_t count) {
  size_t n3 = 3 * (size_t)count;
  return (tsk_columns){block, block + n3, block + 2 * n3, block + 3 * n3, block + 4 * n3};
}

/* The columns of the block holding sample k, from sample k on; returns
 * how many samples of that block they hold from k. */
static size_t block_columns(const tsd_plan *plan, double *packed, uint64_t k, tsk_columns *c) {
  uint64_t b = plan_block_of(plan, k), start = tsd_plan_start(plan, b);
  uint32_t n = tsd_plan_count(plan, b);
  size_t at = 3 * (size_t)(k - start);
  *c = tsd_packed_columns(packed + TSD_PACKED_DOUBLES * start, n);
  c->p += at;
  c->rho_m += at;
  c->rhodot_mps += at;
  c->rhoddot_mps2 += at;
  c->tau_N += at;
  return n - (size_t)(k - start);
}

/* Samples k0 .. k0 + count - 1 predicted into their blocks of `packed`,
 * one call per block a chunk overlaps (a sample does not depend on where
 * a call starts). Returns as tsk_predict_columns. */
static int predict_kept(const struct tsd_pass_job *job, const tsk_profile *profile, uint64_t k0,
                        size_t count, tsk_summary *s) {
  for (uint64_t k = k0, end = k0 + count; k < end;) {
    tsk_columns cols;
    size_t room = block_columns(job->plan, job->packed, k, &cols);
    size_t n = end - k < room ? (size_t)(end - k) : room;
    int rc = tsk_predict_columns(job->model, profile, job->rate_hz, k, n, &cols, s, NULL);
    if (rc < 0)
      return rc;
    k += n;
  }
  return TSK_OK;
}

/* ------------------------------------------------------------------ */
/* The work                                                             */

static void work(struct tsd_pass_job *job, const tsk_profile *profile, uint32_t slot) {
  tsk_summary *s = &job->part[slot];
  for (;;) {
    uint64_t c = atomic_fetch_add(&job->next_chunk, 1);
    if (c >= job->n_chunks || c > atomic_load(&job->fail_chunk))
      return;
    /* Abort and shutdown stop a pass within one chunk (~0.1 ms). */
    if (atomic_load(job->abort_flag) || atomic_load(job->stop_flag)) {
      atomic_store(&job->stopped, true);
      return;
    }
    uint64_t k0 = c * job->chunk;
    size_t count = (size_t)(job->n - k0 < job->chunk ? job->n - k0 : job->chunk);
    int rc = job->packed ? predict_kept(job, profile, k0, count, s)
                         : tsk_predict_block(job->model, profile, job->rate_hz, k0, count, NULL,
                                             s, NULL);
    if (rc < 0) {
      uint_fast64_t f = atomic_load(&job->fail_chunk);
      while (c < f && !atomic_compare_exchange_weak(&job->fail_chunk, &f, c))
        ;
      return;
    }
  }
}

static void *helper_main(void *arg) {
  tsd_server *srv = arg;
  tsd_thread_role(srv, TSD_ROLE_BATCH);
  struct tsd_pass_pool *pool = srv->pass_pool;
  pthread_mutex_lock(&pool->lock);
  while (!pool->stopping) {
    struct tsd_pass_job *job = pool->open;
    while (job && (job->joined >= MAX_THREADS ||
                   atomic_load(&job->next_chunk) >= job->n_chunks))
      job = job->next;
    if (!job) {
      pool->idle++;
      pthread_cond_wait(&pool->work, &pool->lock);
      pool->idle--;
      continue;
    }
    uint32_t slot = job->joined++;
    job->active++;
    tsk_summary_init(&job->part[slot]);
    pthread_mutex_unlock(&pool->lock);
    tsk_profile own = *job->profile;
    tsr_evaluator *ev = NULL;
    if (!job->spline || tsr_evaluator_create(job->spline, &ev, NULL) == TSR_OK) {
      if (ev) {
        tsr_evaluator_set_gain(ev, job->gain);
        own.source = tsr_evaluator_source(ev);
      }
      work(job, &own, slot);
    } /* else: no memory for an evaluator; the others do the work */
    tsr_evaluator_free(ev);
    pthread_mutex_lock(&pool->lock);
    if (--job->active == 0)
      pthread_cond_broadcast(&pool->done);
  }
  pthread_mutex_unlock(&pool->lock);
  return NULL;
}

int tsd_pass_pool_start(tsd_server *srv, uint32_t n) {
  struct tsd_pass_pool *pool = calloc(1, sizeof *pool);
  if (!pool)
    return -1;
  if (n > MAX_THREADS - 1)
    n = MAX_THREADS - 1;
  if (pthread_mutex_init(&pool->lock, NULL) || pthread_cond_init(&pool->work, NULL) ||
      pthread_cond_init(&pool->done, NULL) || !(pool->threads = calloc(n ? n : 1, sizeof(pthread_t)))) {
    free(pool);
    return -1;
  }
  srv->pass_pool = pool;
  for (; pool->n < n; pool->n++)
    if (pthread_create(&pool->threads[pool->n], NULL, helper_main, srv))
      return -1;
  return 0;
}

void tsd_pass_pool_stop(tsd_server *srv) {
  struct tsd_pass_pool *pool = srv->pass_pool;
  if (!pool)
    return;
  pthread_mutex_lock(&pool->lock);
  pool->stopping = true;
  pthread_cond_broadcast(&pool->work);
  pthread_mutex_unlock(&pool->lock);
  for (uint32_t i = 0; i < pool->n; i++)
    pthread_join(pool->threads[i], NULL);
  pthread_cond_destroy(&pool->work);
  pthread_cond_destroy(&pool->done);
  pthread_mutex_destroy(&pool->lock);
  free(pool->threads);
  free(pool);
  srv->pass_pool = NULL;
}

/* Chunks small enough that the helpers share even a short pass (and the
 * worker never waits long for a helper's last chunk), large enough that
 * claiming one costs nothing. */
static uint32_t chunk_for(uint64_t n, uint32_t threads) {
  uint64_t c = n / (8 * (uint64_t)threads);
  return (uint32_t)(c < 32 ? 32 : c > TSD_PASS_CHUNK_MAX ? TSD_PASS_CHUNK_MAX : c);
}

tsd_pass_job *tsd_pass_job_new(void) { return malloc(sizeof(tsd_pass_job)); }

void tsd_pass_job_free(tsd_pass_job *job) { free(job); }

int tsd_predict_pass(tsd_server *srv, tsd_request *r, const tsd_plan *plan, double *packed,
                     tsd_pass_job *job, tsd_verdict *v) {
  if (tsd_record_build(r, v) < 0)
    return -1;
  struct tsd_pass_pool *pool = srv->pass_pool;
  uint32_t helpers = pool ? pool->n : 0;
  job->next = NULL;
  job->model = &srv->model;
  job->profile = &r->profile;
  job->spline = r->rec_eval ? r->rec_spline : NULL;
  job->gain = r->rec_eval ? tsr_evaluator_gain(r->rec_eval) : 1.0;
  job->rate_hz = r->rate_hz;
  job->n = r->n_samples;
  job->chunk = chunk_for(job->n, 1 + helpers);
  job->n_chunks = (job->n + job->chunk - 1) / job->chunk;
  job->plan = plan;
  job->packed = packed;
  atomic_init(&job->next_chunk, 0);
  atomic_init(&job->fail_chunk, UINT64_MAX);
  job->abort_flag = &r->abort_requested;
  job->stop_flag = &srv->stopping;
  atomic_init(&job->stopped, false);
  job->joined = 1; /* slot 0: this thread */
  job->active = 0;
  tsk_summary_init(&job->part[0]); /* a helper inits the slot it joins in */
  bool shared = helpers > 0 && job->n_chunks > 1 && job->n >= TSD_PASS_SHARED_MIN;
  if (shared) {
    pthread_mutex_lock(&pool->lock);
    job->next = pool->open;
    pool->open = job;
    if (pool->idle > 0)
      pthread_cond_broadcast(&pool->work);
    pthread_mutex_unlock(&pool->lock);
  }
  work(job, &r->profile, 0);
  uint32_t parts = 1;
  if (shared) {
    pthread_mutex_lock(&pool->lock);
    for (struct tsd_pass_job **pp = &pool->open; *pp; pp = &(*pp)->next)
      if (*pp == job) {
        *pp = job->next;
        break;
      }
    while (job->active > 0)
      pthread_cond_wait(&pool->done, &pool->lock);
    parts = job->joined;
    pthread_mutex_unlock(&pool->lock);
  }
  if (atomic_load(&job->stopped))
    return tsd_pass_stopped(srv, r, v);
  uint64_t fail = atomic_load(&job->fail_chunk);
  int rc = TSK_OK;
  tsk_diag diag = {{0}};
  if (fail == UINT64_MAX) {
    r->summary = job->part[0];
    for (uint32_t i = 1; i < parts; i++)
      tsk_summary_merge(&r->summary, &job->part[i]);
  } else {
    /* Rejected: the summary and message of the sequential pass, which
     * stops at the first failing sample. Every chunk before `fail`
     * passed, so the failure is in it. */
    tsk_summary_init(&r->summary);
    uint64_t end = (fail + 1) * job->chunk;
    if (end > job->n)
      end = job->n;
    rc = tsk_predict_block(&srv->model, &r->profile, r->rate_hz, 0, (size_t)end, NULL,
                           &r->summary, &diag);
  }
  return tsd_pass_verdict(r, rc, &diag, v);
}
