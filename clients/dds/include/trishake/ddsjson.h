/*
 * What a client knows of a bench, as JSON (jansson), in SI units: one
 * builder per object, shared by `trishake status --json` and trishake-web,
 * so that both say the same of the same server. Each returns a new
 * reference (NULL: no memory).
 */
#ifndef TRISHAKE_DDSJSON_H
#define TRISHAKE_DDSJSON_H

#include <jansson.h>

#include "trishake/ddsclient.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A server's description: bench, host, pid, version, started_s,
 * block_size, lead_time_s, queue_max, default_ramp_s, abort_ramp_s,
 * max_rate_hz and limits {stroke_half_m, force_peak_N, speed_max_mps (null:
 * none)}. */
json_t *tsdc_server_json(const tsdc_server_info *i);

/* The robot a server serves: sides, link length, masses. */
json_t *tsdc_robot_json(const trishake_RobotDescription *r);

/* A table's state: mode, plant, host, pid, version, request_id, counters,
 * fault, message and params. */
json_t *tsdc_table_json(const tsdc_table_info *t);

/* One live request: request_id, mode, state, samples_done, samples_total,
 * queue_position, client. */
json_t *tsdc_live_request_json(const tsdc_live_request *q);

/* A BenchState mode, table mode, request state or reason as the word the
 * command lines print ("RUNNING", "TRACKING", "DONE", "TABLE_LOST"). */
const char *tsdc_bench_mode_word(trishake_BenchMode m);
const char *tsdc_table_mode_word(trishake_TableMode m);
const char *tsdc_state_word(trishake_RequestState s);
const char *tsdc_reason_word(trishake_Reason r);

#ifdef __cplusplus
}
#endif

#endif /* TRISHAKE_DDSJSON_H */
