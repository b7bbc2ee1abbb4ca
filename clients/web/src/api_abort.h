/*
 * POST /api/abort (prefix tsweb_api_abort), routed here by http.c: its
 * guards against other sites' pages, its JSON body, and the abort itself
 * through the aborter (abort.h).
 */
#ifndef TRISHAKE_WEB_API_ABORT_H
#define TRISHAKE_WEB_API_ABORT_H

#include <microhttpd.h>
#include <stdbool.h>
#include <stddef.h>

#include "abort.h"
#include "lab.h"

/* The largest body taken (a bigger one is answered 413, with this). */
enum { TSWEB_POST_MAX = 4096 };
#define TSWEB_POST_TOO_BIG "the body is over 4096 bytes"

/* A body as it comes in pieces: at most TSWEB_POST_MAX bytes kept. */
typedef struct tsweb_post {
  char buf[TSWEB_POST_MAX];
  size_t len;
  bool too_big;
} tsweb_post;

/* Appends a piece of the body (past the bound: only marks it too big). */
void tsweb_post_append(tsweb_post *p, const char *data, size_t n);

/* Answers a whole POST /api/abort: sets *code, returns the JSON text
 * (malloc'd; NULL: no memory). Blocks the calling connection's thread for
 * the abort (TSWEB_ABORT_TIMEOUT_S and a margin) and, once the daemon
 * accepted, until the lab sees the request final (the server's lead time,
 * abort ramp and 1 s at most); holds no lock of the lab meanwhile. */
char *tsweb_api_abort(tsweb_lab *lab, tsweb_aborter *a, struct MHD_Connection *c,
                      const tsweb_post *p, unsigned *code);

#endif
