/* trishake abort: stop a request (or everything) on a bench. A running
 * motion ramps down to rest; queued requests are removed. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "dds_cli.h"

static const char *const cmd = "abort";

enum { OPT_REQUEST = TSC_DDS_OPT_FIRST_FREE, OPT_TIMEOUT };

static const char help[] =
    "usage: trishake abort [--bench ID] [--domain N] [--secure DIR] [--request ID] [--timeout S]\n"
    "\n"
    "Aborts request ID on the bench (running, queued or predicting), or every\n"
    "request on it without --request. A running motion ramps down to rest within\n"
    "the server's abort ramp time; its submitter exits 6.\n"
    "\n" TSC_DDS_HELP "  --request ID      the request to abort (default: all)\n"
    "  --timeout S       wait up to S seconds for the server (default 10)\n"
    "  -h, --help        this help\n"
    "\n"
    "Exit status: 0 aborted (or nothing to abort with no --request), 1 no such live\n"
    "request, 2 bad input, 7 no server answered.\n";

int tsc_cmd_abort(int argc, char **argv) {
  static const struct option longopts[] = {
      TSC_DDS_LONG_OPTIONS,
      {"request", required_argument, NULL, OPT_REQUEST},
      {"timeout", required_argument, NULL, OPT_TIMEOUT},
      {"help", no_argument, NULL, 'h'},
      {NULL, 0, NULL, 0},
  };
  tsc_dds_target target;
  tsc_dds_target_init(&target);
  const char *request = NULL;
  double timeout_s = 10;
  int c;
  while ((c = tsc_dds_getopt(&target, cmd, argc, argv, ":h", longopts)) != -1) {
    if (c == TSC_DDS_OPT_BAD)
      return TSC_EXIT_USAGE;
    if (c == 'h')
      return fputs(help, stdout) < 0 ? TSC_EXIT_ERROR : TSC_EXIT_OK;
    if (c == OPT_REQUEST) {
      if (!optarg[0] || strlen(optarg) >= TSDC_ID_MAX) {
        tsc_cli_error(cmd, "--request: must be 1 to %d bytes", TSDC_ID_MAX - 1);
        return TSC_EXIT_USAGE;
      }
      request = optarg;
    } else if (c == OPT_TIMEOUT) {
      if (tsc_dds_parse_seconds(cmd, "--timeout", optarg, 0.001, &timeout_s) < 0)
        return TSC_EXIT_USAGE;
    } else {
      return tsc_cli_bad_option(cmd, c, argv);
    }
  }
  if (tsc_dds_no_operands(cmd, argc, argv) != TSC_EXIT_OK)
    return TSC_EXIT_USAGE;
  tsdc_session s;
  int st = tsc_dds_open(cmd, &target, TSDC_USE_CONTROL, &s);
  if (st != TSC_EXIT_OK)
    return st;
  char err[256];
  double t0 = tsdc_now_s();
  tsdc_outcome oc = tsdc_wait_server(&s, timeout_s, NULL, err, sizeof err);
  tsdc_abort_result res;
  if (oc == TSDC_OK)
    oc = tsdc_abort(&s, request, timeout_s - (tsdc_now_s() - t0), &res, err, sizeof err);
  tsdc_session_close(&s);
  if (oc != TSDC_OK) {
    tsc_cli_error(cmd, "%s", err);
    return tsc_dds_exit(oc);
  }
  printf("%s: %s\n", target.bench, res.message);
  if (fflush(stdout) != 0)
    return TSC_EXIT_ERROR;
  return res.ok ? TSC_EXIT_OK : TSC_EXIT_ERROR;
}
