// trishake-fastdds bench: what a Fast DDS client gets from a running daemon,
// measured as server/bench/bench_server.c measures the Cyclone client (same
// profile, same warm-up, same percentile, rows counted, not printed), so
// that clients/fastdds/bench.sh can put the two side by side. Latency: a
// ProfileRequest written -> its first CommandBlock taken, over short
// predictions one after the other. Throughput: samples per second of one
// long prediction, request written -> last block taken.
#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <vector>

#include "commands.hpp"
#include "submit.hpp"

namespace tsf {

static const char *const bench_cmd = "bench";

enum {
  OPT_REQUESTS = OPT_FIRST_FREE,
  OPT_LATENCY_DURATION,
  OPT_LATENCY_RATE,
  OPT_THROUGHPUT_DURATION,
  OPT_THROUGHPUT_RATE,
};

static const char bench_help[] =
    "usage: trishake-fastdds bench [--domain N] [--bench ID] [--secure DIR] [--requests N]\n"
    "                              [--latency-duration S] [--latency-rate HZ]\n"
    "                              [--throughput-duration S] [--throughput-rate HZ]\n"
    "                              [--timeout S]\n"
    "\n"
    "Measures this client against a running daemon, in predict mode with the paper-1\n"
    "profile, rows reassembled and converted as submit does but not printed:\n"
    "  fastdds_first_block_latency_us_p50 / _p99: ProfileRequest written -> its first\n"
    "      CommandBlock taken, over --requests predictions (default 50, after 5 not\n"
    "      counted) of --latency-duration (1 s) at --latency-rate (1000 Hz)\n"
    "  fastdds_predict_samples_per_s: one prediction of --throughput-duration (60 s)\n"
    "      at --throughput-rate (10000 Hz), request written -> last block taken\n"
    "--requests 0 or --throughput-duration 0 skips that part. The Cyclone client's\n"
    "figures: bench-server (clients/fastdds/bench.sh prints both).\n"
    "\n"
    "Exit status: 0 measured, 1 error, 2 bad input, 5/6/7 as submit.\n";

struct BenchOptions {
  NetOptions net;
  uint32_t requests = 50;
  double latency_duration_s = 1.0, latency_rate_hz = 1000.0;
  double throughput_duration_s = 60.0, throughput_rate_hz = 10000.0;
};

// Predictions before the measured ones: the first pays for discovery of the
// daemon's per-client writers and for cold caches.
static constexpr uint32_t warm_up_requests = 5;

// The percentile bench-server takes: sorted[(n - 1) * q], rounded down.
static double percentile(const std::vector<double> &sorted, double q) {
  return sorted[static_cast<size_t>(static_cast<double>(sorted.size() - 1) * q)];
}

// paper-1 at rate_hz for duration_s: the profile options' own parser, so
// that the benchmark measures what `submit --profile paper-1` sends.
class Paper1 {
public:
  Paper1(double duration_s, double rate_hz) {
    tsc_profile_args_init(&args_);
    char err[256];
    ok_ = tsc_profile_add_named(&args_, "paper-1", err, sizeof err) == TSC_EXIT_OK;
    args_.duration_s = duration_s;
    args_.rate_hz = rate_hz;
    ok_ = ok_ && tsc_profile_args_view(&args_, &view_, err, sizeof err) == TSC_EXIT_OK;
    if (!ok_)
      error(bench_cmd, "%s", err);
  }
  ~Paper1() { tsc_profile_args_free(&args_); }
  Paper1(const Paper1 &) = delete;
  Paper1 &operator=(const Paper1 &) = delete;
  bool ok() const { return ok_; }
  const tsc_profile_view &view() const { return view_; }

private:
  tsc_profile_args args_;
  tsc_profile_view view_{};
  bool ok_ = false;
};

static double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// One prediction; prints why and returns false when it did not complete.
static bool predict(Submitter &sub, Identity &who, const BenchOptions &o, const Paper1 &p,
                    Outcome *out) {
  const trishake::ProfileRequest rq =
      make_request(p.view(), trishake::MODE_PREDICT, o.net.bench_id, who.next_id(), who);
  *out = sub.run(rq, nullptr, o.net.timeout_s + p.view().profile.duration_s);
  if (out->exit_status == TSC_EXIT_OK || out->exit_status == TSC_EXIT_LIMIT)
    return true;
  error(bench_cmd, "%s: %s", rq.request_id().c_str(),
        out->message.empty() && out->last_status ? state_name(out->last_status->state())
                                                 : out->message.c_str());
  return false;
}

static int bench(const BenchOptions &o, StopSignal &stop) {
  Identity who("fastdds-bench");
  Session session(o.net, who.client_name(), stop);
  Submitter sub(session, who);
  if (!sub.connect(o.net.bench_id, deadline_in(o.net.timeout_s))) {
    error(bench_cmd, "no server for bench \"%s\" answered within %g s%s", o.net.bench_id.c_str(),
          o.net.timeout_s,
          session.no_server_hint().c_str());
    return TSC_EXIT_TIMEOUT;
  }
  if (o.requests > 0) {
    Paper1 p(o.latency_duration_s, o.latency_rate_hz);
    if (!p.ok())
      return TSC_EXIT_USAGE;
    std::vector<double> latency_us;
    for (uint32_t i = 0; i < o.requests + warm_up_requests; i++) {
      Outcome r;
      if (stop.requested())
        return TSC_EXIT_ABORTED;
      if (!predict(sub, who, o, p, &r))
        return r.exit_status;
      if (i >= warm_up_requests)
        latency_us.push_back(1e6 * seconds_between(r.written_at, r.first_block_at));
    }
    std::sort(latency_us.begin(), latency_us.end());
    (void)std::printf("fastdds_first_block_latency_us_p50: %.1f us\n", percentile(latency_us, 0.5));
    (void)std::printf("fastdds_first_block_latency_us_p99: %.1f us\n", percentile(latency_us, 0.99));
    (void)std::fflush(stdout);
  }
  if (o.throughput_duration_s > 0) {
    Paper1 p(o.throughput_duration_s, o.throughput_rate_hz);
    if (!p.ok())
      return TSC_EXIT_USAGE;
    Outcome r;
    if (!predict(sub, who, o, p, &r))
      return r.exit_status;
    const double t_s = seconds_between(r.written_at, r.done_at);
    (void)std::printf("fastdds_predict_samples_per_s: %.0f samples/s (%" PRIu64
                      " samples in %.2f s)\n",
                      static_cast<double>(r.samples) / t_s, r.samples, t_s);
  }
  return std::fflush(stdout) == 0 ? TSC_EXIT_OK : TSC_EXIT_ERROR;
}

// One option of bench's own.
static int bench_option(BenchOptions *o, int id, const char *arg) {
  bool ok = false;
  switch (id) {
  case OPT_REQUESTS:
    ok = parse_count(bench_cmd, "--requests", arg, 100000, &o->requests);
    break;
  case OPT_LATENCY_DURATION:
    ok = parse_seconds(bench_cmd, "--latency-duration", arg, 0.001, &o->latency_duration_s);
    break;
  case OPT_LATENCY_RATE:
    ok = parse_number(bench_cmd, "--latency-rate", arg, 1, "a rate in Hz", &o->latency_rate_hz);
    break;
  case OPT_THROUGHPUT_DURATION:
    ok = parse_seconds(bench_cmd, "--throughput-duration", arg, 0, &o->throughput_duration_s);
    break;
  case OPT_THROUGHPUT_RATE:
    ok = parse_number(bench_cmd, "--throughput-rate", arg, 1, "a rate in Hz",
                      &o->throughput_rate_hz);
    break;
  default:
    error(bench_cmd, "internal: option id %d", id);
  }
  return ok ? TSC_EXIT_OK : TSC_EXIT_USAGE;
}

int cmd_bench(int argc, char **argv, StopSignal &stop) {
  static const struct option opts[] = {
      TSF_NET_LONG_OPTIONS,
      {"timeout", required_argument, nullptr, OPT_TIMEOUT},
      {"requests", required_argument, nullptr, OPT_REQUESTS},
      {"latency-duration", required_argument, nullptr, OPT_LATENCY_DURATION},
      {"latency-rate", required_argument, nullptr, OPT_LATENCY_RATE},
      {"throughput-duration", required_argument, nullptr, OPT_THROUGHPUT_DURATION},
      {"throughput-rate", required_argument, nullptr, OPT_THROUGHPUT_RATE},
      {"help", no_argument, nullptr, 'h'},
      {nullptr, 0, nullptr, 0},
  };
  BenchOptions o;
  return run_command(
      {bench_cmd, bench_help, opts, ":h"}, argc, argv, &o.net,
      [&](int id, const char *arg) { return bench_option(&o, id, arg); },
      [&] { return bench(o, stop); });
}

} // namespace tsf
