#include "routes.h"

#include <stdlib.h>
#include <string.h>

const char *tsd_reply_partition_problem(const char *p) {
  size_t n = strlen(TSW_REPLY_PARTITION_PREFIX);
  if (!p[0])
    return NULL;
  if (strlen(p) >= TSD_ID_MAX)
    return "longer than 127 bytes";
  if (strncmp(p, TSW_REPLY_PARTITION_PREFIX, n) != 0 || !p[n])
    return "must be \"" TSW_REPLY_PARTITION_PREFIX "<name>\"";
  if (strpbrk(p, "*?[]\\"))
    return "must not contain partition wildcards";
  return NULL;
}

static dds_return_t route_create(tsd_server *srv, const char *partition, tsd_route **out) {
  tsd_route *rt = calloc(1, sizeof *rt);
  if (!rt)
    return DDS_RETCODE_OUT_OF_RESOURCES;
  snprintf(rt->partition, sizeof rt->partition, "%s", partition);
  dds_qos_t *pq = tsw_publisher_qos(partition);
  rt->pub = dds_create_publisher(srv->pp, pq, NULL);
  dds_delete_qos(pq);
  dds_return_t rc = rt->pub;
  if (rc >= 0) {
    dds_qos_t *wq = tsw_writer_qos(TSW_COMMAND, true);
    rt->wr_cmd = rc = dds_create_writer(rt->pub, srv->topics[TSW_COMMAND], wq, NULL);
    if (rc >= 0)
      rt->wr_force = rc = dds_create_writer(rt->pub, srv->topics[TSW_FORCE], wq, NULL);
    dds_delete_qos(wq);
  }
  if (rc < 0) {
    if (rt->pub > 0)
      dds_delete(rt->pub);
    free(rt);
    return rc;
  }
  *out = rt;
  return DDS_RETCODE_OK;
}

static tsd_route *route_find(tsd_server *srv, const char *partition, int *n) {
  *n = 0;
  for (tsd_route *rt = srv->routes; rt; rt = rt->next, (*n)++)
    if (strcmp(rt->partition, partition) == 0)
      return rt;
  return NULL;
}

/* Takes rt for a request (routes_lock held). */
static void route_use(tsd_route *rt, tsd_sink *sink) {
  rt->users++;
  sink->wr_cmd = rt->wr_cmd;
  sink->wr_force = rt->wr_force;
  sink->route = rt;
}

dds_return_t tsd_sink_acquire(tsd_server *srv, const tsd_request *r, bool per_client,
                              tsd_sink *sink) {
  sink->wr_cmd = srv->wr_cmd;
  sink->wr_force = srv->wr_force;
  sink->route = NULL;
  if (!per_client || !r->reply_partition[0])
    return DDS_RETCODE_OK;
  int n;
  pthread_mutex_lock(&srv->routes_lock);
  tsd_route *rt = route_find(srv, r->reply_partition, &n);
  if (rt)
    route_use(rt, sink);
  pthread_mutex_unlock(&srv->routes_lock);
  if (rt)
    return DDS_RETCODE_OK;
  /* Made outside the lock (creating writers waits on Cyclone): another
   * worker may make the same route meanwhile; the second one is dropped. */
  tsd_route *made = NULL;
  dds_return_t rc = n >= TSD_ROUTES_MAX ? DDS_RETCODE_OUT_OF_RESOURCES
                                        : route_create(srv, r->reply_partition, &made);
  if (made) {
    pthread_mutex_lock(&srv->routes_lock);
    if ((rt = route_find(srv, r->reply_partition, &n)) == NULL) {
      rt = made;
      rt->next = srv->routes;
      srv->routes = rt;
      made = NULL;
    }
    route_use(rt, sink);
    pthread_mutex_unlock(&srv->routes_lock);
    if (made) {
      (void)dds_delete(made->pub);
      free(made);
    } else {
      tsd_logf(&srv->log, TSD_DEBUG, "new reply route %s", rt->partition);
    }
  }
  if (rc < 0)
    tsd_logf(&srv->log, TSD_WARN, "%s: no writers for reply partition %s (%s); using shared ones",
             r->request_id, r->reply_partition, dds_strretcode(rc));
  return rc;
}

void tsd_sink_release(tsd_server *srv, tsd_sink *sink) {
  if (!sink->route)
    return;
  pthread_mutex_lock(&srv->routes_lock);
  if (--sink->route->users == 0)
    sink->route->idle_since = tsd_now_s();
  pthread_mutex_unlock(&srv->routes_lock);
  sink->route = NULL;
}

static bool match_counts(const tsd_sink *sink, uint32_t total[2], uint32_t current[2]) {
  dds_entity_t w[2] = {sink->wr_cmd, sink->wr_force};
  for (int i = 0; i < 2; i++) {
    dds_publication_matched_status_t st;
    if (dds_get_publication_matched_status(w[i], &st) < 0)
      return false;
    total[i] = st.total_count;
    current[i] = st.current_count;
  }
  return true;
}

bool tsd_sink_reaches(tsd_server *srv, const tsd_sink *sink, dds_instance_handle_t requester) {
  tsd_route *rt = sink->route;
  uint32_t total[2], current[2];
  bool counted = rt && match_counts(sink, total, current);
  if (counted) {
    pthread_mutex_lock(&srv->routes_lock);
    bool same = rt->reached == requester && memcmp(total, rt->reached_total, sizeof total) == 0 &&
                memcmp(current, rt->reached_current, sizeof current) == 0;
    pthread_mutex_unlock(&srv->routes_lock);
    if (same)
      return true;
  }
  if (tsw_writer_reaches_publisher(sink->wr_cmd, srv->rd_request, requester) != 1 ||
      tsw_writer_reaches_publisher(sink->wr_force, srv->rd_request, requester) != 1)
    return false;
  /* Counts taken before the walk: a match that came in between only
   * makes the next check walk again. */
  if (counted) {
    pthread_mutex_lock(&srv->routes_lock);
    rt->reached = requester;
    memcpy(rt->reached_total, total, sizeof total);
    memcpy(rt->reached_current, current, sizeof current);
    pthread_mutex_unlock(&srv->routes_lock);
  }
  return true;
}

void tsd_routes_gc(tsd_server *srv) {
  const double idle_s = 5.0;
  double now = tsd_now_s();
  tsd_route *closed = NULL;
  pthread_mutex_lock(&srv->routes_lock);
  for (tsd_route **pp = &srv->routes; *pp;) {
    tsd_route *rt = *pp;
    dds_publication_matched_status_t st = {0};
    bool gone = dds_get_publication_matched_status(rt->wr_cmd, &st) >= 0 && st.current_count == 0;
    if (rt->users == 0 && gone && now - rt->idle_since > idle_s) {
      *pp = rt->next;
      rt->next = closed;
      closed = rt;
    } else {
      pp = &rt->next;
    }
  }
  pthread_mutex_unlock(&srv->routes_lock);
  /* Deleted outside the lock: a delete may wait for its writers to linger. */
  while (closed) {
    tsd_route *rt = closed;
    closed = rt->next;
    tsd_logf(&srv->log, TSD_DEBUG, "reply route %s closed", rt->partition);
    dds_return_t rc = dds_delete(rt->pub);
    if (rc < 0)
      tsd_logf(&srv->log, TSD_WARN, "closing reply route %s: %s", rt->partition,
               dds_strretcode(rc));
    free(rt);
  }
}

void tsd_routes_free(tsd_server *srv) {
  while (srv->routes) {
    tsd_route *rt = srv->routes;
    srv->routes = rt->next;
    free(rt);
  }
}

void tsd_routes_wait_acks(tsd_server *srv, double deadline_s) {
  /* The writers copied out: a wait for acks must not hold the lock. */
  dds_entity_t w[2 * TSD_ROUTES_MAX];
  size_t n = 0;
  pthread_mutex_lock(&srv->routes_lock);
  for (tsd_route *rt = srv->routes; rt && n + 2 <= sizeof w / sizeof w[0]; rt = rt->next) {
    w[n++] = rt->wr_cmd;
    w[n++] = rt->wr_force;
  }
  pthread_mutex_unlock(&srv->routes_lock);
  for (size_t i = 0; i < n; i++) {
    const double left = deadline_s - tsd_now_s();
    if (left <= 0)
      break;
    /* A timeout means a stalled reader: nothing more to do for it. */
    (void)dds_wait_for_acks(w[i], (dds_duration_t)(left * 1e9));
  }
}
