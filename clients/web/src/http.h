/*
 * trishake-web's HTTP side (prefix tsweb_http), on libmicrohttpd: the page
 * and its assets, the JSON endpoints and the event stream, all read from
 * the lab. Read-only but for POST /api/abort, which an aborter (given
 * with --allow-abort) does on its own thread.
 */
#ifndef TRISHAKE_WEB_HTTP_H
#define TRISHAKE_WEB_HTTP_H

#include <stddef.h>
#include <stdint.h>

#include "abort.h"
#include "lab.h"

typedef struct tsweb_http tsweb_http;

/* Serves on host:port (port 0: one the kernel picks) the files of
 * assets_dir (index.html, app.js, style.css, uPlot.iife.min.js,
 * uPlot.min.css), the lab, /api/config and POST /api/abort (403 when
 * aborter is NULL: read-only). NULL with err on failure. */
tsweb_http *tsweb_http_start(const char *host, uint16_t port, const char *assets_dir,
                             tsweb_lab *lab, tsweb_aborter *aborter, char *err,
                             size_t err_size);
/* The port it listens on. */
uint16_t tsweb_http_port(const tsweb_http *h);
/* Stops it: its connections are closed and their threads joined (close
 * the lab first, so that the streams end; stop the aborter after). */
void tsweb_http_stop(tsweb_http *h);

/* Limits: connections at once, idle seconds before one is closed, memory
 * per connection (a longer request line or header is refused by the
 * library with 414 or 431), a stream's keep-alive and tick period. */
enum { TSWEB_CONNECTIONS_MAX = 512, TSWEB_IDLE_S = 30, TSWEB_CONN_MEMORY = 32 * 1024 };
#define TSWEB_TICK_S 0.5

#endif
