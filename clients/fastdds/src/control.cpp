#include "control.hpp"

#include <cinttypes>
#include <cstdio>
#include <ctime>

#include <unistd.h>

namespace tsf {

namespace dds = eprosima::fastdds::dds;

Identity::Identity(const char *kind) {
  char host[64] = "";
  if (gethostname(host, sizeof host - 1) != 0 || !host[0])
    (void)std::snprintf(host, sizeof host, "host");
  host[sizeof host - 1] = '\0';
  host_ = host;
  client_name_ = std::string("trishake-") + kind + "@" + host_ + ":" +
                 std::to_string(static_cast<long>(getpid()));
  reply_partition_ = reply_partition_prefix + next_id();
}

std::string Identity::next_id() {
  struct timespec ts;
  (void)clock_gettime(CLOCK_REALTIME, &ts);
  // Time and pid make it unique across processes; the counter within one.
  char id[128];
  (void)std::snprintf(id, sizeof id, "%s-%ld-%" PRIu64 "-%lx%05lx", host_.c_str(),
                      static_cast<long>(getpid()), ++counter_,
                      static_cast<unsigned long>(ts.tv_sec) & 0xfffffffful,
                      static_cast<unsigned long>(ts.tv_nsec / 10000) & 0xffffful);
  return id;
}

Controller::Controller(Session &s, Identity &who)
    : session_(s), who_(who), control_(s.writer(Topic::control)),
      reply_(s.reader(Topic::control_reply)) {}

bool Controller::matched() const {
  return Session::matched(control_) > 0 && Session::matched(reply_) > 0;
}

std::string Controller::send_abort(const std::string &bench_id, const std::string &request_id) {
  trishake::Control c;
  const std::string id = who_.next_id();
  c.bench_id(bench_id);
  c.control_id(id);
  c.client_name(who_.client_name());
  c.op(request_id.empty() ? trishake::CONTROL_ABORT_ALL : trishake::CONTROL_ABORT_REQUEST);
  c.request_id(request_id);
  check(control_->write(&c, dds::HANDLE_NIL), "DataWriter::write(Control)");
  return id;
}

std::optional<trishake::ControlReply> Controller::wait_reply(const std::string &control_id,
                                                             Clock::time_point deadline) {
  for (;;) {
    trishake::ControlReply r;
    while (take_next(reply_, &r))
      if (r.control_id() == control_id)
        return r;
    if (Clock::now() >= deadline)
      return std::nullopt;
    session_.wait(deadline);
  }
}

} // namespace tsf
