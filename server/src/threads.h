/* Scheduling roles of the daemon's threads, and how late the heartbeat
 * wakes (a measure of the daemon's own starvation). */
#ifndef TSD_THREADS_H
#define TSD_THREADS_H

#include "server.h"

typedef enum tsd_role {
  TSD_ROLE_HEARTBEAT, /* BenchState: clients judge the daemon's life by it */
  TSD_ROLE_RUN,       /* paced run blocks */
  TSD_ROLE_BATCH,     /* passes, prediction delivery, validation */
} tsd_role;

/* Gives the calling thread its role's scheduling: batch threads run at
 * TSD_BATCH_NICE above the rest of the daemon, so that its heartbeat, its
 * run thread and Cyclone's receive and lease threads (which judge clients'
 * liveliness) never queue behind its own passes; that needs no privilege,
 * and a failure is logged once and is not fatal. Where the daemon may
 * (wire.h, TSW_LIVELINESS_NICE), the heartbeat and the run thread are
 * also raised above its nice, with Cyclone's threads, so that other
 * processes' work does not delay them either. */
enum { TSD_BATCH_NICE = 5 };
/* With --realtime on, the run thread takes SCHED_FIFO at this priority
 * instead (where the daemon may: root, CAP_SYS_NICE or RLIMIT_RTPRIO), so
 * that no ordinary process on the machine delays a block; it sleeps
 * between blocks, so it takes a few per cent of a core. */
enum { TSD_RUN_RT_PRIORITY = 40 };
void tsd_thread_role(tsd_server *srv, tsd_role role);

/* The heartbeat reports each wake-up's lateness; tsd_lateness_recent_s is
 * the largest of the last 2-3 s (0 when none was late). */
void tsd_lateness_note(tsd_server *srv, double late_s);
double tsd_lateness_recent_s(tsd_server *srv);

/* How much longer a lapse must last before the daemon believes it: the
 * heartbeat's recent lateness, at most 0.3 s (the daemon's own starvation:
 * the assertion that would have renewed the lease may be waiting unread). */
double tsd_starved_extra_s(tsd_server *srv);

/* Whether the client whose request writer is `requester` is lost: its
 * liveliness lapsed (or it left) TSW_LOST_GRACE_MS ago, plus the
 * heartbeat's recent lateness (at most 0.3 s more): when the daemon itself
 * was starved, the assertion that would have renewed the lease may be
 * waiting in its socket, and a wrong verdict ramps a good run down. */
bool tsd_client_lost(tsd_server *srv, dds_instance_handle_t requester, double *since_s);

/* Forgets lost clients that no request in the daemon comes from any more
 * (noticed over 5 s ago), so the lost set stays as large as the requests
 * that may still ask about it. Main thread. */
void tsd_client_lost_prune(tsd_server *srv);

#endif
