/* What the DDS subcommands (submit, monitor, status, abort) share on the
 * command line: --domain and --bench, number parsing, opening a session. */
#ifndef TSC_DDS_CLI_H
#define TSC_DDS_CLI_H

#include "commands.h"
#include "trishake/ddsclient.h"

/* getopt_long ids, after the profile options. */
enum { TSC_DDS_OPT_DOMAIN = TSC_OPT_PROFILE_END + 0x40, TSC_DDS_OPT_BENCH, TSC_DDS_OPT_FIRST_FREE };

#define TSC_DDS_LONG_OPTIONS                                                                       \
  {"domain", required_argument, NULL, TSC_DDS_OPT_DOMAIN}, {                                       \
    "bench", required_argument, NULL, TSC_DDS_OPT_BENCH                                            \
  }

#define TSC_DDS_HELP                                                                               \
  "  --domain N        DDS domain id (default 0)\n"                                                \
  "  --bench ID        bench id (default bench-1)\n"

typedef struct tsc_dds_target {
  uint32_t domain;
  const char *bench;
} tsc_dds_target;

void tsc_dds_target_init(tsc_dds_target *t);
/* Handles TSC_DDS_OPT_DOMAIN / _BENCH. Returns 1 when `c` was one of them
 * (0 otherwise), or -1 after printing a usage error for `cmd`. */
int tsc_dds_target_opt(tsc_dds_target *t, const char *cmd, int c, const char *arg);

/* Parses a finite number >= min ("--timeout: ..." errors). Returns 0 or -1
 * after printing the error. */
int tsc_dds_parse_seconds(const char *cmd, const char *opt, const char *arg, double min,
                          double *out);

/* Opens a session, printing the error. Returns TSC_EXIT_OK or
 * TSC_EXIT_ERROR. */
int tsc_dds_open(const char *cmd, const tsc_dds_target *t, unsigned use, tsdc_session *s);

/* After getopt: refuses operands left in argv (prints the error).
 * Returns TSC_EXIT_OK or TSC_EXIT_USAGE. */
int tsc_dds_no_operands(const char *cmd, int argc, char **argv);

/* The exit status for a DDS outcome. */
int tsc_dds_exit(tsdc_outcome o);

#endif
