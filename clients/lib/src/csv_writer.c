/* The two-thread CSV writer (csv_writer.h). Blocks are handed out in
 * order to whichever thread asks first, so that a worker the scheduler
 * keeps off the CPU only means the caller formats more: the caller never
 * waits for a block nobody is formatting. */
#define _POSIX_C_SOURCE 200809L /* pthread_sigmask */

#include "csv_writer.h"

#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>

struct tsc__csv_writer {
  FILE *f;
  char *slot[TSC__CSV_SLOTS]; /* block j is formatted into slot[j % TSC__CSV_SLOTS] */
  bool has_worker;
  pthread_t worker;
  pthread_mutex_t mu;
  pthread_cond_t to_worker; /* a block to claim, or quit */
  pthread_cond_t to_caller; /* a block formatted */
  /* The write in progress, under mu. */
  const tsk_sample *s;
  size_t n_rows, n_blocks; /* n_blocks 0: no write in progress */
  size_t claimed;          /* blocks handed out (to either thread) */
  size_t written;          /* blocks in the stream */
  size_t ready[TSC__CSV_SLOTS]; /* 1 + the block formatted in the slot, 0: none */
  size_t slot_len[TSC__CSV_SLOTS];
  bool worker_busy; /* formatting a claimed block: the caller may not return */
  bool quit;
  uint64_t worker_blocks;
};

/* Rows of block j of the write in progress. */
static size_t tsc__block_rows(const tsc__csv_writer *w, size_t j) {
  const size_t first = j * TSC__CSV_BLOCK_ROWS, left = w->n_rows - first;
  return left < TSC__CSV_BLOCK_ROWS ? left : TSC__CSV_BLOCK_ROWS;
}

/* A block may be handed out when there is one left and its slot has been
 * written (the slot of block j - TSC__CSV_SLOTS). Under mu. */
static bool tsc__claimable(const tsc__csv_writer *w) {
  return w->claimed < w->n_blocks && w->claimed < w->written + TSC__CSV_SLOTS;
}

/* Formats the claimed block j (mu not held: the samples and slot j are
 * this thread's until it marks the block ready under mu). */
static size_t tsc__format(const tsc__csv_writer *w, size_t j) {
  return tsc__csv_rows(w->s + j * TSC__CSV_BLOCK_ROWS, tsc__block_rows(w, j),
                       w->slot[j % TSC__CSV_SLOTS]);
}

/* Records block j as formatted. Under mu. */
static void tsc__mark_ready(tsc__csv_writer *w, size_t j, size_t len) {
  w->slot_len[j % TSC__CSV_SLOTS] = len;
  w->ready[j % TSC__CSV_SLOTS] = j + 1;
}

/* The worker: claims and formats blocks until told to quit, which the
 * owner does once (tsc__csv_writer_free), so the loop ends with the
 * writer. */
static void *tsc__worker(void *arg) {
  tsc__csv_writer *w = arg;
  (void)pthread_mutex_lock(&w->mu);
  while (!w->quit) {
    if (!tsc__claimable(w)) {
      (void)pthread_cond_wait(&w->to_worker, &w->mu);
      continue;
    }
    const size_t j = w->claimed++;
    w->worker_busy = true;
    (void)pthread_mutex_unlock(&w->mu);
    const size_t len = tsc__format(w, j);
    (void)pthread_mutex_lock(&w->mu);
    tsc__mark_ready(w, j, len);
    w->worker_busy = false;
    w->worker_blocks++;
    (void)pthread_cond_signal(&w->to_caller);
  }
  (void)pthread_mutex_unlock(&w->mu);
  return NULL;
}

/* Starts the worker with every signal blocked in it, so that signals go
 * to the caller's threads as they did before it existed. Returns true
 * when it runs. */
static bool tsc__start_worker(tsc__csv_writer *w) {
  sigset_t all, old;
  if (sigfillset(&all) != 0 || pthread_sigmask(SIG_BLOCK, &all, &old) != 0) return false;
  const bool ok = pthread_create(&w->worker, NULL, tsc__worker, w) == 0;
  (void)pthread_sigmask(SIG_SETMASK, &old, NULL); /* restoring a mask it just read */
  return ok;
}

tsc__csv_writer *tsc__csv_writer_new(FILE *f, bool two_threads) {
  tsc__csv_writer *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->f = f;
  const int slots = two_threads ? TSC__CSV_SLOTS : 1; /* one thread: one block at a time */
  for (int k = 0; k < slots; k++)
    if (!(w->slot[k] = malloc((size_t)TSC__CSV_BLOCK_ROWS * TSC__CSV_ROW_MAX))) {
      tsc__csv_writer_free(w);
      errno = ENOMEM;
      return NULL;
    }
  if (!two_threads) return w;
  if (pthread_mutex_init(&w->mu, NULL) != 0) return w;
  if (pthread_cond_init(&w->to_worker, NULL) != 0) {
    (void)pthread_mutex_destroy(&w->mu);
    return w;
  }
  if (pthread_cond_init(&w->to_caller, NULL) != 0) {
    (void)pthread_cond_destroy(&w->to_worker);
    (void)pthread_mutex_destroy(&w->mu);
    return w;
  }
  w->has_worker = tsc__start_worker(w);
  if (!w->has_worker) {
    (void)pthread_cond_destroy(&w->to_caller);
    (void)pthread_cond_destroy(&w->to_worker);
    (void)pthread_mutex_destroy(&w->mu);
  }
  return w;
}

/* Both threads format, the caller writes in order. Returns 0 or -1. */
static int tsc__write_two(tsc__csv_writer *w, const tsk_sample *s, size_t n) {
  (void)pthread_mutex_lock(&w->mu);
  w->s = s;
  w->n_rows = n;
  w->n_blocks = (n + TSC__CSV_BLOCK_ROWS - 1) / TSC__CSV_BLOCK_ROWS;
  w->claimed = w->written = 0;
  for (int k = 0; k < TSC__CSV_SLOTS; k++) w->ready[k] = 0;
  (void)pthread_cond_signal(&w->to_worker);
  int rc = 0, write_errno = 0;
  /* Each turn writes a block, formats one, or waits for the one the
   * worker is formatting: at most 2 * n_blocks turns that do work. */
  while (w->written < w->n_blocks) {
    const size_t k = w->written % TSC__CSV_SLOTS;
    if (w->ready[k] == w->written + 1) {
      const size_t len = w->slot_len[k];
      (void)pthread_mutex_unlock(&w->mu);
      const bool ok = fwrite(w->slot[k], 1, len, w->f) == len;
      const int e = errno;
      (void)pthread_mutex_lock(&w->mu);
      if (!ok) {
        rc = -1;
        write_errno = e;
        break;
      }
      w->written++;
      (void)pthread_cond_signal(&w->to_worker); /* its slot is free */
    } else if (tsc__claimable(w)) {
      const size_t j = w->claimed++;
      (void)pthread_mutex_unlock(&w->mu);
      const size_t len = tsc__format(w, j);
      (void)pthread_mutex_lock(&w->mu);
      tsc__mark_ready(w, j, len);
    } else {
      (void)pthread_cond_wait(&w->to_caller, &w->mu);
    }
  }
  /* No more blocks handed out; the one the worker holds reads `s`. */
  w->n_blocks = w->claimed;
  while (w->worker_busy) (void)pthread_cond_wait(&w->to_caller, &w->mu);
  w->n_blocks = w->n_rows = 0;
  w->s = NULL;
  (void)pthread_mutex_unlock(&w->mu);
  if (rc != 0) errno = write_errno;
  return rc;
}

int tsc__csv_writer_write(tsc__csv_writer *w, const tsk_sample *s, size_t n) {
  if (w->has_worker && n >= TSC__CSV_TWO_THREADS_MIN) return tsc__write_two(w, s, n);
  return tsc__csv_write_blocks(w->f, s, n, w->slot[0], TSC__CSV_BLOCK_ROWS);
}

int tsc__csv_writer_threads(const tsc__csv_writer *w) { return w->has_worker ? 2 : 1; }

uint64_t tsc__csv_writer_worker_blocks(tsc__csv_writer *w) {
  if (!w->has_worker) return 0;
  (void)pthread_mutex_lock(&w->mu);
  const uint64_t n = w->worker_blocks;
  (void)pthread_mutex_unlock(&w->mu);
  return n;
}

void tsc__csv_writer_free(tsc__csv_writer *w) {
  if (!w) return;
  if (w->has_worker) {
    (void)pthread_mutex_lock(&w->mu);
    w->quit = true;
    (void)pthread_cond_signal(&w->to_worker);
    (void)pthread_mutex_unlock(&w->mu);
    (void)pthread_join(w->worker, NULL);
    (void)pthread_cond_destroy(&w->to_caller);
    (void)pthread_cond_destroy(&w->to_worker);
    (void)pthread_mutex_destroy(&w->mu);
  }
  for (int k = 0; k < TSC__CSV_SLOTS; k++) free(w->slot[k]);
  free(w);
}
