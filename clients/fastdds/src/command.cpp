#include <cstdio>
#include <new>

#include "commands.hpp"
#include "session.hpp"

namespace tsf {

int run_command(const CommandLine &cl, int argc, char **argv, NetOptions *net,
                const std::function<int(int id, const char *arg)> &option,
                const std::function<int()> &body) {
  opterr = 0; // our own one-line messages
  optind = 1;
  int c;
  while ((c = getopt_long(argc, argv, cl.short_options, cl.options, nullptr)) != -1) {
    int st = TSC_EXIT_OK;
    if (c == 'h')
      return std::fputs(cl.help, stdout) < 0 ? TSC_EXIT_ERROR : TSC_EXIT_OK;
    if (c == '?' || c == ':')
      return bad_option(cl.name, c, argv);
    if (net && (c == OPT_DOMAIN || c == OPT_BENCH || c == OPT_TIMEOUT || c == OPT_SECURE))
      st = net_option(cl.name, net, c, optarg);
    else
      st = option(c, optarg);
    if (st != TSC_EXIT_OK)
      return st;
  }
  if (optind < argc) {
    error(cl.name, "unexpected argument '%s'", argv[optind]);
    return TSC_EXIT_USAGE;
  }
  try {
    return body();
  } catch (const DdsError &e) {
    error(cl.name, "Fast DDS: %s", e.what());
  } catch (const std::bad_alloc &) {
    error(cl.name, "out of memory");
  }
  return TSC_EXIT_ERROR;
}

} // namespace tsf
