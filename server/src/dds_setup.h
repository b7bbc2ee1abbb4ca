/* Creating and tearing down the daemon's DDS entities. */
#ifndef TSD_DDS_SETUP_H
#define TSD_DDS_SETUP_H

#include "server.h"

/* Participant, topics, readers, writers, waitset and guard condition.
 * Returns 0, -1 (logged; whatever was created goes with the participant), or
 * 2 when the security credentials are refused (logged; the exit status). */
int tsd_dds_create(tsd_server *srv);

/* A status writer (publish.c renews it now and then). Returns the writer
 * or a negative DDS return code. */
dds_entity_t tsd_status_writer_create(tsd_server *srv);

#endif
