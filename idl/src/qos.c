/*
 * QoS of every topic, one function per side. Why each choice: see
 * server/README.md, "QoS". In short: nothing the daemon writes on the bench's
 * path may block on a reader that stops reading, so every shared writer is
 * KEEP_LAST (Cyclone never throttles a KEEP_LAST writer: measured, a
 * SIGSTOPped reader left the write times of a 1 kHz KEEP_LAST writer at
 * < 5 ms, while a KEEP_ALL writer blocked for max_blocking_time on every
 * write until the reader's lease ran out). Flow control for predictions
 * comes from per-client KEEP_ALL writers in the client's own partition.
 */
#include <stdio.h>

#include "trishake/wire.h"

static dds_qos_t *reliable(int32_t depth, dds_durability_kind_t durability) {
  dds_qos_t *q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  if (depth > 0)
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  else
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  dds_qset_durability(q, durability);
  if (durability == DDS_DURABILITY_TRANSIENT_LOCAL)
    /* Late joiners get the last sample of every instance: the latest status
     * of each request, the description of each bench. */
    dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_LAST, 1, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return q;
}

static dds_qos_t *writer_qos(tsw_topic t, bool keep_all) {
  switch (t) {
  case TSW_REQUEST:
  case TSW_CONTROL:
    return reliable(0, DDS_DURABILITY_VOLATILE);
  case TSW_STATUS:
    /* Deep enough that a live reader sees every transition of a request
     * even when several follow each other within microseconds. */
    return reliable(TSW_STATUS_DEPTH, DDS_DURABILITY_TRANSIENT_LOCAL);
  case TSW_COMMAND:
  case TSW_FORCE: {
    dds_qos_t *q = reliable(keep_all ? 0 : TSW_RESULT_DEPTH, DDS_DURABILITY_VOLATILE);
    if (keep_all)
      /* A per-client writer: blocking is the flow control; bounded so the
       * sending thread can look at abort and shutdown in between. */
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(200));
    return q;
  }
  case TSW_BENCH_STATE: {
    dds_qos_t *q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    return q;
  }
  case TSW_SERVER_INFO:
    return reliable(1, DDS_DURABILITY_TRANSIENT_LOCAL);
  case TSW_CONTROL_REPLY:
    return reliable(4, DDS_DURABILITY_TRANSIENT_LOCAL);
  case TSW_FEEDBACK:
    /* KEEP_LAST like the run's command writer: a reader that stops reading
     * never blocks the table's executing thread. */
    return reliable(TSW_RESULT_DEPTH, DDS_DURABILITY_VOLATILE);
  case TSW_TABLE_STATE:
    return reliable(1, DDS_DURABILITY_TRANSIENT_LOCAL);
  case TSW_NTOPICS:
    break;
  }
  return dds_create_qos();
}

dds_qos_t *tsw_writer_qos(tsw_topic t, bool keep_all) {
  dds_qos_t *q = writer_qos(t, keep_all);
  /* A client's writers offer liveliness with a short lease, asserted for
   * its writers by tsw_liveliness_start: the daemon then knows within
   * about TSW_WRITER_LEASE_MS that a submitter died (SIGKILL, a lost host),
   * instead of at its participant's lease (10 s), and ramps its run down
   * (server/README.md, "Faults"). The daemon's readers request nothing
   * (AUTOMATIC, infinite), so a foreign writer without a lease still
   * matches. Of the daemon's own writers only BenchState offers one, for
   * its table (which stops a run by itself once the lease lapses, long
   * before the buffered blocks of a long --lead-time run out; table/
   * README.md). BenchState because it is keyed by bench and written at the
   * monitor rate from start to exit, so a table knows which writer is its
   * daemon's at rest too; not ServerInfo, whose instance clients take as
   * the daemon's presence (a lapse would hide a live daemon from them).
   * Clients still judge the daemon by its BenchState stream falling silent
   * (tsdc_server_gone), which no liveliness lapse of a busy peer can fake. */
  /* The table's writers likewise, with a shorter lease: the daemon ends a
   * run whose table died within 1 s (REASON_TABLE_LOST), whatever the block
   * size; a table's host runs little else. */
  /* MANUAL_BY_PARTICIPANT, asserted writer by writer (liveliness.c): a
   * lapse marks the writers not alive until the next assertion. An
   * AUTOMATIC lease that lapses removes the peer's whole participant until
   * its next discovery announcement (up to 30 s): a starved monitor then
   * lost its daemon. */
  if (t == TSW_REQUEST || t == TSW_CONTROL || t == TSW_BENCH_STATE)
    dds_qset_liveliness(q, DDS_LIVELINESS_MANUAL_BY_PARTICIPANT,
                        DDS_MSECS(TSW_WRITER_LEASE_MS));
  else if (t == TSW_FEEDBACK || t == TSW_TABLE_STATE)
    dds_qset_liveliness(q, DDS_LIVELINESS_MANUAL_BY_PARTICIPANT, DDS_MSECS(TSW_TABLE_LEASE_MS));
  return q;
}

dds_qos_t *tsw_reader_qos(tsw_topic t) {
  switch (t) {
  case TSW_REQUEST:
  case TSW_CONTROL:
    return reliable(0, DDS_DURABILITY_VOLATILE);
  case TSW_COMMAND:
  case TSW_FORCE: {
    /* At most TSW_READER_BLOCKS untaken blocks: a reliable sample beyond
     * that waits in the writer (Cyclone stores it once the application
     * has taken one, and acknowledges it only then), so a predict client's
     * own KEEP_ALL writer blocks and the prediction goes as fast as the
     * client takes it, not as fast as its DDS stack can buffer it. */
    dds_qos_t *q = reliable(0, DDS_DURABILITY_VOLATILE);
    dds_qset_resource_limits(q, TSW_READER_BLOCKS, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
    return q;
  }
  case TSW_FEEDBACK:
    return reliable(0, DDS_DURABILITY_VOLATILE);
  case TSW_STATUS:
  case TSW_SERVER_INFO:
  case TSW_CONTROL_REPLY:
  case TSW_TABLE_STATE:
    return reliable(0, DDS_DURABILITY_TRANSIENT_LOCAL);
  case TSW_BENCH_STATE: {
    dds_qos_t *q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    return q;
  }
  case TSW_NTOPICS:
    break;
  }
  return dds_create_qos();
}

dds_qos_t *tsw_subscriber_qos(const char *reply_partition) {
  dds_qos_t *q = dds_create_qos();
  if (reply_partition && reply_partition[0]) {
    const char *parts[2] = {"", reply_partition};
    dds_qset_partition(q, 2, parts);
  }
  return q;
}

dds_qos_t *tsw_bench_partition_qos(const char *bench_id) {
  char part[256];
  snprintf(part, sizeof part, "%s%s", TSW_BENCH_PARTITION_PREFIX, bench_id);
  return tsw_publisher_qos(part);
}

dds_qos_t *tsw_publisher_qos(const char *partition) {
  dds_qos_t *q = dds_create_qos();
  if (partition && partition[0])
    dds_qset_partition1(q, partition);
  return q;
}
