/* Internals of the trishake client library (prefix tsc__). Not installed. */
#ifndef TRISHAKE_CLIENT_INTERNAL_H
#define TRISHAKE_CLIENT_INTERNAL_H

#include "trishake/client.h"

/* Appends harmonic *h (SI) and adds `offset` to axis `ax`. Returns
 * TSC_EXIT_OK, TSC_EXIT_USAGE (more than TSK_MAX_HARMONICS) or
 * TSC_EXIT_ERROR (out of memory), with `err`. */
int tsc__axis_add(tsc_axis_args *ax, const tsk_harmonic *h, double offset, char *err,
                  size_t err_size);

#endif
