/* Record options: what a command line says about the record it plays. */
#include "client_internal.h"
#include "trishake/client_record.h"

#include <stdio.h>
#include <string.h>

void tsc_record_args_init(tsc_record_args *a) {
  *a = (tsc_record_args){.path = NULL,
                         .axis = TSK_AXIS_X,
                         .corner_hz = TSC_DEFAULT_CORNER_HZ,
                         .lambda = 1.0,
                         .scale_auto = true,
                         .scale = 1.0,
                         .margin = TSC_DEFAULT_MARGIN};
}

bool tsc_record_is_opt(int opt_id) {
  return opt_id >= TSC_OPT_RECORD && opt_id < TSC_OPT_RECORD_END;
}

int tsc_number_opt(const char *opt, const char *arg, bool zero_ok, double *out, char *err,
                   size_t err_size) {
  return tsc__scalar(opt, arg, zero_ok, out, err, err_size);
}

static int tsc__axis_opt(tsc_record_args *a, const char *arg, char *err, size_t err_size) {
  static const char *const names[3] = {[TSK_AXIS_THETA] = "theta", [TSK_AXIS_X] = "x",
                                       [TSK_AXIS_Y] = "y"};
  for (int i = 0; i < 3; i++)
    if (arg && strcmp(arg, names[i]) == 0) {
      a->axis = i;
      return TSC_EXIT_OK;
    }
  (void)snprintf(err, err_size, "--record-axis: must be x, y or theta, got '%s'", arg ? arg : "");
  return TSC_EXIT_USAGE;
}

static int tsc__margin_opt(tsc_record_args *a, const char *arg, char *err, size_t err_size) {
  double m = 0.0;
  int st = tsc__scalar("margin", arg, true, &m, err, err_size);
  if (st == TSC_EXIT_OK && m >= 1.0) {
    (void)snprintf(err, err_size, "--margin: must be below 1, got '%s'", arg);
    st = TSC_EXIT_USAGE;
  }
  if (st == TSC_EXIT_OK) a->margin = m;
  return st;
}

int tsc_record_opt(tsc_record_args *a, int opt_id, const char *arg, char *err, size_t err_size) {
  switch (opt_id) {
  case TSC_OPT_RECORD:
    if (!arg || !*arg) {
      (void)snprintf(err, err_size, "--record: needs a file name");
      return TSC_EXIT_USAGE;
    }
    a->path = arg;
    return TSC_EXIT_OK;
  case TSC_OPT_RECORD_AXIS:
    return tsc__axis_opt(a, arg, err, err_size);
  case TSC_OPT_CORNER_HZ:
    return tsc__scalar("corner-hz", arg, false, &a->corner_hz, err, err_size);
  case TSC_OPT_LAMBDA:
    return tsc__scalar("lambda", arg, false, &a->lambda, err, err_size);
  case TSC_OPT_SCALE:
    if (arg && strcmp(arg, "auto") == 0) {
      a->scale_auto = true;
      return TSC_EXIT_OK;
    }
    a->scale_auto = false;
    return tsc__scalar("scale", arg, false, &a->scale, err, err_size);
  case TSC_OPT_MARGIN:
    return tsc__margin_opt(a, arg, err, err_size);
  default:
    (void)snprintf(err, err_size, "option id %d is not a record option", opt_id);
    return TSC_EXIT_USAGE;
  }
}
