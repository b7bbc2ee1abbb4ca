/* POST /api/abort (api_abort.h). */
#include "api_abort.h"

#include <jansson.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#include "trishake/ddsjson.h"

void tsweb_post_append(tsweb_post *p, const char *data, size_t n) {
  if (p->too_big || n > sizeof p->buf - p->len) {
    p->too_big = true;
    return;
  }
  memcpy(p->buf + p->len, data, n);
  p->len += n;
}

static char *dump(json_t *o) {
  char *s = o ? json_dumps(o, JSON_INDENT(2)) : NULL;
  json_decref(o);
  return s;
}

static char *error(unsigned *code, unsigned http, const char *why) {
  *code = http;
  return dump(json_pack("{s:s}", "error", why));
}

/* Content-Type application/json (parameters allowed): a page of another
 * site cannot send it without a CORS preflight, which is never granted. */
static bool is_json_type(const char *type) {
  static const char want[] = "application/json";
  if (!type || strncasecmp(type, want, sizeof want - 1) != 0) return false;
  const char next = type[sizeof want - 1];
  return next == '\0' || next == ';' || next == ' ';
}

/* An Origin, when the browser sent one, is the page's own: http://HOST. */
static bool same_origin(struct MHD_Connection *c) {
  const char *origin = MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_ORIGIN);
  if (!origin) return true;
  const char *host = MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_HOST);
  static const char scheme[] = "http://";
  return host && strncasecmp(origin, scheme, sizeof scheme - 1) == 0 &&
         strcasecmp(origin + sizeof scheme - 1, host) == 0;
}

/* A string field of o, 1 to TSDC_ID_MAX - 1 bytes; NULL otherwise. */
static const char *id_field(json_t *o, const char *key) {
  const char *s = json_string_value(json_object_get(o, key));
  return s && s[0] && strlen(s) < TSDC_ID_MAX ? s : NULL;
}

/* Once the daemon accepted: the request's state as the lab sees it, waited
 * for until final or until the run's stop time (lead and ramp) and a margin
 * for the final status to arrive have passed. */
static trishake_RequestState settle(tsweb_lab *lab, const char *bench, const char *id,
                                    trishake_RequestState st, double stop_s) {
  const double until = tsweb_now_s() + stop_s + 1.0;
  double r;
  while (!tsdc_state_final(st) && tsweb_now_s() < until) {
    nanosleep(&(struct timespec){.tv_nsec = 50 * 1000 * 1000}, NULL);
    (void)tsweb_lab_request_state(lab, bench, id, &st, &r);
  }
  return st;
}

static const unsigned http_of[] = {
    [TSWEB_ABORT_ACCEPTED] = MHD_HTTP_OK,
    [TSWEB_ABORT_REFUSED] = MHD_HTTP_CONFLICT,
    [TSWEB_ABORT_TIMEOUT] = MHD_HTTP_GATEWAY_TIMEOUT,
    [TSWEB_ABORT_DENIED] = MHD_HTTP_FORBIDDEN,
    [TSWEB_ABORT_BUSY] = MHD_HTTP_SERVICE_UNAVAILABLE,
    [TSWEB_ABORT_ERROR] = MHD_HTTP_INTERNAL_SERVER_ERROR,
};

char *tsweb_api_abort(tsweb_lab *lab, tsweb_aborter *a, struct MHD_Connection *c,
                      const tsweb_post *p, unsigned *code) {
  if (!is_json_type(MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_TYPE)))
    return error(code, MHD_HTTP_FORBIDDEN, "Content-Type: application/json is needed");
  if (!same_origin(c))
    return error(code, MHD_HTTP_FORBIDDEN, "Origin is not this gateway's page");
  if (p->too_big) return error(code, MHD_HTTP_CONTENT_TOO_LARGE, TSWEB_POST_TOO_BIG);
  json_error_t jerr;
  json_t *o = json_loadb(p->buf, p->len, JSON_REJECT_DUPLICATES, &jerr);
  if (!o) {
    char why[300];
    snprintf(why, sizeof why, "malformed JSON: %s (line %d, column %d)", jerr.text, jerr.line,
             jerr.column);
    return error(code, MHD_HTTP_BAD_REQUEST, why);
  }
  const char *b = id_field(o, "bench"), *i = id_field(o, "request_id");
  char bench[TSDC_ID_MAX], id[TSDC_ID_MAX]; /* o's strings go with o */
  snprintf(bench, sizeof bench, "%s", b ? b : "");
  snprintf(id, sizeof id, "%s", i ? i : "");
  const bool ok = json_is_object(o) && b && i;
  json_decref(o);
  if (!ok)
    return error(code, MHD_HTTP_BAD_REQUEST,
                 "{\"bench\": ID, \"request_id\": ID} is needed (strings of 1 to 127 bytes)");
  char why[400];
  trishake_RequestState st = trishake_REQ_QUEUED;
  double stop_s = 0;
  const int known = tsweb_lab_request_state(lab, bench, id, &st, &stop_s);
  if (known <= 0) {
    snprintf(why, sizeof why, known < 0 ? "no such bench: %s" : "no request %s seen on %s",
             known < 0 ? bench : id, bench);
    return error(code, MHD_HTTP_NOT_FOUND, why);
  }
  tsweb_abort_answer ans;
  const tsweb_abort_outcome oc = tsweb_aborter_abort(a, bench, id, TSWEB_ABORT_TIMEOUT_S, &ans);
  *code = http_of[oc];
  json_t *r = json_pack("{s:s, s:s, s:b}", "bench", bench, "request_id", id, "accepted",
                        oc == TSWEB_ABORT_ACCEPTED);
  if (!r) return NULL;
  if (oc == TSWEB_ABORT_ACCEPTED || oc == TSWEB_ABORT_REFUSED) {
    if (oc == TSWEB_ABORT_ACCEPTED) st = settle(lab, bench, id, st, stop_s);
    else (void)tsweb_lab_request_state(lab, bench, id, &st, &stop_s);
    json_object_set_new(r, "message", json_string(ans.res.message));
    json_object_set_new(r, "n_affected", json_integer(ans.res.n_affected));
    json_object_set_new(r, "state", json_string(tsdc_state_word(st)));
    json_object_set_new(r, "final", json_boolean(tsdc_state_final(st)));
    if (oc == TSWEB_ABORT_REFUSED) json_object_set_new(r, "error", json_string(ans.res.message));
  } else {
    json_object_set_new(r, "error", json_string(ans.err));
  }
  return dump(r);
}
