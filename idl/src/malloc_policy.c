/* glibc's malloc thresholds for a process that moves large samples (see
 * tsw_malloc_policy in wire.h). */
#include <stdlib.h>
#include <string.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "trishake/wire.h"

/* Cyclone serialises every large block into one buffer of ~200-480 KB that
 * is freed by another thread once the block is acknowledged (writer) or
 * taken (reader). With glibc's defaults (buffers above 128 KB mapped and
 * unmapped one by one, the heap top given back above 128 KB) each block's
 * pages are faulted in afresh (~4 us a page on the test VM). Measured per
 * 600 000-sample prediction: daemon 1300-1750 page faults -> ~110 and half
 * the flow-control waits; client CPU 78-118 ms -> 29-32 ms. Freed memory
 * then stays in the process for reuse, bounded by the peak in use. */
void tsw_malloc_policy(void) {
#ifdef __GLIBC__
  const char *t = getenv("GLIBC_TUNABLES"); /* the user's own tuning wins */
  if ((t && strstr(t, "glibc.malloc.")) || getenv("MALLOC_TRIM_THRESHOLD_") ||
      getenv("MALLOC_MMAP_THRESHOLD_"))
    return;
  (void)mallopt(M_MMAP_THRESHOLD, 32 << 20);
  (void)mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}
