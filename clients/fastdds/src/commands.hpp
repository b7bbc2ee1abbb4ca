// The subcommands of trishake-fastdds. Each takes argv[0] = its name and
// returns a tsc_exit status; "--help" prints its help on stdout.
#ifndef TSF_COMMANDS_HPP
#define TSF_COMMANDS_HPP

#include <functional>

#include <getopt.h>

#include "cli.hpp"

namespace tsf {

int cmd_submit(int argc, char **argv, StopSignal &stop);
int cmd_monitor(int argc, char **argv, StopSignal &stop);
int cmd_status(int argc, char **argv, StopSignal &stop);
int cmd_abort(int argc, char **argv, StopSignal &stop);
int cmd_bench(int argc, char **argv, StopSignal &stop);

// What a subcommand's command line is made of.
struct CommandLine {
  const char *name;              // "submit"
  const char *help;              // its --help text
  const struct option *options;  // getopt_long's table, {nullptr, 0, nullptr, 0} last
  const char *short_options;     // getopt's, starting with ':' ("the caller reports")
};

// Parses argv (argv[0] = the subcommand): -h/--help prints cl.help and
// returns; --domain, --bench and --timeout go to *net; every other option
// to `option(id, optarg)`, which returns a tsc_exit and prints its own
// error. Unknown options, missing arguments and extra words are usage
// errors. Then runs `body`: a Fast DDS failure (DdsError) in it is reported
// as "<cmd>: Fast DDS: ..." and becomes TSC_EXIT_ERROR, the entities being
// gone by then (the Session's destructor ran during unwinding).
int run_command(const CommandLine &cl, int argc, char **argv, NetOptions *net,
                const std::function<int(int id, const char *arg)> &option,
                const std::function<int()> &body);

} // namespace tsf

#endif
