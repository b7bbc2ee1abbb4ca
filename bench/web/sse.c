/* Clients of trishake-web's event stream (sse.h). One thread drives every
 * client's transfer (a libcurl multi handle), so that the clients' side
 * costs the machine one thread, not N: the write callback splits a stream
 * into events (lines, an empty line ends one) and times the states. */
#include "sse.h"

#include <curl/curl.h>
#include <jansson.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* A line longer than this is no event of the gateway's: the client stops. */
enum { LINE_MAX_BYTES = 1 << 20 };

typedef struct client {
  struct tsb_sse_pool *pool;
  CURL *curl;
  bool added, done; /* to the multi handle; its transfer ended */
  tsb_sse_stats st;
  char *line; /* the line being read */
  size_t line_len, line_cap;
  char event[32];
  char *data; /* the event's data (its last data line: the gateway sends one) */
  bool too_long;
  pthread_mutex_t lock; /* guards delays */
  double *delays;
  size_t n_delays, cap_delays;
} client;

struct tsb_sse_pool {
  char url[512];
  int n;
  client *c;
  CURLM *multi;
  pthread_t thread;
  bool started;
  atomic_bool stop, record;
  atomic_int ready, running;
};

double tsb_mono_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double tsb_wall_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void keep_delay(client *c, double ms) {
  pthread_mutex_lock(&c->lock);
  if (c->n_delays == c->cap_delays) {
    const size_t cap = c->cap_delays ? 2 * c->cap_delays : 1024;
    double *v = realloc(c->delays, cap * sizeof *v);
    if (v) {
      c->delays = v;
      c->cap_delays = cap;
    }
  }
  if (c->n_delays < c->cap_delays) c->delays[c->n_delays++] = ms;
  pthread_mutex_unlock(&c->lock);
}

/* The event just ended (an empty line). */
static void dispatch(client *c) {
  const double now = tsb_mono_s(), wall = tsb_wall_s();
  if (!c->event[0] && !c->data) return;
  c->st.events++;
  if (strcmp(c->event, "resync") == 0) c->st.resyncs++;
  if (strcmp(c->event, "state") == 0) {
    json_t *o = c->data ? json_loads(c->data, 0, NULL) : NULL;
    json_t *w = o ? json_object_get(o, "wall_ms") : NULL;
    if (!json_is_number(w)) {
      c->st.malformed = true;
    } else {
      if (c->st.states == 0) {
        c->st.first_state_s = now;
        atomic_fetch_add(&c->pool->ready, 1);
      } else if (now - c->st.last_state_s > c->st.max_gap_s) {
        c->st.max_gap_s = now - c->st.last_state_s;
      }
      c->st.last_state_s = now;
      c->st.states++;
      if (atomic_load(&c->pool->record)) keep_delay(c, 1e3 * wall - json_number_value(w));
    }
    json_decref(o);
  }
  c->event[0] = '\0';
  free(c->data);
  c->data = NULL;
}

/* One line of the stream, without its "\n" (and "\r"). */
static void on_line(client *c, char *line, size_t len) {
  if (len && line[len - 1] == '\r') line[--len] = '\0';
  if (len == 0) {
    dispatch(c);
  } else if (strncmp(line, "event:", 6) == 0) {
    const char *v = line + 6 + (line[6] == ' ');
    snprintf(c->event, sizeof c->event, "%s", v);
  } else if (strncmp(line, "data:", 5) == 0) {
    free(c->data);
    c->data = strdup(line + 5 + (line[5] == ' '));
  } /* "retry:", comments: nothing to time */
}

static size_t on_bytes(char *buf, size_t size, size_t nmemb, void *ctx) {
  client *c = ctx;
  const size_t n = size * nmemb;
  for (size_t i = 0; i < n; i++) {
    if (buf[i] == '\n') {
      if (c->line) c->line[c->line_len] = '\0';
      on_line(c, c->line ? c->line : (char[]){'\0'}, c->line_len);
      c->line_len = 0;
      continue;
    }
    if (c->line_len + 1 >= c->line_cap) {
      const size_t cap = c->line_cap ? 2 * c->line_cap : 4096;
      char *l = cap <= LINE_MAX_BYTES ? realloc(c->line, cap) : NULL;
      if (!l) {
        c->too_long = true;
        return 0;
      }
      c->line = l;
      c->line_cap = cap;
    }
    c->line[c->line_len++] = buf[i];
  }
  return n;
}

/* The end of client c's transfer. */
static void ended(client *c, CURLcode rc) {
  c->done = true;
  c->st.ended_s = tsb_mono_s();
  c->st.curl_result = (int)rc;
  curl_easy_getinfo(c->curl, CURLINFO_RESPONSE_CODE, &c->st.http_code);
  if (c->too_long) {
    snprintf(c->st.error, sizeof c->st.error, "a line over %d bytes", LINE_MAX_BYTES);
  } else if (rc != CURLE_OK && !c->st.error[0]) {
    snprintf(c->st.error, sizeof c->st.error, "%s", curl_easy_strerror(rc));
  }
  atomic_fetch_sub(&c->pool->running, 1);
}

/* Every transfer, until each has ended or the stop comes; those still
 * going then are marked stopped. */
static void *run(void *arg) {
  tsb_sse_pool *p = arg;
  int still = p->n;
  while (still > 0 && !atomic_load(&p->stop)) {
    if (curl_multi_perform(p->multi, &still) != CURLM_OK) break;
    CURLMsg *m;
    int left;
    while ((m = curl_multi_info_read(p->multi, &left)))
      if (m->msg == CURLMSG_DONE) {
        client *c = NULL;
        curl_easy_getinfo(m->easy_handle, CURLINFO_PRIVATE, (char **)&c);
        if (c && !c->done) ended(c, m->data.result);
      }
    if (still > 0 && curl_multi_poll(p->multi, NULL, 0, 100, NULL) != CURLM_OK) break;
  }
  for (int i = 0; i < p->n; i++)
    if (p->c[i].added && !p->c[i].done) {
      p->c[i].st.stopped = atomic_load(&p->stop);
      ended(&p->c[i], CURLE_ABORTED_BY_CALLBACK);
      if (p->c[i].st.stopped) p->c[i].st.error[0] = '\0';
    }
  return NULL;
}

static int client_init(tsb_sse_pool *p, client *c) {
  c->pool = p;
  if (pthread_mutex_init(&c->lock, NULL) != 0) return -1;
  if (!(c->curl = curl_easy_init())) return -1;
  int bad = 0;
  bad |= curl_easy_setopt(c->curl, CURLOPT_URL, p->url) != CURLE_OK;
  bad |= curl_easy_setopt(c->curl, CURLOPT_NOSIGNAL, 1L) != CURLE_OK;
  bad |= curl_easy_setopt(c->curl, CURLOPT_CONNECTTIMEOUT, 5L) != CURLE_OK;
  bad |= curl_easy_setopt(c->curl, CURLOPT_WRITEFUNCTION, on_bytes) != CURLE_OK;
  bad |= curl_easy_setopt(c->curl, CURLOPT_WRITEDATA, c) != CURLE_OK;
  bad |= curl_easy_setopt(c->curl, CURLOPT_PRIVATE, (void *)c) != CURLE_OK;
  bad |= curl_easy_setopt(c->curl, CURLOPT_ERRORBUFFER, c->st.error) != CURLE_OK;
  return bad ? -1 : 0;
}

tsb_sse_pool *tsb_sse_start(const char *url, int n, char *err, size_t err_size) {
  if (n < 1 || strlen(url) >= sizeof ((tsb_sse_pool *)0)->url) {
    snprintf(err, err_size, "stream clients: bad count %d or URL", n);
    return NULL;
  }
  if (curl_global_init(CURL_GLOBAL_DEFAULT) != CURLE_OK) {
    snprintf(err, err_size, "stream clients: libcurl did not initialise");
    return NULL;
  }
  tsb_sse_pool *p = calloc(1, sizeof *p);
  if (!p || !(p->c = calloc((size_t)n, sizeof *p->c))) {
    free(p);
    snprintf(err, err_size, "stream clients: out of memory");
    return NULL;
  }
  snprintf(p->url, sizeof p->url, "%s", url);
  p->n = n;
  atomic_init(&p->stop, false);
  atomic_init(&p->record, false);
  atomic_init(&p->ready, 0);
  atomic_init(&p->running, 0);
  p->multi = curl_multi_init();
  bool ok = p->multi != NULL;
  if (!ok) snprintf(err, err_size, "stream clients: no libcurl multi handle");
  for (int i = 0; ok && i < n; i++) {
    client *c = &p->c[i];
    if (client_init(p, c) != 0 || curl_multi_add_handle(p->multi, c->curl) != CURLM_OK) {
      snprintf(err, err_size, "stream clients: client %d: libcurl refused its options", i);
      ok = false;
      break;
    }
    c->added = true;
    atomic_fetch_add(&p->running, 1);
  }
  if (ok && pthread_create(&p->thread, NULL, run, p) != 0) {
    snprintf(err, err_size, "stream clients: no thread");
    ok = false;
  }
  p->started = ok;
  if (!ok) {
    tsb_sse_free(p);
    return NULL;
  }
  return p;
}

int tsb_sse_ready(tsb_sse_pool *p) { return atomic_load(&p->ready); }

void tsb_sse_record(tsb_sse_pool *p, bool on) { atomic_store(&p->record, on); }

int tsb_sse_take_delays(tsb_sse_pool *p, double **v, size_t *n) {
  int rc = 0;
  for (int i = 0; i < p->n; i++) {
    client *c = &p->c[i];
    pthread_mutex_lock(&c->lock);
    double *w = c->n_delays ? realloc(*v, (*n + c->n_delays) * sizeof *w) : *v;
    if (w) {
      memcpy(w + *n, c->delays, c->n_delays * sizeof *w);
      *v = w;
      *n += c->n_delays;
      c->n_delays = 0;
    } else {
      rc = -1;
    }
    pthread_mutex_unlock(&c->lock);
  }
  return rc;
}

int tsb_sse_wait(tsb_sse_pool *p, double timeout_s) {
  const double end = tsb_mono_s() + timeout_s;
  const struct timespec step = {0, 20 * 1000 * 1000};
  while (atomic_load(&p->running) > 0 && tsb_mono_s() < end) nanosleep(&step, NULL);
  return atomic_load(&p->running);
}

void tsb_sse_stop(tsb_sse_pool *p) {
  atomic_store(&p->stop, true);
  if (p->multi) curl_multi_wakeup(p->multi);
  if (p->started) pthread_join(p->thread, NULL);
  p->started = false;
}

const tsb_sse_stats *tsb_sse_stats_of(const tsb_sse_pool *p, int i) { return &p->c[i].st; }

void tsb_sse_free(tsb_sse_pool *p) {
  if (!p) return;
  for (int i = 0; i < p->n; i++) {
    client *c = &p->c[i];
    if (c->added) curl_multi_remove_handle(p->multi, c->curl);
    if (c->curl) curl_easy_cleanup(c->curl);
    if (c->pool) pthread_mutex_destroy(&c->lock);
    free(c->line);
    free(c->data);
    free(c->delays);
  }
  if (p->multi) curl_multi_cleanup(p->multi);
  free(p->c);
  free(p);
  curl_global_cleanup();
}
