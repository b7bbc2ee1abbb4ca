// Submitting profile requests and collecting their results: the exchange
// `submit` makes once and `bench` makes many times over one participant.
#ifndef TSF_SUBMIT_HPP
#define TSF_SUBMIT_HPP

#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

#include "blocks.hpp"
#include "control.hpp"
#include "servers.hpp"
#include "session.hpp"
#include "trishake/client.h"
#include "trishake/records.h"

namespace tsf {

// A request for `view` (the profile options of a command line: its
// harmonics, duration and ramp; not its motion source) and, when given, the
// samples of `record` as ProfileRequest.record (the daemon builds the same
// spline from them as the view's source was built from).
trishake::ProfileRequest make_request(const tsc_profile_view &view, trishake::Mode mode,
                                      const std::string &bench_id, const std::string &request_id,
                                      const Identity &who, const tsr_record *record = nullptr);

// How one request ended.
struct Outcome {
  int exit_status = TSC_EXIT_ERROR; // a tsc_exit
  std::string message;              // why, for a person (empty when done)
  std::optional<trishake::RequestStatus> last_status;
  uint64_t samples = 0;
  bool complete = false;            // every block arrived, the last one too
  Clock::time_point written_at{}, first_block_at{}, done_at{};
};

class Submitter {
public:
  // Creates the readers (ServerInfo, statuses, results in `who`'s reply
  // partition, BenchState to know the daemon is alive), then the request
  // writer and the control endpoints.
  Submitter(Session &s, Identity &who);

  // Waits (until the deadline) for the ServerInfo of bench_id's daemon and
  // for its request reader, status writer, shared result writers, bench
  // state writer and control endpoints to match ours: a volatile request written before the
  // daemon's reader matched would be lost. Returns the daemon's description,
  // or null on timeout or stop.
  const trishake::ServerInfo *connect(const std::string &bench_id, Clock::time_point deadline);

  // Called when samples or a status arrived (status may be null).
  using Progress = std::function<void(uint64_t samples, const trishake::RequestStatus *status)>;

  // Writes `rq` and follows it to its end, writing the CSV rows to `out`
  // (null: count only), until its last block and a final status, or
  // `timeout_s` after writing it. On a stop signal the request is aborted on
  // the daemon (so a run does not go on without its client) and the outcome
  // is TSC_EXIT_ABORTED.
  Outcome run(const trishake::ProfileRequest &rq, tsc_sample_file *out, double timeout_s,
              const Progress &progress = nullptr);

private:
  bool drain(const trishake::ProfileRequest &rq, Results *results, Outcome *o, bool *more,
             bool *took);

  Session &session_;
  Identity &who_;
  Servers servers_;
  eprosima::fastdds::dds::DataReader *status_, *command_, *force_, *state_;
  eprosima::fastdds::dds::DataWriter *request_;
  Controller control_;
};

} // namespace tsf

#endif
