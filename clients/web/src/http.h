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
 * aborter is NULL: read-only), to requests whose Host is an IP address,
 * localhost or one of allow_hosts (kept, not copied: host.h); others get
 * 403. NULL with err on failure. */
tsweb_http *tsweb_http_start(const char *host, uint16_t port, const char *assets_dir,
                             const char *const *allow_hosts, size_t n_allow_hosts,
                             tsweb_lab *lab, tsweb_aborter *aborter, char *err,
                             size_t err_size);
/* The port it listens on. */
uint16_t tsweb_http_port(const tsweb_http *h);
/* Stops it: the streams end (close the lab first; each gets up to 1 s to
 * send its last chunk), its connections are closed and their threads
 * joined (stop the aborter after). */
void tsweb_http_stop(tsweb_http *h);

/* Limits: connections at once, idle seconds before one is closed, memory
 * per connection (a longer request line or header is refused by the
 * library with 414 or 431), a stream's keep-alive and tick period. */
enum { TSWEB_CONNECTIONS_MAX = 512, TSWEB_IDLE_S = 30, TSWEB_CONN_MEMORY = 32 * 1024 };
#define TSWEB_TICK_S 0.5

#endif
