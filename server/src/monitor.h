/* The monitor thread: publishes BenchState at monitor_rate_hz (best effort:
 * a stalled monitor costs nothing) and tidies up reply routes. */
#ifndef TSD_MONITOR_H
#define TSD_MONITOR_H

void *tsd_monitor_main(void *arg); /* arg: tsd_server * */

#endif
