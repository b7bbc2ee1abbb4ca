/* Memory for keeping a prediction between its pass and its delivery, from
 * the budget cache_mb. Regions are mapped once and kept in a pool for the
 * next predictions (a first touch of fresh memory is a page fault per 4 KiB,
 * measured at ~4 us each here: 0.4 s for the 72 MB of a 60 s, 10 kHz
 * prediction), large ones with transparent huge pages where the kernel
 * offers them. Pooled regions count against the budget; they are unmapped
 * when idle for TSD_CACHE_IDLE_S or when a new region needs their room. */
#ifndef TSD_CACHE_H
#define TSD_CACHE_H

#include <stddef.h>

#include "server.h"

#define TSD_CACHE_IDLE_S 10.0

typedef struct tsd_region {
  struct tsd_region *next; /* in srv->cache_pool */
  void *mem;
  size_t bytes;      /* mapped (what the budget is charged) */
  double idle_since; /* monotonic s, while pooled */
} tsd_region;

/* A region of at least `bytes` (a pooled one if one is big enough), or
 * NULL when the budget (or the system) has no room: the caller then
 * computes the samples twice. */
tsd_region *tsd_cache_take(tsd_server *srv, size_t bytes);
/* Back into the pool (NULL: nothing). */
void tsd_cache_give(tsd_server *srv, tsd_region *rg);
/* Unmaps pooled regions idle for more than idle_s (< 0: all of them). */
void tsd_cache_trim(tsd_server *srv, double idle_s);

#endif
