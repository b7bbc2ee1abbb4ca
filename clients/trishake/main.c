/* trishake: one program, subcommands dispatched through a table. */
#include "commands.h"

#include <stdio.h>
#include <string.h>

#ifndef TRISHAKE_VERSION
#define TRISHAKE_VERSION "unknown"
#endif

typedef struct tsc__command {
  const char *name;
  int (*run)(int argc, char **argv);
  const char *summary;
} tsc__command;

static const tsc__command tsc__commands[] = {
    {"predict", tsc_cmd_predict, "predict actuator motion and forces of a profile (local model)"},
    {"robot", tsc_cmd_robot, "print the robot description (default or --robot FILE)"},
    {"synth", tsc_cmd_synth, "write a synthetic (Kanai-Tajimi) earthquake record as AT2"},
#ifdef TRISHAKE_HAVE_DDS
    {"submit", tsc_cmd_submit, "send a profile to a trishake daemon and collect the result"},
    {"monitor", tsc_cmd_monitor, "follow a bench's state as the daemon publishes it"},
    {"status", tsc_cmd_status, "show the daemons and benches on the network"},
    {"abort", tsc_cmd_abort, "abort a request or everything on a bench"},
    {"replay", tsc_cmd_replay, "replay earthquake records through the daemon, with a report"},
#endif
};
enum { TSC__NCOMMANDS = sizeof tsc__commands / sizeof tsc__commands[0] };

static int tsc__usage(FILE *f) {
  int bad = fputs("usage: trishake COMMAND [OPTIONS]\n"
                  "       trishake help COMMAND | --help | --version\n"
                  "\n"
                  "Commands:\n",
                  f) < 0;
  for (size_t i = 0; i < TSC__NCOMMANDS; i++)
    bad |= fprintf(f, "  %-10s %s\n", tsc__commands[i].name, tsc__commands[i].summary) < 0;
  bad |= fputs("\nExit status:\n", f) < 0;
  for (int st = 0; tsc_exit_description(st); st++)
    bad |= fprintf(f, "  %d  %s\n", st, tsc_exit_description(st)) < 0;
  return bad ? TSC_EXIT_ERROR : TSC_EXIT_OK;
}

static const tsc__command *tsc__find(const char *name) {
  for (size_t i = 0; i < TSC__NCOMMANDS; i++)
    if (strcmp(tsc__commands[i].name, name) == 0) return &tsc__commands[i];
  return NULL;
}

static int tsc__unknown(const char *name) {
  (void)fprintf(stderr, "trishake: unknown command '%s' (see trishake --help)\n", name);
  return TSC_EXIT_USAGE;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    (void)tsc__usage(stderr);
    return TSC_EXIT_USAGE;
  }
  const char *word = argv[1];
  if (strcmp(word, "--help") == 0 || strcmp(word, "-h") == 0) return tsc__usage(stdout);
  if (strcmp(word, "--version") == 0)
    return printf("trishake %s\n", TRISHAKE_VERSION) < 0 ? TSC_EXIT_ERROR : TSC_EXIT_OK;
  if (strcmp(word, "help") == 0) {
    if (argc < 3) return tsc__usage(stdout);
    const tsc__command *cmd = tsc__find(argv[2]);
    if (!cmd) return tsc__unknown(argv[2]);
    /* One help text per command: its own --help. */
    char help_flag[] = "--help";
    char *help_argv[] = {argv[2], help_flag, NULL};
    return cmd->run(2, help_argv);
  }
  const tsc__command *cmd = tsc__find(word);
  if (!cmd) return tsc__unknown(word);
  return cmd->run(argc - 1, argv + 1);
}
