/* Control requests: aborts of a running, queued or predicting request. */
#ifndef TSD_CONTROL_H
#define TSD_CONTROL_H

#include "server.h"

/* Handles one Control sample and publishes its ControlReply. */
void tsd_control_handle(tsd_server *srv, const trishake_Control *ctl);

#endif
