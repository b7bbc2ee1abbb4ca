/* The main thread's work: take incoming requests and controls, check their
 * fields, and hand them to the workers. */
#ifndef TSD_DISPATCH_H
#define TSD_DISPATCH_H

#include "server.h"

/* Takes and handles every pending ProfileRequest. */
void tsd_dispatch_requests(tsd_server *srv);
/* Takes and handles every pending Control. */
void tsd_dispatch_controls(tsd_server *srv);

#endif
