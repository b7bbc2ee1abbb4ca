// trishake-fastdds: the trishake client commands on eProsima Fast DDS, an
// independent implementation of the wire contract (idl/) beside the Cyclone
// DDS client `trishake`, with the same options, output and exit statuses.
#include <cstdio>
#include <cstring>

#include <fastdds/dds/log/Log.hpp>

#include "commands.hpp"

#ifndef TRISHAKE_VERSION
#define TRISHAKE_VERSION "unknown"
#endif

namespace tsf {

namespace {

struct Command {
  const char *name;
  int (*run)(int argc, char **argv, StopSignal &stop);
  const char *summary;
};

const Command commands[] = {
    {"submit", cmd_submit, "send a profile to a trishake daemon and collect the result"},
    {"monitor", cmd_monitor, "follow a bench's state as the daemon publishes it"},
    {"status", cmd_status, "show the daemons and benches on the network"},
    {"abort", cmd_abort, "abort a request or everything on a bench"},
    {"bench", cmd_bench, "measure submit latency and predict throughput"},
};

int usage(std::FILE *f) {
  int bad = std::fprintf(f,
                         "usage: %s COMMAND [OPTIONS]\n"
                         "       %s help COMMAND | --help | --version\n"
                         "\n"
                         "Commands:\n",
                         program_name, program_name) < 0;
  for (const Command &c : commands)
    bad |= std::fprintf(f, "  %-10s %s\n", c.name, c.summary) < 0;
  bad |= std::fputs("\n"
                    "Exit status:\n"
                    "  0 ok, 1 I/O, DDS or internal error, 2 bad input (usage), 3 result\n"
                    "  written but a limit broken, 5 rejected by the server, 6 aborted or\n"
                    "  failed on the server, 7 timed out or server lost\n",
                    f) < 0;
  return bad ? TSC_EXIT_ERROR : TSC_EXIT_OK;
}

const Command *find(const char *name) {
  for (const Command &c : commands)
    if (std::strcmp(c.name, name) == 0)
      return &c;
  return nullptr;
}

int unknown(const char *name) {
  (void)std::fprintf(stderr, "%s: unknown command '%s' (see %s --help)\n", program_name, name,
                     program_name);
  return TSC_EXIT_USAGE;
}

} // namespace
} // namespace tsf

int main(int argc, char **argv) {
  using namespace tsf;
  if (argc < 2) {
    (void)usage(stderr);
    return TSC_EXIT_USAGE;
  }
  const char *word = argv[1];
  if (std::strcmp(word, "--help") == 0 || std::strcmp(word, "-h") == 0)
    return usage(stdout);
  if (std::strcmp(word, "--version") == 0)
    return std::printf("%s %s\n", program_name, TRISHAKE_VERSION) < 0 ? TSC_EXIT_ERROR
                                                                      : TSC_EXIT_OK;
  char help_flag[] = "--help";
  char *help_argv[] = {nullptr, help_flag, nullptr};
  if (std::strcmp(word, "help") == 0) {
    if (argc < 3)
      return usage(stdout);
    word = argv[2];
    help_argv[0] = argv[2];
    argc = 2;
    argv = help_argv;
  } else {
    argc -= 1;
    argv += 1;
  }
  const Command *cmd = find(word);
  if (!cmd)
    return unknown(word);
  // Before any Fast DDS thread exists, so that all of them inherit the
  // blocked SIGINT/SIGTERM (see StopSignal).
  StopSignal stop;
  const int status = cmd->run(argc, argv, stop);
  // Fast DDS logs from a thread of its own: let it finish its lines (an
  // XML profile error, say) before the process ends.
  eprosima::fastdds::dds::Log::Flush();
  return status;
}
