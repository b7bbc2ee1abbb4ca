// Who this process is on the wire, and aborting requests through the
// daemon's Control topic.
#ifndef TSF_CONTROL_HPP
#define TSF_CONTROL_HPP

#include <cstdint>
#include <optional>
#include <string>

#include "session.hpp"

namespace tsf {

// A client name for the daemon's logs (`kind` "fastdds-submit" ->
// "trishake-fastdds-submit@host:pid"), a reply partition of its own, and
// request and control ids unique across hosts, processes and requests. The
// C client's conventions (clients/dds/src/session.c), so that the daemon's
// log reads the same for both.
class Identity {
public:
  explicit Identity(const char *kind);
  const std::string &client_name() const { return client_name_; }
  const std::string &reply_partition() const { return reply_partition_; }
  // "<host>-<pid>-<n>-<time>"
  std::string next_id();

private:
  std::string host_, client_name_, reply_partition_;
  uint64_t counter_ = 0;
};

class Controller {
public:
  // The control writer and the (transient-local) reply reader.
  Controller(Session &s, Identity &who);

  // True once the daemon's control reader and reply writer match ours.
  bool matched() const;
  // Writes an abort of request_id ("": everything) on bench_id; returns the
  // control id its reply will carry.
  std::string send_abort(const std::string &bench_id, const std::string &request_id);
  // The daemon's reply to control_id, waiting until the deadline (the reply
  // is durable, so it is not lost if it is written before we look).
  std::optional<trishake::ControlReply> wait_reply(const std::string &control_id,
                                                   Clock::time_point deadline);

private:
  Session &session_;
  Identity &who_;
  eprosima::fastdds::dds::DataWriter *control_;
  eprosima::fastdds::dds::DataReader *reply_;
};

} // namespace tsf

#endif
