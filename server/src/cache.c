/* The pool of kept-prediction regions (see cache.h). The list and the
 * budget are guarded by srv->lock; mapping and unmapping happen outside it
 * (unmapping 72 MB takes milliseconds). */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS, madvise */
#include "cache.h"

#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>

enum { HUGE_BYTES = 2u << 20, SMALL_ROUND = 64u << 10 };

static size_t rounded(size_t bytes) {
  size_t r = bytes >= HUGE_BYTES / 2 ? HUGE_BYTES : SMALL_ROUND;
  return (bytes + r - 1) / r * r;
}

/* A mapping of `bytes` (already rounded), 2 MiB-aligned when large so
 * that the kernel can back it with huge pages. */
static void *map(size_t bytes) {
  if (bytes < HUGE_BYTES) {
    void *p = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    return p == MAP_FAILED ? NULL : p;
  }
  size_t span = bytes + HUGE_BYTES;
  char *p = mmap(NULL, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED)
    return NULL;
  uintptr_t a = ((uintptr_t)p + HUGE_BYTES - 1) & ~(uintptr_t)(HUGE_BYTES - 1);
  size_t head = a - (uintptr_t)p, tail = span - head - bytes;
  if (head)
    munmap(p, head);
  if (tail)
    munmap((char *)a + bytes, tail);
#ifdef MADV_HUGEPAGE
  (void)madvise((void *)a, bytes, MADV_HUGEPAGE); /* a hint: fine if refused */
#endif
  return (void *)a;
}

static void unmap_all(tsd_region *list) {
  while (list) {
    tsd_region *rg = list;
    list = rg->next;
    munmap(rg->mem, rg->bytes);
    free(rg);
  }
}

tsd_region *tsd_cache_take(tsd_server *srv, size_t bytes) {
  size_t need = rounded(bytes ? bytes : 1);
  tsd_region *evicted = NULL, *got = NULL;
  bool charged = false;
  pthread_mutex_lock(&srv->lock);
  /* The smallest pooled region that fits: already touched, no faults. */
  tsd_region **best = NULL;
  for (tsd_region **pp = &srv->cache_pool; *pp; pp = &(*pp)->next)
    if ((*pp)->bytes >= need && (!best || (*pp)->bytes < (*best)->bytes))
      best = pp;
  if (best) {
    got = *best;
    *best = got->next;
    got->next = NULL;
  } else {
    /* Make room from regions too small for this one: they would not
     * have been used anyway. */
    while (srv->cache_free_bytes < need && srv->cache_pool) {
      tsd_region *rg = srv->cache_pool;
      srv->cache_pool = rg->next;
      srv->cache_free_bytes += rg->bytes;
      rg->next = evicted;
      evicted = rg;
    }
    if (need <= srv->cache_free_bytes) {
      srv->cache_free_bytes -= need;
      charged = true;
    }
  }
  pthread_mutex_unlock(&srv->lock);
  unmap_all(evicted);
  if (got || !charged)
    return got;
  got = calloc(1, sizeof *got);
  if (got && !(got->mem = map(need))) {
    free(got);
    got = NULL;
  }
  if (!got) {
    pthread_mutex_lock(&srv->lock);
    srv->cache_free_bytes += need;
    pthread_mutex_unlock(&srv->lock);
    return NULL;
  }
  got->bytes = need;
  return got;
}

void tsd_cache_give(tsd_server *srv, tsd_region *rg) {
  if (!rg)
    return;
  rg->idle_since = tsd_now_s();
  pthread_mutex_lock(&srv->lock);
  rg->next = srv->cache_pool;
  srv->cache_pool = rg;
  pthread_mutex_unlock(&srv->lock);
}

void tsd_cache_trim(tsd_server *srv, double idle_s) {
  double now = tsd_now_s();
  tsd_region *old = NULL;
  pthread_mutex_lock(&srv->lock);
  for (tsd_region **pp = &srv->cache_pool; *pp;) {
    tsd_region *rg = *pp;
    if (idle_s < 0 || now - rg->idle_since > idle_s) {
      *pp = rg->next;
      srv->cache_free_bytes += rg->bytes;
      rg->next = old;
      old = rg;
    } else {
      pp = &rg->next;
    }
  }
  pthread_mutex_unlock(&srv->lock);
  unmap_all(old);
}
