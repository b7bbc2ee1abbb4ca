/* Pacing statistics of a run: how late each block was published relative
 * to its schedule (its first sample's due time minus the lead time). */
#ifndef TSD_PACING_H
#define TSD_PACING_H

#include <stddef.h>

#include "log.h"

typedef struct tsd_pacing {
  double *late_s;
  size_t n, cap;
} tsd_pacing;

int tsd_pacing_init(tsd_pacing *p, size_t expected);
void tsd_pacing_fini(tsd_pacing *p);
void tsd_pacing_add(tsd_pacing *p, double late_s);
/* Logs "pacing <id>: rate_hz=R blocks=N late_us p50=A p99=B max=C" at info
 * (bench-server reads this line). */
void tsd_pacing_log(tsd_pacing *p, const tsd_log *log, const char *request_id, double rate_hz);

#endif
