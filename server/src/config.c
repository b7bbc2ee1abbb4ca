/* Settings: defaults, then the JSON config file (read with trishake_io's
 * typed getters, so its errors read like every other JSON error in
 * trishake), then flags. Every value is range-checked here, once. */
#include "config.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "log.h"
#include "trishake/io.h"
#include "trishake/io_json.h"

/* Limits a config may override on top of the robot file. */
typedef struct limit_overrides {
  bool have[5];
  double value[5];
} limit_overrides;

static const char *const limit_keys[5] = {"stroke_half_m", "force_peak_N", "speed_max_mps",
                                          "cos_phi_a_min", "cond_h_max"};

static double *limit_field(tsk_limits *l, int i) {
  double *f[5] = {&l->stroke_half_m, &l->force_peak_N, &l->speed_max_mps, &l->cos_phi_a_min,
                  &l->cond_h_max};
  return f[i];
}

typedef enum { K_U32, K_DOUBLE, K_STRING, K_CHOICE } kind;

/* "abort" / "continue" -> tsd_client_lost_policy; -1 for anything else. */
static int parse_client_lost(const char *name) {
  return strcmp(name, "abort") == 0      ? TSD_CLIENT_LOST_ABORT
         : strcmp(name, "continue") == 0 ? TSD_CLIENT_LOST_CONTINUE
                                         : -1;
}

/* "required" / "none" -> tsd_table_policy; -1 for anything else. */
static int parse_table(const char *name) {
  return strcmp(name, "required") == 0 ? TSD_TABLE_REQUIRED
         : strcmp(name, "none") == 0   ? TSD_TABLE_NONE
                                       : -1;
}

/* "on" / "off" -> 1 / 0; -1 for anything else. */
static int parse_on_off(const char *name) {
  return strcmp(name, "on") == 0 ? 1 : strcmp(name, "off") == 0 ? 0 : -1;
}

/* One table drives the JSON keys, the flags and the range checks. */
typedef struct setting {
  const char *key;  /* JSON key */
  const char *flag; /* command-line flag */
  kind kind;
  size_t offset;
  double min, max;  /* inclusive range (strings: max = buffer size) */
  const char *help;
} setting;

/* The names a K_CHOICE setting takes. */
typedef struct choice {
  const char *key;
  int (*parse)(const char *name); /* name -> value, -1 if none */
  const char *names;              /* for messages */
} choice;

static const choice choices[] = {
    {"client_lost_policy", parse_client_lost, "abort or continue"},
    {"log_level", tsd_log_parse_level, "error, warn, info or debug"},
    {"table", parse_table, "required or none"},
    {"realtime", parse_on_off, "on or off"},
};

static const choice *choice_of(const setting *s) {
  for (size_t i = 0; i < sizeof choices / sizeof choices[0]; i++)
    if (strcmp(choices[i].key, s->key) == 0)
      return &choices[i];
  return &choices[0]; /* unreachable: every K_CHOICE setting is listed */
}

#define OFF(f) offsetof(tsd_config, f)
_Static_assert(TSD_ID_MAX <= sizeof((tsd_config *)0)->robot_file &&
                   sizeof((tsd_config *)0)->state_dir <= sizeof((tsd_config *)0)->robot_file,
               "set_from_json's scratch buffer");
static const setting settings[] = {
    {"domain_id", "--domain", K_U32, OFF(domain_id), 0, 232, "DDS domain id (default 0)"},
    {"bench_id", "--bench", K_STRING, OFF(bench_id), 1, TSD_ID_MAX, "bench id (default bench-1)"},
    {"robot_file", "--robot", K_STRING, OFF(robot_file), 0, 512,
     "robot JSON file (default: the paper's robot)"},
    {"secure", "--secure", K_STRING, OFF(secure_dir), 0, 512,
     "DDS Security: the daemon's credentials directory (trishake-make-pki DIR/daemon)"},
    {"monitor_rate_hz", "--monitor-rate", K_DOUBLE, OFF(monitor_rate_hz), 0.1, 1000,
     "BenchState rate, Hz (default 50)"},
    {"block_size", "--block-size", K_U32, OFF(block_size), 1, 100000,
     "samples per block of a run and of a prediction's first block (default 200)"},
    {"predict_block_size", "--predict-block-size", K_U32, OFF(predict_block_size), 1, 100000,
     "samples per block of a prediction after its first (default 5000)"},
    {"lead_time_s", "--lead-time", K_DOUBLE, OFF(lead_time_s), 0, 10,
     "a run block is published this long before it is due, s (default 0.05)"},
    {"queue_max", "--queue-max", K_U32, OFF(queue_max), 0, 1000,
     "runs that may wait behind the running one (default 4)"},
    {"default_ramp_s", "--default-ramp", K_DOUBLE, OFF(default_ramp_s), 1e-3, 600,
     "ramp given to a run that asks for none, s (default 0.1)"},
    {"abort_ramp_s", "--abort-ramp", K_DOUBLE, OFF(abort_ramp_s), 1e-3, 600,
     "an abort or shutdown brings the bench to rest within this, s (default 0.2)"},
    {"max_rate_hz", "--max-rate", K_DOUBLE, OFF(max_rate_hz), 1, 1e6,
     "highest sample rate accepted, Hz (default 20000)"},
    {"max_duration_s", "--max-duration", K_DOUBLE, OFF(max_duration_s), 1e-3, 1e6,
     "longest profile accepted, s (default 3600)"},
    {"max_harmonics", "--max-harmonics", K_U32, OFF(max_harmonics), 1, TSK_MAX_HARMONICS,
     "harmonics per axis accepted (default 256)"},
    {"max_record_samples", "--max-record-samples", K_U32, OFF(max_record_samples), 2, 100000000,
     "samples per channel of a sampled record accepted (default 2000000: 100 s at 20 kHz)"},
    {"predict_workers", "--predict-workers", K_U32, OFF(predict_workers), 1, 64,
     "predictions delivered concurrently (default 4)"},
    {"status_renew_samples", "--status-renew", K_U32, OFF(status_renew_samples), 16, 10000000,
     "statuses written before the status writer is renewed, bounding what Cyclone keeps of "
     "them (default 4096)"},
    {"cache_mb", "--cache-mb", K_U32, OFF(cache_mb), 0, 65536,
     "memory for predictions kept between check and delivery, MiB (default 256)"},
    {"pass_threads", "--pass-threads", K_U32, OFF(pass_threads), 0, 16,
     "threads of one prediction pass, 0 = one per online CPU (default 0)"},
    {"client_timeout_s", "--client-timeout", K_DOUBLE, OFF(client_timeout_s), 0.1, 3600,
     "a predict client that takes no data this long is dropped, s (default 10)"},
    {"client_lost_policy", "--client-lost-policy", K_CHOICE, OFF(client_lost_policy), 0, 0,
     "a run whose client is lost (liveliness, ~1.3 s): abort (ramp down) or continue "
     "(default abort)"},
    {"table", "--table", K_CHOICE, OFF(table), 0, 0,
     "required: a run waits for a ready table on its bench (trishake-table) and fails "
     "REASON_NO_TABLE without one; none: open loop, nothing measured (commissioning) "
     "(default required)"},
    {"table_wait_s", "--table-wait", K_DOUBLE, OFF(table_wait_s), 0.1, 600,
     "how long a run waits for a ready table, s (default 5)"},
    {"state_dir", "--state-dir", K_STRING, OFF(state_dir), 0, 512,
     "directory recording accepted requests, so a restart reports them; absolute, "
     "\"\" = off (default off)"},
    {"log_level", "--log-level", K_CHOICE, OFF(log_level), 0, 0,
     "error, warn, info or debug (default info)"},
    {"realtime", "--realtime", K_CHOICE, OFF(realtime), 0, 0,
     "on: the run thread at SCHED_FIFO where allowed, ahead of every ordinary process, so "
     "that other work on the machine does not delay its blocks (default off)"},
};
enum { NSETTINGS = sizeof settings / sizeof settings[0] };

/* "stroke-half-m" names the key "stroke_half_m": flags use dashes. */
static bool flag_is_key(const char *flag, const char *key) {
  for (; *flag && *key; flag++, key++)
    if (*flag != (*key == '_' ? '-' : *key))
      return false;
  return !*flag && !*key;
}

static void defaults(tsd_config *c) {
  memset(c, 0, sizeof *c);
  c->domain_id = 0;
  snprintf(c->bench_id, sizeof c->bench_id, "bench-1");
  c->monitor_rate_hz = 50;
  c->block_size = 200;
  c->predict_block_size = 5000;
  c->lead_time_s = 0.05;
  c->queue_max = 4;
  c->default_ramp_s = 0.1;
  c->abort_ramp_s = 0.2;
  c->max_rate_hz = 20000;
  c->max_duration_s = 3600;
  c->max_harmonics = TSK_MAX_HARMONICS;
  c->max_record_samples = 2000000;
  c->predict_workers = 4;
  c->cache_mb = 256;
  c->status_renew_samples = 4096;
  c->pass_threads = 0;
  c->client_timeout_s = 10;
  c->client_lost_policy = TSD_CLIENT_LOST_ABORT;
  c->table = TSD_TABLE_REQUIRED;
  c->table_wait_s = 5;
  c->log_level = TSD_INFO;
  c->robot = tsk_robot_default();
}

static int set_from_text(tsd_config *c, const setting *s, const char *text, char *err,
                         size_t err_size) {
  char *p = (char *)c + s->offset;
  char *end = NULL;
  switch (s->kind) {
  case K_STRING:
    if (strlen(text) < (size_t)s->min || strlen(text) >= (size_t)s->max) {
      snprintf(err, err_size, "%s: must be %g to %g bytes", s->flag, s->min, s->max - 1);
      return -1;
    }
    snprintf(p, (size_t)s->max, "%s", text);
    return 0;
  case K_CHOICE: {
    int v = choice_of(s)->parse(text);
    if (v < 0) {
      snprintf(err, err_size, "%s: must be %s, got \"%s\"", s->flag, choice_of(s)->names, text);
      return -1;
    }
    *(int *)p = v;
    return 0;
  }
  case K_U32: {
    errno = 0;
    unsigned long long v = strtoull(text, &end, 10);
    if (errno || end == text || *end || text[0] == '-' || v < s->min || v > s->max) {
      snprintf(err, err_size, "%s: must be an integer in [%g, %g], got \"%s\"", s->flag, s->min,
               s->max, text);
      return -1;
    }
    *(uint32_t *)p = (uint32_t)v;
    return 0;
  }
  case K_DOUBLE: {
    double v = strtod(text, &end);
    if (end == text || *end || !isfinite(v) || v < s->min || v > s->max) {
      snprintf(err, err_size, "%s: must be a number in [%g, %g], got \"%s\"", s->flag, s->min,
               s->max, text);
      return -1;
    }
    *(double *)p = v;
    return 0;
  }
  }
  return -1;
}

static int set_from_json(tsd_config *c, const setting *s, tsio_json_ctx *jc, json_t *root) {
  char *p = (char *)c + s->offset;
  switch (s->kind) {
  case K_STRING: {
    /* Read into a scratch buffer first: a refused value must leave the
     * setting as it was, and the file gets the same length rule as the flag. */
    char text[sizeof ((tsd_config *)0)->robot_file]; /* the longest string setting */
    int rc = tsio_json_get_string(jc, root, s->key, text, (size_t)s->max, false);
    if (rc == 1) {
      if (strlen(text) < (size_t)s->min)
        return tsio_json_fail(jc, s->key, "must be at least %g byte(s) long, got an empty string",
                              s->min);
      memcpy(p, text, strlen(text) + 1);
    }
    return rc;
  }
  case K_CHOICE: {
    char name[16];
    int rc = tsio_json_get_string(jc, root, s->key, name, sizeof name, false);
    if (rc == 1) {
      int v = choice_of(s)->parse(name);
      if (v < 0)
        return tsio_json_fail(jc, s->key, "must be %s, got \"%s\"", choice_of(s)->names, name);
      *(int *)p = v;
    }
    return rc;
  }
  case K_U32: {
    uint64_t v;
    int rc = tsio_json_get_uint(jc, root, s->key, (uint64_t)s->min, (uint64_t)s->max, &v, false);
    if (rc == 1)
      *(uint32_t *)p = (uint32_t)v;
    return rc;
  }
  case K_DOUBLE: {
    double v;
    int rc = tsio_json_get_number(jc, root, s->key, &v, false);
    if (rc == 1) {
      if (v < s->min || v > s->max)
        return tsio_json_fail(jc, s->key, "must be in [%g, %g], got %g", s->min, s->max, v);
      *(double *)p = v;
    }
    return rc;
  }
  }
  return TSK_EINVAL;
}

static int load_file(tsd_config *c, limit_overrides *lo, const char *path, char *err,
                     size_t err_size) {
  tsk_diag diag = {{0}};
  json_t *root = NULL;
  if (tsio_json_load_file(path, &root, &diag) < 0) {
    snprintf(err, err_size, "%s", diag.msg);
    return -1;
  }
  tsio_json_ctx jc;
  tsio_json_ctx_init(&jc, path, &diag);
  const char *known[NSETTINGS + 2];
  for (int i = 0; i < NSETTINGS; i++)
    known[i] = settings[i].key;
  known[NSETTINGS] = "limits";
  known[NSETTINGS + 1] = NULL;
  int rc = tsio_json_check_keys(&jc, root, known);
  for (int i = 0; rc >= 0 && i < NSETTINGS; i++)
    rc = set_from_json(c, &settings[i], &jc, root);
  json_t *lim = NULL;
  tsio_json_ctx lc;
  if (rc >= 0)
    rc = tsio_json_get_object(&jc, root, "limits", &lim, &lc, false);
  if (rc == 1) {
    const char *lknown[6] = {limit_keys[0], limit_keys[1], limit_keys[2], limit_keys[3],
                             limit_keys[4], NULL};
    rc = tsio_json_check_keys(&lc, lim, lknown);
    for (int i = 0; rc >= 0 && i < 5; i++) {
      rc = tsio_json_get_number(&lc, lim, limit_keys[i], &lo->value[i], false);
      if (rc == 1)
        lo->have[i] = true;
    }
  }
  json_decref(root);
  if (rc < 0) {
    snprintf(err, err_size, "%s", diag.msg);
    return -1;
  }
  return 0;
}

static bool ends_with(const char *s, const char *tail) {
  const size_t n = strlen(s), m = strlen(tail);
  return n >= m && strcmp(s + n - m, tail) == 0;
}

/* The value a flag takes, for --help: "--queue-max N". */
static const char *placeholder(const setting *s) {
  switch (s->kind) {
  case K_U32:
    return "N";
  case K_DOUBLE:
    return ends_with(s->key, "_hz") ? "HZ" : ends_with(s->key, "_s") ? "S" : "X";
  case K_CHOICE:
    return ends_with(s->key, "_level") ? "LEVEL" : strcmp(s->key, "table") == 0 ? "WHICH" : "POLICY";
  default:
    return ends_with(s->key, "_id") ? "ID" : ends_with(s->key, "_file") ? "FILE" : "DIR";
  }
}

void tsd_config_usage(FILE *out) {
  fprintf(out, "usage: trishaked [--config FILE] [flags]\n"
               "Serves a 3-PRR shake table's dynamics model over DDS.\n\n"
               "  --config FILE          JSON file with any of the keys below (flags win)\n");
  for (int i = 0; i < NSETTINGS; i++) {
    char flag[48];
    snprintf(flag, sizeof flag, "%s %s", settings[i].flag, placeholder(&settings[i]));
    fprintf(out, "  %-22s %s  [%s]\n", flag, settings[i].help, settings[i].key);
  }
  for (int i = 0; i < 5; i++) {
    char flag[40];
    snprintf(flag, sizeof flag, "--%s X", limit_keys[i]);
    for (char *p = flag + 2; *p != ' '; p++)
      *p = *p == '_' ? '-' : *p;
    fprintf(out, "  %-22s override the robot's limit (SI)  [limits.%s]\n", flag, limit_keys[i]);
  }
  fprintf(out, "  --help                 this text\n");
}

int tsd_config_from_args(tsd_config *cfg, int argc, char **argv, char *err, size_t err_size) {
  limit_overrides lo;
  memset(&lo, 0, sizeof lo);
  defaults(cfg);
  /* Pass 1: --help and --config, so that flags override the file wherever
   * they appear. */
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0)
      return 1;
    if (strcmp(argv[i], "--config") == 0) {
      if (i + 1 >= argc) {
        snprintf(err, err_size, "--config: needs a file name");
        return -1;
      }
      if (load_file(cfg, &lo, argv[++i], err, err_size) < 0)
        return -1;
    }
  }
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--config") == 0) {
      i++;
      continue;
    }
    const setting *s = NULL;
    int li = -1;
    for (int k = 0; k < NSETTINGS && !s; k++)
      if (strcmp(argv[i], settings[k].flag) == 0)
        s = &settings[k];
    for (int k = 0; k < 5 && !s && li < 0; k++)
      if (strncmp(argv[i], "--", 2) == 0 && flag_is_key(argv[i] + 2, limit_keys[k]))
        li = k;
    if (!s && li < 0) {
      snprintf(err, err_size, "unknown argument \"%s\" (see --help)", argv[i]);
      return -1;
    }
    if (i + 1 >= argc) {
      snprintf(err, err_size, "%s: needs a value", argv[i]);
      return -1;
    }
    const char *val = argv[++i];
    if (s) {
      if (set_from_text(cfg, s, val, err, err_size) < 0)
        return -1;
    } else {
      char *end = NULL;
      double v = strtod(val, &end);
      if (end == val || *end || !isfinite(v)) {
        snprintf(err, err_size, "%s: must be a finite number, got \"%s\"", argv[i - 1], val);
        return -1;
      }
      lo.have[li] = true;
      lo.value[li] = v;
    }
  }
  tsk_diag diag = {{0}};
  if (cfg->robot_file[0] && tsio_robot_load(cfg->robot_file, &cfg->robot, &diag) < 0) {
    snprintf(err, err_size, "%s", diag.msg);
    return -1;
  }
  for (int i = 0; i < 5; i++)
    if (lo.have[i])
      *limit_field(&cfg->robot.limits, i) = lo.value[i];
  if (tsk_robot_validate(&cfg->robot, &diag) < 0) {
    snprintf(err, err_size, "robot: %s", diag.msg);
    return -1;
  }
  if (cfg->state_dir[0] && cfg->state_dir[0] != '/') {
    snprintf(err, err_size, "state_dir: must be an absolute path, got \"%s\"", cfg->state_dir);
    return -1;
  }
  if (2 * cfg->default_ramp_s > cfg->max_duration_s) {
    snprintf(err, err_size, "default_ramp_s: twice it must fit in max_duration_s");
    return -1;
  }
  return 0;
}
