/* Liveliness: writers', asserted from a thread of their own, and keeping
 * which writers a reader has lost. A client's writers offer
 * MANUAL_BY_PARTICIPANT liveliness with a lease of TSW_WRITER_LEASE_MS
 * (qos.c), asserted here every TSW_ASSERT_MS: 0.75 s of margin. AUTOMATIC
 * liveliness was tried: Cyclone 0.10 asserts it every 0.8 lease (0.16 s of
 * margin), and a lapse removes the peer's whole participant. */
#define _GNU_SOURCE /* pthread_setname_np, syscall(SYS_gettid) */
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "trishake/wire.h"

struct tsw_liveliness {
  dds_entity_t wr[TSW_ALIVE_WRITERS_MAX];
  size_t n;
  pthread_t thread;
  pthread_mutex_t lock;
  pthread_cond_t cond;
  bool stop;
};

static void *assert_main(void *arg) {
  tsw_liveliness *l = arg;
  bool reported = false;
  (void)pthread_setname_np(pthread_self(), TSW_ALIVE_THREAD);
  (void)tsw_thread_raise((pid_t)syscall(SYS_gettid)); /* not allowed: the process's nice */
  pthread_mutex_lock(&l->lock);
  while (!l->stop) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    long long ns = ts.tv_nsec + (long long)TSW_ASSERT_MS * 1000000LL;
    ts.tv_sec += (time_t)(ns / 1000000000LL);
    ts.tv_nsec = (long)(ns % 1000000000LL);
    (void)pthread_cond_timedwait(&l->cond, &l->lock, &ts); /* a timeout or stop */
    if (l->stop)
      break;
    pthread_mutex_unlock(&l->lock);
    dds_return_t rc = 0;
    for (size_t i = 0; i < l->n; i++) {
      const dds_return_t r = dds_assert_liveliness(l->wr[i]);
      if (r < 0) rc = r;
    }
    if (rc < 0 && !reported) { /* once: peers will soon say we are gone */
      fprintf(stderr, "trishake: asserting DDS liveliness: %s\n", dds_strretcode(rc));
      reported = true;
    }
    pthread_mutex_lock(&l->lock);
  }
  pthread_mutex_unlock(&l->lock);
  return NULL;
}

tsw_liveliness *tsw_liveliness_start(const dds_entity_t *writers, size_t n) {
  if (n > TSW_ALIVE_WRITERS_MAX)
    return NULL;
  tsw_liveliness *l = calloc(1, sizeof *l);
  if (!l)
    return NULL;
  for (size_t i = 0; i < n; i++)
    l->wr[i] = writers[i];
  l->n = n;
  pthread_condattr_t ca;
  bool ok = pthread_condattr_init(&ca) == 0;
  ok = ok && pthread_condattr_setclock(&ca, CLOCK_MONOTONIC) == 0;
  ok = ok && pthread_mutex_init(&l->lock, NULL) == 0;
  ok = ok && pthread_cond_init(&l->cond, &ca) == 0;
  ok = ok && pthread_create(&l->thread, NULL, assert_main, l) == 0;
  (void)pthread_condattr_destroy(&ca);
  if (!ok) {
    free(l);
    return NULL;
  }
  return l;
}

void tsw_liveliness_stop(tsw_liveliness *l) {
  if (!l)
    return;
  pthread_mutex_lock(&l->lock);
  l->stop = true;
  pthread_cond_signal(&l->cond);
  pthread_mutex_unlock(&l->lock);
  pthread_join(l->thread, NULL);
  pthread_cond_destroy(&l->cond);
  pthread_mutex_destroy(&l->lock);
  free(l);
}

static double mono_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Removes entry i (caller holds l->lock). */
static void lost_remove(tsw_lost_writers *l, size_t i) {
  l->n--;
  l->handle[i] = l->handle[l->n];
  l->since_s[i] = l->since_s[l->n];
}

/* Adds h (caller holds l->lock); on no memory every writer counts as lost
 * from now on: a run stops rather than play on without its client. */
static void lost_add(tsw_lost_writers *l, dds_instance_handle_t h, double now_s) {
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 64;
    dds_instance_handle_t *hh = realloc(l->handle, cap * sizeof *hh);
    if (hh)
      l->handle = hh;
    double *ss = hh ? realloc(l->since_s, cap * sizeof *ss) : NULL;
    if (ss)
      l->since_s = ss;
    if (!hh || !ss) {
      l->out_of_memory = true;
      return;
    }
    l->cap = cap;
  }
  l->handle[l->n] = h;
  l->since_s[l->n] = now_s;
  l->n++;
}

static void on_liveliness(dds_entity_t rd, const dds_liveliness_changed_status_t st, void *arg) {
  (void)rd;
  tsw_lost_writers *l = arg;
  const dds_instance_handle_t h = st.last_publication_handle;
  /* alive -1: lapsed (not_alive +1) or left; alive +1: new or back. A
   * not-alive writer that then leaves changes only not_alive. */
  if (st.alive_count_change == 0 || h == DDS_HANDLE_NIL)
    return;
  const bool lost = st.alive_count_change < 0;
  pthread_mutex_lock(&l->lock);
  for (size_t i = 0; i < l->n; i++)
    if (l->handle[i] == h) {
      lost_remove(l, i);
      break;
    }
  if (lost)
    lost_add(l, h, mono_s());
  pthread_mutex_unlock(&l->lock);
  if (l->on_change)
    l->on_change(l->ctx, lost, &st);
}

/* Initialises l and returns its listener (NULL: no memory). */
static dds_listener_t *lost_listener(tsw_lost_writers *l) {
  l->handle = NULL;
  l->since_s = NULL;
  l->n = l->cap = 0;
  l->out_of_memory = false;
  if (pthread_mutex_init(&l->lock, NULL) != 0)
    return NULL;
  dds_listener_t *ls = dds_create_listener(l);
  if (!ls) {
    pthread_mutex_destroy(&l->lock);
    return NULL;
  }
  dds_lset_liveliness_changed(ls, on_liveliness);
  return ls;
}

dds_entity_t tsw_lost_reader(dds_entity_t parent, dds_entity_t topic, const dds_qos_t *qos,
                             tsw_lost_writers *l) {
  dds_listener_t *ls = lost_listener(l);
  if (!ls)
    return DDS_RETCODE_OUT_OF_RESOURCES;
  const dds_entity_t rd = dds_create_reader(parent, topic, qos, ls);
  dds_delete_listener(ls);
  if (rd < 0)
    pthread_mutex_destroy(&l->lock);
  return rd;
}

void tsw_lost_fini(tsw_lost_writers *l) {
  free(l->handle);
  free(l->since_s);
  l->handle = NULL;
  l->since_s = NULL;
  l->n = l->cap = 0;
  pthread_mutex_destroy(&l->lock);
}

size_t tsw_lost_prune(tsw_lost_writers *l, double older_than_s,
                      bool (*keep)(void *ctx, dds_instance_handle_t h), void *ctx) {
  const double now = mono_s();
  pthread_mutex_lock(&l->lock);
  for (size_t i = 0; i < l->n;)
    if (now - l->since_s[i] > older_than_s && !keep(ctx, l->handle[i]))
      lost_remove(l, i);
    else
      i++;
  size_t n = l->n;
  pthread_mutex_unlock(&l->lock);
  return n;
}

bool tsw_writer_lost(tsw_lost_writers *l, dds_instance_handle_t h, double *since_s) {
  return tsw_writer_lost_after(l, h, 1e-3 * TSW_LOST_GRACE_MS, since_s);
}

bool tsw_writer_lost_after(tsw_lost_writers *l, dds_instance_handle_t h, double grace_s,
                           double *since_s) {
  if (h == DDS_HANDLE_NIL)
    return false;
  const double now = mono_s();
  bool lost = false;
  pthread_mutex_lock(&l->lock);
  if (l->out_of_memory) {
    lost = true;
    if (since_s)
      *since_s = now;
  }
  for (size_t i = 0; i < l->n && !lost; i++)
    if (l->handle[i] == h && now - l->since_s[i] >= grace_s) {
      lost = true;
      if (since_s)
        *since_s = l->since_s[i];
    }
  pthread_mutex_unlock(&l->lock);
  return lost;
}
