/* The routes of trishake-web (http.h). A thread per connection: a stream
 * waits for the lab's next event in its own thread, and a slow or
 * half-open client holds only its own. */
#include "http.h"

#include "api_abort.h"
#include "host.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <jansson.h>
#include <microhttpd.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <netdb.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

struct tsweb_http {
  struct MHD_Daemon *d;
  tsweb_lab *lab;
  tsweb_aborter *aborter; /* NULL: read-only */
  int assets_fd; /* the assets directory, opened once */
  uint16_t port;
  const char *const *allow_hosts; /* --allow-host, the caller's */
  size_t n_allow_hosts;
  atomic_int streams; /* open, not yet ended: stopping lets them end */
};

/* The files the page needs, and nothing else of the directory. */
static const struct asset {
  const char *path, *file, *type;
} assets[] = {
    {"/", "index.html", "text/html; charset=utf-8"},
    {"/index.html", "index.html", "text/html; charset=utf-8"},
    {"/app.js", "app.js", "text/javascript; charset=utf-8"},
    {"/style.css", "style.css", "text/css; charset=utf-8"},
    {"/uPlot.iife.min.js", "uPlot.iife.min.js", "text/javascript; charset=utf-8"},
    {"/uPlot.min.css", "uPlot.min.css", "text/css; charset=utf-8"},
};

static enum MHD_Result send_text(struct MHD_Connection *c, unsigned code, const char *type,
                                 char *text /* malloc'd, ours */) {
  if (!text) return MHD_NO; /* no memory: the library closes the connection */
  struct MHD_Response *r =
      MHD_create_response_from_buffer(strlen(text), text, MHD_RESPMEM_MUST_FREE);
  if (!r) {
    free(text);
    return MHD_NO;
  }
  MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE, type);
  MHD_add_response_header(r, MHD_HTTP_HEADER_CACHE_CONTROL, "no-store");
  const enum MHD_Result rc = MHD_queue_response(c, code, r);
  MHD_destroy_response(r);
  return rc;
}

/* {"error": why} with code. */
static enum MHD_Result send_error(struct MHD_Connection *c, unsigned code, const char *why) {
  json_t *o = json_pack("{s:s}", "error", why);
  char *text = o ? json_dumps(o, 0) : NULL;
  json_decref(o);
  return send_text(c, code, "application/json", text);
}

static enum MHD_Result send_asset(tsweb_http *h, struct MHD_Connection *c, const struct asset *a) {
  const int fd = openat(h->assets_fd, a->file, O_RDONLY | O_CLOEXEC);
  struct stat st;
  if (fd < 0 || fstat(fd, &st) != 0) {
    if (fd >= 0) close(fd);
    return send_error(c, MHD_HTTP_INTERNAL_SERVER_ERROR, "the page's files are missing");
  }
  struct MHD_Response *r = MHD_create_response_from_fd((uint64_t)st.st_size, fd);
  if (!r) {
    close(fd);
    return MHD_NO;
  }
  MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE, a->type);
  const enum MHD_Result rc = MHD_queue_response(c, MHD_HTTP_OK, r);
  MHD_destroy_response(r);
  return rc;
}

/* One stream reader: the event being sent and where it stands. */
typedef struct stream {
  tsweb_http *h;
  tsweb_lab *lab;
  uint64_t next;
  char *text;
  size_t len, off;
  double tick_at_s;
} stream;

static void stream_free(void *cls) {
  stream *s = cls;
  if (s->h) atomic_fetch_sub(&s->h->streams, 1);
  free(s->text);
  free(s);
}

/* Fills buf with the stream's next bytes; blocks (this connection's own
 * thread) until an event or a tick is due. */
static ssize_t stream_read(void *cls, uint64_t pos, char *buf, size_t max) {
  (void)pos;
  stream *s = cls;
  while (s->off == s->len) {
    free(s->text);
    s->text = NULL;
    s->len = s->off = 0;
    const double now = tsweb_now_s();
    if (now >= s->tick_at_s) {
      s->tick_at_s = now + TSWEB_TICK_S;
      s->text = tsweb_lab_tick(s->lab);
    } else {
      const int rc = tsweb_lab_next_event(s->lab, &s->next, s->tick_at_s - now, &s->text);
      if (rc < 0) return MHD_CONTENT_READER_END_OF_STREAM;
    }
    if (s->text) s->len = strlen(s->text);
  }
  const size_t n = s->len - s->off < max ? s->len - s->off : max;
  memcpy(buf, s->text + s->off, n);
  s->off += n;
  return (ssize_t)n;
}

static enum MHD_Result send_stream(tsweb_http *h, struct MHD_Connection *c) {
  stream *s = calloc(1, sizeof *s);
  if (!s) return MHD_NO;
  s->lab = h->lab;
  /* The page gets the whole picture at once, then the events. */
  s->text = strdup("retry: 1000\n\n");
  s->len = s->text ? strlen(s->text) : 0;
  struct MHD_Response *r =
      MHD_create_response_from_callback(MHD_SIZE_UNKNOWN, 16 * 1024, stream_read, s, stream_free);
  if (!r) {
    stream_free(s);
    return MHD_NO;
  }
  s->h = h; /* counted from here: the response owns s and frees it */
  atomic_fetch_add(&h->streams, 1);
  MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE, "text/event-stream");
  MHD_add_response_header(r, MHD_HTTP_HEADER_CACHE_CONTROL, "no-store");
  const enum MHD_Result rc = MHD_queue_response(c, MHD_HTTP_OK, r);
  MHD_destroy_response(r);
  return rc;
}

/* /api/config: what the page may offer. */
static enum MHD_Result send_config(tsweb_http *h, struct MHD_Connection *c) {
  json_t *o = json_pack("{s:b}", "abort_enabled", h->aborter != NULL);
  char *text = o ? json_dumps(o, 0) : NULL;
  json_decref(o);
  return send_text(c, MHD_HTTP_OK, "application/json", text);
}

static bool is_abort(const char *method, const char *url) {
  return strcmp(method, MHD_HTTP_METHOD_POST) == 0 && strcmp(url, "/api/abort") == 0;
}

/* A Content-Length over the bound: answered before the body is read (one
 * without it, chunked, is cut at the bound as it comes). */
static bool too_long(struct MHD_Connection *c) {
  const char *n = MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_LENGTH);
  return n && strtoull(n, NULL, 10) > TSWEB_POST_MAX;
}

static enum MHD_Result answer(void *cls, struct MHD_Connection *c, const char *url,
                              const char *method, const char *version, const char *upload,
                              size_t *upload_size, void **req_cls) {
  (void)version;
  tsweb_http *h = cls;
  /* The first call is for the headers alone: a body, if any, follows. An
   * abort's body is kept (bounded), any other read and ignored. */
  if (*req_cls == NULL) {
    const char *host = MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_HOST);
    switch (tsweb_host_check(host, h->allow_hosts, h->n_allow_hosts)) {
    case TSWEB_HOST_OK:
      break;
    case TSWEB_HOST_UNKNOWN:
      return send_error(c, MHD_HTTP_FORBIDDEN,
                        "this gateway answers under an IP address, localhost or a name of "
                        "--allow-host only (a page under another name may be a DNS rebinding "
                        "attack)");
    case TSWEB_HOST_MALFORMED:
      return send_error(c, MHD_HTTP_BAD_REQUEST, "a Host header that names no host");
    }
    if (h->aborter && is_abort(method, url) && too_long(c))
      return send_error(c, MHD_HTTP_CONTENT_TOO_LARGE, TSWEB_POST_TOO_BIG);
    tsweb_post *p = h->aborter && is_abort(method, url) ? calloc(1, sizeof *p) : NULL;
    if (h->aborter && is_abort(method, url) && !p) return MHD_NO;
    *req_cls = p ? (void *)p : (void *)h;
    return MHD_YES;
  }
  if (*upload_size) {
    if (*req_cls != h) tsweb_post_append(*req_cls, upload, *upload_size);
    *upload_size = 0; /* otherwise: the answer says why it was ignored */
    return MHD_YES;
  }
  if (*req_cls != h) {
    unsigned code = MHD_HTTP_INTERNAL_SERVER_ERROR;
    char *text = tsweb_api_abort(h->lab, h->aborter, c, *req_cls, &code);
    return send_text(c, code, "application/json", text);
  }
  if (is_abort(method, url))
    return send_error(c, MHD_HTTP_FORBIDDEN,
                      "this gateway was started read-only: --allow-abort enables aborting");
  if (strcmp(method, MHD_HTTP_METHOD_GET) != 0 && strcmp(method, MHD_HTTP_METHOD_HEAD) != 0)
    return send_error(c, MHD_HTTP_METHOD_NOT_ALLOWED,
                      "only GET and HEAD (and POST /api/abort)");
  for (size_t i = 0; i < sizeof assets / sizeof assets[0]; i++)
    if (strcmp(url, assets[i].path) == 0) return send_asset(h, c, &assets[i]);
  if (strcmp(url, "/api/benches") == 0)
    return send_text(c, MHD_HTTP_OK, "application/json", tsweb_lab_benches_json(h->lab));
  if (strcmp(url, "/api/requests") == 0) {
    const char *id = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "bench");
    if (!id || !id[0]) return send_error(c, MHD_HTTP_BAD_REQUEST, "bench=ID is needed");
    bool known;
    char *text = tsweb_lab_requests_json(h->lab, id, &known);
    if (!known) return send_error(c, MHD_HTTP_NOT_FOUND, "no such bench");
    return send_text(c, MHD_HTTP_OK, "application/json", text);
  }
  if (strcmp(url, "/api/stream") == 0) return send_stream(h, c);
  if (strcmp(url, "/api/config") == 0) return send_config(h, c);
  if (strcmp(url, "/api/abort") == 0)
    return send_error(c, MHD_HTTP_METHOD_NOT_ALLOWED, "POST /api/abort with a JSON body");
  return send_error(c, MHD_HTTP_NOT_FOUND, "no such page");
}

/* A connection's request has ended: an abort's body goes with it. */
static void completed(void *cls, struct MHD_Connection *c, void **req_cls,
                      enum MHD_RequestTerminationCode why) {
  (void)c;
  (void)why;
  if (*req_cls && *req_cls != cls) free(*req_cls);
  *req_cls = NULL;
}

/* The library's unescaping, but a path or value with an escaped NUL ("%00")
 * becomes empty: cut at the NUL, "/index.html%00.js" would be the page. */
static size_t unescape(void *cls, struct MHD_Connection *c, char *s) {
  (void)cls;
  (void)c;
  const size_t n = MHD_http_unescape(s);
  if (strlen(s) != n) {
    s[0] = '\0';
    return 0;
  }
  return n;
}

/* The library's own messages (a refused connection, a malformed request). */
static void log_mhd(void *cls, const char *fmt, va_list ap) {
  (void)cls;
  fputs("trishake-web: http: ", stderr);
  vfprintf(stderr, fmt, ap);
}

tsweb_http *tsweb_http_start(const char *host, uint16_t port, const char *assets_dir,
                             const char *const *allow_hosts, size_t n_allow_hosts,
                             tsweb_lab *lab, tsweb_aborter *aborter, char *err,
                             size_t err_size) {
  struct addrinfo hints = {.ai_family = AF_UNSPEC, .ai_socktype = SOCK_STREAM,
                           .ai_flags = AI_NUMERICHOST | AI_NUMERICSERV};
  struct addrinfo *ai = NULL;
  char service[8];
  snprintf(service, sizeof service, "%u", (unsigned)port);
  const int gai = getaddrinfo(host, service, &hints, &ai);
  if (gai != 0) {
    snprintf(err, err_size, "--listen: %s: %s (a numeric IPv4 or IPv6 address)", host,
             gai_strerror(gai));
    return NULL;
  }
  tsweb_http *h = calloc(1, sizeof *h);
  if (!h) {
    freeaddrinfo(ai);
    snprintf(err, err_size, "out of memory");
    return NULL;
  }
  h->lab = lab;
  h->aborter = aborter;
  h->allow_hosts = allow_hosts;
  h->n_allow_hosts = n_allow_hosts;
  h->assets_fd = open(assets_dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (h->assets_fd < 0) {
    snprintf(err, err_size, "the page's files: %s: %s", assets_dir, strerror(errno));
    freeaddrinfo(ai);
    free(h);
    return NULL;
  }
  unsigned flags = MHD_USE_THREAD_PER_CONNECTION | MHD_USE_INTERNAL_POLLING_THREAD |
                   MHD_USE_POLL | MHD_USE_ERROR_LOG;
  if (ai->ai_family == AF_INET6) flags |= MHD_USE_IPv6;
  h->d = MHD_start_daemon(
      flags, 0, NULL, NULL, answer, h, MHD_OPTION_EXTERNAL_LOGGER, log_mhd, NULL,
      MHD_OPTION_NOTIFY_COMPLETED, completed, h,
      MHD_OPTION_UNESCAPE_CALLBACK, unescape, NULL, MHD_OPTION_SOCK_ADDR, ai->ai_addr,
      MHD_OPTION_CONNECTION_LIMIT, (unsigned)TSWEB_CONNECTIONS_MAX,
      MHD_OPTION_CONNECTION_TIMEOUT, (unsigned)TSWEB_IDLE_S, MHD_OPTION_CONNECTION_MEMORY_LIMIT,
      (size_t)TSWEB_CONN_MEMORY, MHD_OPTION_THREAD_STACK_SIZE, (size_t)256 * 1024,
      MHD_OPTION_END);
  freeaddrinfo(ai);
  if (!h->d) {
    snprintf(err, err_size, "cannot listen on %s:%u (%s)", host, (unsigned)port,
             errno ? strerror(errno) : "libmicrohttpd refused");
    close(h->assets_fd);
    free(h);
    return NULL;
  }
  const union MHD_DaemonInfo *info = MHD_get_daemon_info(h->d, MHD_DAEMON_INFO_BIND_PORT);
  h->port = info ? info->port : port;
  return h;
}

uint16_t tsweb_http_port(const tsweb_http *h) { return h->port; }

void tsweb_http_stop(tsweb_http *h) {
  if (!h) return;
  /* The lab is closed: each stream's thread sends its body's last chunk
   * and ends. Stopping the library at once would cut them short of it. */
  for (int i = 0; i < 100 && atomic_load(&h->streams) > 0; i++) {
    const struct timespec step = {0, 10 * 1000 * 1000};
    nanosleep(&step, NULL);
  }
  MHD_stop_daemon(h->d);
  close(h->assets_fd);
  free(h);
}
