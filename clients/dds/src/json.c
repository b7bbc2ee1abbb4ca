/* The JSON of what a client knows of a bench (ddsjson.h). */
#include "trishake/ddsjson.h"

/* The names without their prefixes ("BENCH_", "TABLE_", "REQ_", "REASON_"). */
const char *tsdc_bench_mode_word(trishake_BenchMode m) { return tsw_bench_mode_name(m) + 6; }
const char *tsdc_table_mode_word(trishake_TableMode m) { return tsw_table_mode_name(m) + 6; }
const char *tsdc_state_word(trishake_RequestState s) { return tsw_state_name(s) + 4; }
const char *tsdc_reason_word(trishake_Reason r) { return tsw_reason_name(r) + 7; }

json_t *tsdc_server_json(const tsdc_server_info *i) {
  return json_pack(
      "{s:s, s:s, s:I, s:s, s:f, s:I, s:f, s:I, s:f, s:f, s:f, s:{s:f, s:f, s:o}}", "bench",
      i->bench_id, "host", i->host, "pid", (json_int_t)i->pid, "version", i->version,
      "started_s", i->started_s, "block_size", (json_int_t)i->block_size, "lead_time_s",
      i->lead_time_s, "queue_max", (json_int_t)i->queue_max, "default_ramp_s", i->default_ramp_s,
      "abort_ramp_s", i->abort_ramp_s, "max_rate_hz", i->max_rate_hz, "limits", "stroke_half_m",
      i->limits.stroke_half_m, "force_peak_N", i->limits.force_peak_N, "speed_max_mps",
      i->limits.speed_max_mps > 0 ? json_real(i->limits.speed_max_mps) : json_null());
}

json_t *tsdc_robot_json(const trishake_RobotDescription *r) {
  return json_pack("{s:f, s:f, s:f, s:f, s:f, s:f}", "base_side_m", r->base_side_m,
                   "platform_side_m", r->platform_side_m, "link_length_m", r->link_length_m,
                   "slider_mass_kg", r->slider_mass_kg, "link_mass_kg", r->link_mass_kg,
                   "platform_mass_kg", r->platform_mass_kg);
}

json_t *tsdc_table_json(const tsdc_table_info *t) {
  const trishake_TableParams *p = &t->params;
  return json_pack("{s:s, s:s, s:s, s:I, s:s, s:s, s:I, s:I, s:I, s:s, s:s, s:{s:b, s:f, s:f, "
                   "s:f, s:f, s:I, s:I, s:f, s:f, s:f, s:f}}",
                   "mode", tsdc_table_mode_word(t->mode), "plant", t->plant, "host", t->host,
                   "pid", (json_int_t)t->pid, "version", t->version, "request_id", t->request_id,
                   "samples_executed", (json_int_t)t->samples_executed, "late_samples",
                   (json_int_t)t->late_samples, "underruns", (json_int_t)t->underruns,
                   "fault", tsdc_reason_word(t->fault), "message", t->message, "params",
                   "feedforward", (int)p->feedforward, "kp_Npm", p->kp_Npm, "ki_Nps_m",
                   p->ki_Nps_m, "kd_Nspm", p->kd_Nspm, "tracking_limit_m", p->tracking_limit_m,
                   "tracking_samples", (json_int_t)p->tracking_samples, "saturation_samples",
                   (json_int_t)p->saturation_samples, "stroke_end_zone_m",
                   p->stroke_end_zone_m, "rest_ramp_s", p->rest_ramp_s, "payload_mass_kg",
                   p->payload_mass_kg, "payload_inertia_kgm2", p->payload_inertia_kgm2);
}

json_t *tsdc_live_request_json(const tsdc_live_request *q) {
  return json_pack("{s:s, s:s, s:s, s:I, s:I, s:I, s:s}", "request_id", q->request_id, "mode",
                   q->mode == trishake_MODE_RUN ? "run" : "predict", "state",
                   tsdc_state_word(q->state), "samples_done", (json_int_t)q->samples_done,
                   "samples_total", (json_int_t)q->samples_total, "queue_position",
                   (json_int_t)q->queue_position, "client", q->client_name);
}
