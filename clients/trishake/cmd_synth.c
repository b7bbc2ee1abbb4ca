/* trishake synth: a synthetic Kanai-Tajimi ground acceleration written as a
 * PEER AT2 record (the same seed gives the same file, byte for byte). */
#include "commands.h"
#include "trishake/client_record.h"

#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const tsc__synth_cmd = "synth";

enum {
  TSC__SYN_SEED = 0x300,
  TSC__SYN_DURATION,
  TSC__SYN_DT,
  TSC__SYN_PGA,
  TSC__SYN_PGA_G,
  TSC__SYN_OMEGA,
  TSC__SYN_ZETA,
  TSC__SYN_ENVELOPE
};

static const char tsc__synth_help[] =
    "usage: trishake synth [--seed N] [--duration S] [--dt S] [--pga MPS2 | --pga-g G]\n"
    "                      [--omega-g RADPS] [--zeta-g Z]\n"
    "                      [--envelope saragoni-hart|jennings|none] [--out FILE.AT2|-]\n"
    "\n"
    "Writes a synthetic earthquake ground acceleration: white noise through the\n"
    "Kanai-Tajimi soil filter, times an envelope, scaled to the peak ground\n"
    "acceleration, in the PEER AT2 layout (one channel, in g) that `trishake predict\n"
    "--record` and `trishake replay` read. The same options and seed give the same\n"
    "file.\n"
    "\n"
    "Options:\n"
    "  --seed N          random seed, a non-negative integer (default 1)\n"
    "  --duration S      length in seconds (default 20)\n"
    "  --dt S            sample spacing in seconds (default 0.005)\n"
    "  --pga MPS2        peak ground acceleration in m/s^2 (default 3)\n"
    "  --pga-g G         the same in g (9.80665 m/s^2)\n"
    "  --omega-g RADPS   soil frequency in rad/s (default 15.6, firm soil)\n"
    "  --zeta-g Z        soil damping ratio (default 0.6)\n"
    "  --envelope E      saragoni-hart (default), jennings or none (stationary)\n"
    "  -o, --out FILE    write here (FILE.tmp renamed when complete); '-' = stdout\n"
    "                    (default)\n"
    "  -h, --help        this help\n"
    "\n"
    "Exit status: 0 done, 1 I/O error, 2 bad input.\n";

typedef struct tsc__synth_opts {
  tsr_synth_opts syn;
  const char *out_path;
  int n_pga; /* --pga and --pga-g given: at most one */
  int help;
} tsc__synth_opts;

static int tsc__synth_seed(const char *arg, uint64_t *seed, char *err, size_t err_size) {
  char *end = NULL;
  errno = 0;
  const unsigned long long v = strtoull(arg, &end, 10);
  if (!arg[0] || strspn(arg, "0123456789") != strlen(arg) || errno == ERANGE || *end) {
    (void)snprintf(err, err_size, "--seed: must be a non-negative integer below 2^64, got '%s'",
                   arg);
    return TSC_EXIT_USAGE;
  }
  *seed = (uint64_t)v;
  return TSC_EXIT_OK;
}

static int tsc__synth_envelope(const char *arg, tsr_envelope *env, char *err, size_t err_size) {
  static const struct {
    const char *name;
    tsr_envelope env;
  } names[] = {{"saragoni-hart", TSR_ENV_SARAGONI_HART},
               {"jennings", TSR_ENV_JENNINGS},
               {"none", TSR_ENV_NONE}};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
    if (strcmp(arg, names[i].name) == 0) {
      *env = names[i].env;
      return TSC_EXIT_OK;
    }
  (void)snprintf(err, err_size, "--envelope: must be saragoni-hart, jennings or none, got '%s'",
                 arg);
  return TSC_EXIT_USAGE;
}

/* One option of the synth's own; TSC_EXIT_* with err. */
static int tsc__synth_opt(tsc__synth_opts *o, int c, const char *arg, char *err, size_t size) {
  tsr_synth_opts *s = &o->syn;
  int st;
  switch (c) {
  case TSC__SYN_SEED:
    return tsc__synth_seed(arg, &s->seed, err, size);
  case TSC__SYN_DURATION:
    return tsc_number_opt("duration", arg, false, &s->duration_s, err, size);
  case TSC__SYN_DT:
    return tsc_number_opt("dt", arg, false, &s->dt_s, err, size);
  case TSC__SYN_PGA:
    o->n_pga++;
    return tsc_number_opt("pga", arg, false, &s->pga_mps2, err, size);
  case TSC__SYN_PGA_G:
    o->n_pga++;
    st = tsc_number_opt("pga-g", arg, false, &s->pga_mps2, err, size);
    s->pga_mps2 *= TSR_G_MPS2;
    return st;
  case TSC__SYN_OMEGA:
    return tsc_number_opt("omega-g", arg, false, &s->omega_g_radps, err, size);
  case TSC__SYN_ZETA:
    return tsc_number_opt("zeta-g", arg, false, &s->zeta_g, err, size);
  case TSC__SYN_ENVELOPE:
    return tsc__synth_envelope(arg, &s->envelope, err, size);
  default:
    (void)snprintf(err, size, "option id %d is not a synth option", c);
    return TSC_EXIT_USAGE;
  }
}

static int tsc__synth_parse(tsc__synth_opts *o, int argc, char **argv) {
  static const struct option opts[] = {
      {"seed", required_argument, NULL, TSC__SYN_SEED},
      {"duration", required_argument, NULL, TSC__SYN_DURATION},
      {"dt", required_argument, NULL, TSC__SYN_DT},
      {"pga", required_argument, NULL, TSC__SYN_PGA},
      {"pga-g", required_argument, NULL, TSC__SYN_PGA_G},
      {"omega-g", required_argument, NULL, TSC__SYN_OMEGA},
      {"zeta-g", required_argument, NULL, TSC__SYN_ZETA},
      {"envelope", required_argument, NULL, TSC__SYN_ENVELOPE},
      {"out", required_argument, NULL, 'o'},
      {"help", no_argument, NULL, 'h'},
      {NULL, 0, NULL, 0},
  };
  opterr = 0;
  int c;
  while ((c = getopt_long(argc, argv, ":ho:", opts, NULL)) != -1) {
    if (c == 'h') {
      o->help = 1;
    } else if (c == 'o') {
      o->out_path = optarg;
    } else if (c == '?' || c == ':') {
      return tsc_cli_bad_option(tsc__synth_cmd, c, argv);
    } else {
      char err[256];
      const int st = tsc__synth_opt(o, c, optarg, err, sizeof err);
      if (st != TSC_EXIT_OK) {
        tsc_cli_error(tsc__synth_cmd, "%s", err);
        return st;
      }
    }
  }
  if (optind < argc) {
    tsc_cli_error(tsc__synth_cmd, "unexpected argument '%s'", argv[optind]);
    return TSC_EXIT_USAGE;
  }
  if (o->n_pga > 1) {
    tsc_cli_error(tsc__synth_cmd, "give one of --pga and --pga-g, once");
    return TSC_EXIT_USAGE;
  }
  return TSC_EXIT_OK;
}

/* Writes `rec` to the output; TSC_EXIT_* having printed any error. */
static int tsc__synth_write(const tsr_record *rec, const char *path) {
  tsc_output out;
  char err[256];
  int st = tsc_output_open(&out, path, err, sizeof err);
  if (st != TSC_EXIT_OK) {
    tsc_cli_error(tsc__synth_cmd, "%s", err);
    return st;
  }
  tsk_diag diag = {{0}};
  if (tsr_write_at2_stream(rec, TSK_AXIS_X, out.f, tsc_output_name(&out), &diag) != TSR_OK) {
    tsc_output_discard(&out);
    tsc_cli_error(tsc__synth_cmd, "%s", diag.msg);
    return TSC_EXIT_ERROR;
  }
  st = tsc_output_commit(&out, err, sizeof err);
  if (st != TSC_EXIT_OK) tsc_cli_error(tsc__synth_cmd, "%s", err);
  return st;
}

int tsc_cmd_synth(int argc, char **argv) {
  tsc__synth_opts o = {.syn = tsr_synth_defaults()};
  int st = tsc__synth_parse(&o, argc, argv);
  if (st != TSC_EXIT_OK) return st;
  if (o.help) return fputs(tsc__synth_help, stdout) < 0 ? TSC_EXIT_ERROR : TSC_EXIT_OK;

  tsr_record *rec = NULL;
  tsk_diag diag = {{0}};
  const int rc = tsr_synth_kanai_tajimi(&o.syn, TSK_AXIS_X, &rec, &diag);
  if (rc != TSR_OK) {
    tsc_cli_error(tsc__synth_cmd, "%s", diag.msg[0] ? diag.msg : tsr_strerror(rc));
    return rc == TSR_ENOMEM ? TSC_EXIT_ERROR : TSC_EXIT_USAGE;
  }
  st = tsc__synth_write(rec, o.out_path);
  if (st == TSC_EXIT_OK)
    (void)fprintf(stderr, "trishake synth: %s: %zu samples at %g s, peak %.4g m/s^2\n", rec->name,
                  rec->n, rec->dt_s, tsr_record_peak(rec, TSK_AXIS_X));
  tsr_record_free(rec);
  return st;
}
