/*
 * fuzz_config: the daemon's settings reader, tsd_config_from_args
 * (server/src/config.c). It has no parse-from-buffer entry point, so the
 * input goes through a file: the bytes before the first NUL are written to
 * config.json in a private temporary directory, and the NUL-separated
 * strings after it (at most 16) become extra command-line arguments:
 *
 *   argv = { "trishaked", "--config", "config.json", ARG1, ARG2, ... }
 *
 * The directory also holds robot.json (the paper's robot) and bad.json, so
 * that "robot_file" can name a readable file. Inputs naming a path under
 * /dev or /proc (which could block or be huge) are skipped.
 *
 * Checks: 0 (then every setting within its documented range, the robot
 * valid, 2 default_ramp <= max_duration, and, when no flag overrides it,
 * every key of the file stored exactly as written: no silent clamp or cut
 * string), 1 only for --help, or -1 with a message.
 */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <jansson.h>

#include "config.h"
#include "fuzz_util.h"
#include "trishake/io.h"

enum { MAX_ARGS = 16 };

static char dir[64];
static char cfg_path[128];

static void cleanup(void) {
  static const char *const names[] = {"config.json", "robot.json", "bad.json"};
  char path[192];
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    (void)unlink(path);
  }
  (void)rmdir(dir);
}

static void write_file(const char *name, const void *data, size_t size) {
  char path[192];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "wb");
  TSF_CHECK(f != NULL, "cannot write %s: %s", path, strerror(errno));
  TSF_CHECK(fwrite(data, 1, size, f) == size && fclose(f) == 0, "cannot write %s", path);
}

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  const char *tmp = getenv("TMPDIR");
  snprintf(dir, sizeof dir, "%s/fuzz_config.XXXXXX", tmp && *tmp && strlen(tmp) < 40 ? tmp : "/tmp");
  TSF_CHECK(mkdtemp(dir) != NULL, "mkdtemp: %s", strerror(errno));
  atexit(cleanup);
  /* Relative robot_file names resolve in the private directory. */
  TSF_CHECK(chdir(dir) == 0, "chdir %s: %s", dir, strerror(errno));
  tsk_robot r = tsk_robot_default();
  char text[2048];
  int n = tsio_robot_to_json(&r, text, sizeof text);
  TSF_CHECK(n > 0 && (size_t)n < sizeof text, "robot_to_json: %d", n);
  write_file("robot.json", text, (size_t)n);
  write_file("bad.json", "{\"link_length_m\": -1}\n", 22);
  snprintf(cfg_path, sizeof cfg_path, "%s/config.json", dir);
  return 0;
}

static int risky_path(const char *s) {
  return strncmp(s, "/dev", 4) == 0 || strncmp(s, "/proc", 5) == 0 || strncmp(s, "/sys", 4) == 0 ||
         strstr(s, "..") != NULL;
}

/* The documented range of every setting (server/src/config.c's table; keep
 * in step with it). */
typedef struct range {
  const char *key;
  size_t offset;
  char kind; /* 'u' uint32, 'd' double, 's' string (max = buffer size), 'l' level */
  double min, max;
} range;

#define OFF(f) offsetof(tsd_config, f)
static const range ranges[] = {
    {"domain_id", OFF(domain_id), 'u', 0, 232},
    {"bench_id", OFF(bench_id), 's', 1, TSD_ID_MAX},
    {"robot_file", OFF(robot_file), 's', 0, 512},
    {"monitor_rate_hz", OFF(monitor_rate_hz), 'd', 0.1, 1000},
    {"block_size", OFF(block_size), 'u', 1, 100000},
    {"lead_time_s", OFF(lead_time_s), 'd', 0, 10},
    {"queue_max", OFF(queue_max), 'u', 0, 1000},
    {"default_ramp_s", OFF(default_ramp_s), 'd', 1e-3, 600},
    {"abort_ramp_s", OFF(abort_ramp_s), 'd', 1e-3, 600},
    {"max_rate_hz", OFF(max_rate_hz), 'd', 1, 1e6},
    {"max_duration_s", OFF(max_duration_s), 'd', 1e-3, 1e6},
    {"max_harmonics", OFF(max_harmonics), 'u', 1, TSK_MAX_HARMONICS},
    {"max_record_samples", OFF(max_record_samples), 'u', 2, 100000000},
    {"predict_workers", OFF(predict_workers), 'u', 1, 64},
    {"cache_mb", OFF(cache_mb), 'u', 0, 65536},
    {"client_timeout_s", OFF(client_timeout_s), 'd', 0.1, 3600},
    {"log_level", OFF(log_level), 'l', 0, 3},
};

static void check_accepted(const tsd_config *c, json_t *doc) {
  for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++) {
    const range *s = &ranges[i];
    const char *p = (const char *)c + s->offset;
    json_t *v = doc ? json_object_get(doc, s->key) : NULL;
    switch (s->kind) {
    case 'u': {
      uint32_t u;
      memcpy(&u, p, sizeof u);
      TSF_CHECK(u >= s->min && u <= s->max, "%s = %u outside [%g, %g]", s->key, u, s->min, s->max);
      if (v)
        TSF_CHECK(json_is_integer(v) && (json_int_t)u == json_integer_value(v),
                  "%s: file says %s, stored %u", s->key, json_is_integer(v) ? "an integer" : "?", u);
      break;
    }
    case 'd': {
      double d;
      memcpy(&d, p, sizeof d);
      TSF_CHECK(isfinite(d) && d >= s->min && d <= s->max, "%s = %g outside [%g, %g]", s->key, d,
                s->min, s->max);
      if (v)
        TSF_CHECK(json_is_number(v) && json_number_value(v) == d, "%s: file says %.17g, stored %.17g",
                  s->key, json_number_value(v), d);
      break;
    }
    case 's': {
      size_t len = strnlen(p, (size_t)s->max);
      TSF_CHECK(len < s->max && len >= s->min, "%s: length %zu outside [%g, %g)", s->key, len,
                s->min, s->max);
      if (v)
        TSF_CHECK(json_is_string(v) && json_string_length(v) == len &&
                      memcmp(json_string_value(v), p, len) == 0,
                  "%s: stored \"%s\" differs from the file's", s->key, p);
      break;
    }
    case 'l': {
      int lv;
      memcpy(&lv, p, sizeof lv);
      TSF_CHECK(lv >= 0 && lv <= 3, "log_level %d", lv);
      break;
    }
    }
  }
  TSF_CHECK(2 * c->default_ramp_s <= c->max_duration_s, "default_ramp_s %g, max_duration_s %g",
            c->default_ramp_s, c->max_duration_s);
  tsk_diag d;
  TSF_CHECK(tsk_robot_validate(&c->robot, &d) == TSK_OK, "accepted config, invalid robot: %s",
            d.msg);
  json_t *lim = doc ? json_object_get(doc, "limits") : NULL;
  static const char *const lk[5] = {"stroke_half_m", "force_peak_N", "speed_max_mps",
                                    "cos_phi_a_min", "cond_h_max"};
  const double lv[5] = {c->robot.limits.stroke_half_m, c->robot.limits.force_peak_N,
                        c->robot.limits.speed_max_mps, c->robot.limits.cos_phi_a_min,
                        c->robot.limits.cond_h_max};
  for (int i = 0; i < 5 && lim; i++) {
    json_t *v = json_object_get(lim, lk[i]);
    if (v)
      TSF_CHECK(json_is_number(v) && json_number_value(v) == lv[i],
                "limits.%s: file says %.17g, robot has %.17g", lk[i], json_number_value(v), lv[i]);
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const uint8_t *nul = memchr(data, '\0', size);
  const size_t file_len = nul ? (size_t)(nul - data) : size;

  char *args[MAX_ARGS];
  int nargs = 0;
  if (nul) {
    const uint8_t *p = nul + 1, *end = data + size;
    while (p < end && nargs < MAX_ARGS) {
      const uint8_t *z = memchr(p, '\0', (size_t)(end - p));
      const uint8_t *stop = z ? z : end;
      args[nargs++] = tsf_strndup(p, (size_t)(stop - p));
      p = z ? z + 1 : end;
    }
  }
  int skip = 0;
  for (int i = 0; i < nargs; i++) skip |= risky_path(args[i]);

  json_t *doc = json_loadb((const char *)data, file_len, JSON_REJECT_DUPLICATES, NULL);
  if (doc && !json_is_object(doc)) {
    json_decref(doc);
    doc = NULL;
  }
  json_t *rf = doc ? json_object_get(doc, "robot_file") : NULL;
  if (rf && json_is_string(rf) && risky_path(json_string_value(rf))) skip = 1;

  if (!skip) {
    write_file("config.json", data, file_len);
    char *argv[3 + MAX_ARGS + 1];
    argv[0] = "trishaked";
    argv[1] = "--config";
    argv[2] = cfg_path;
    for (int i = 0; i < nargs; i++) argv[3 + i] = args[i];
    argv[3 + nargs] = NULL;
    tsd_config cfg;
    memset(&cfg, 0xa5, sizeof cfg);
    char err[512];
    err[0] = '\0';
    int rc = tsd_config_from_args(&cfg, 3 + nargs, argv, err, sizeof err);
    TSF_CHECK(rc == 0 || rc == 1 || rc == -1, "config_from_args returned %d", rc);
    if (rc == -1) {
      size_t n = strnlen(err, sizeof err);
      TSF_CHECK(n > 0 && n < sizeof err, "config error without a message");
    } else if (rc == 1) {
      int help = 0;
      for (int i = 0; i < nargs; i++)
        help |= strcmp(args[i], "--help") == 0 || strcmp(args[i], "-h") == 0;
      TSF_CHECK(help, "returned 1 (help) without --help");
    } else {
      /* Flags override the file: compare with the file only without them. */
      check_accepted(&cfg, nargs == 0 ? doc : NULL);
    }
  }
  json_decref(doc);
  for (int i = 0; i < nargs; i++) free(args[i]);
  return 0;
}
