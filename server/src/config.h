/* The daemon's settings: embedded defaults, then a JSON config file, then
 * command-line flags (each later source overrides the earlier). */
#ifndef TSD_CONFIG_H
#define TSD_CONFIG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "trishake/model.h"

#define TSD_ID_MAX 128 /* longest bench or request id, bytes */

/* What a run does when its submitting client is lost (its request writer's
 * liveliness lapsed, see server/README.md "Faults"). */
typedef enum tsd_client_lost_policy {
  TSD_CLIENT_LOST_ABORT = 0, /* ramp down to rest, REQ_FAILED / REASON_CLIENT_LOST */
  TSD_CLIENT_LOST_CONTINUE   /* the run goes on to its end */
} tsd_client_lost_policy;

/* Whether a run needs a table on its bench (server/README.md, "A run and
 * its table"). */
typedef enum tsd_table_policy {
  TSD_TABLE_REQUIRED = 0, /* a run waits for a ready table; none within table_wait_s: REASON_NO_TABLE */
  TSD_TABLE_NONE          /* open loop: commands go out, nothing answers (commissioning) */
} tsd_table_policy;

typedef struct tsd_config {
  uint32_t domain_id;
  char bench_id[TSD_ID_MAX];
  char robot_file[512];     /* "" = the paper's robot */
  char secure_dir[512];     /* DDS Security credentials (README.md "Security"); "" = none */
  double monitor_rate_hz;   /* BenchState rate */
  uint32_t block_size;      /* samples per CommandBlock/ForceBlock (runs; a prediction's first) */
  uint32_t predict_block_size; /* samples per block of a prediction after its first */
  double lead_time_s;       /* a run block is published this long before it is due */
  uint32_t queue_max;       /* runs waiting behind the running one */
  double default_ramp_s;    /* ramp a run gets when it asks for none */
  double abort_ramp_s;      /* an abort or shutdown reaches rest within this */
  double max_rate_hz;
  double max_duration_s;
  uint32_t max_harmonics;   /* per axis */
  uint32_t max_record_samples; /* per channel of a sampled record */
  uint32_t predict_workers; /* threads delivering predictions concurrently */
  uint32_t cache_mb;        /* memory for keeping predictions between pass and delivery */
  uint32_t status_renew_samples; /* statuses per status writer before it is renewed (publish.c) */
  uint32_t pass_threads;    /* threads of one prediction pass (0: one per online CPU) */
  double client_timeout_s;  /* a predict client that takes nothing this long is lost */
  int client_lost_policy;   /* tsd_client_lost_policy */
  int table;                /* tsd_table_policy */
  double table_wait_s;      /* a run waits this long for a ready table */
  char state_dir[512];      /* "" = no journal; else where accepted requests are recorded */
  int log_level;            /* tsd_level */
  int realtime;             /* 1: the run thread at SCHED_FIFO where allowed (threads.h) */
  tsk_robot robot;          /* robot file + limit overrides, validated */
} tsd_config;

/* Fills `cfg` from the defaults, `--config FILE` (if given) and the flags of
 * argv. Returns 0, 1 when --help was printed, or -1 with `err` filled. */
int tsd_config_from_args(tsd_config *cfg, int argc, char **argv, char *err, size_t err_size);

void tsd_config_usage(FILE *out);

#endif
