// One Fast DDS participant with the topics, publishers, subscribers, readers
// and writers a command needs, and the bounded waits on them. Owns every
// entity: the destructor detaches the wait conditions, deletes the
// contained entities and the participant. Every Fast DDS call's result is
// checked; a failure throws DdsError naming the call.
#ifndef TSF_SESSION_HPP
#define TSF_SESSION_HPP

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "cli.hpp"
#include "wire.hpp"

namespace tsf {

using Clock = std::chrono::steady_clock;

class DdsError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Throws DdsError("<what>: <return code>") unless rc is RETCODE_OK.
void check(const eprosima::fastrtps::types::ReturnCode_t &rc, const char *what);

// Seconds from now as a deadline; negative or huge values are clamped.
Clock::time_point deadline_in(double seconds);
double seconds_since(Clock::time_point t);

class Session {
public:
  // A participant on `domain_id`, its QoS from the Fast DDS XML profile named
  // by $TRISHAKE_FASTDDS_PROFILE (default "trishake") when the profiles
  // loaded from $FASTRTPS_DEFAULT_PROFILES_FILE hold it, else Fast DDS's
  // default participant QoS (which an XML default profile may set).
  // With net.secure_dir, the participant is secure (DDS Security builtin
  // plugins, credentials from that directory) and writes requests and
  // controls in the bench's partition (README.md, "Security").
  Session(const NetOptions &net, const std::string &participant_name, StopSignal &stop);
  ~Session();
  Session(const Session &) = delete;
  Session &operator=(const Session &) = delete;

  // In the default partition. The first writer starts the thread that
  // asserts the participant's liveliness every assert_ms (wire.hpp).
  eprosima::fastdds::dds::DataWriter *writer(Topic t);
  // In the default partition, and in `partition` too when it is not empty.
  eprosima::fastdds::dds::DataReader *reader(Topic t, const std::string &partition = "");

  // How many remote endpoints match (current count).
  static int32_t matched(eprosima::fastdds::dds::DataReader *r);
  static int32_t matched(eprosima::fastdds::dds::DataWriter *w);

  // Sleeps until a reader made by this session has data, a stop signal, the
  // deadline, or at most max_wait (a safety net: the caller polls its readers
  // after every return, so a missed wake-up costs latency, never a hang).
  // Once a stop has been signalled it wakes for it only once: a command may
  // go on waiting, bounded, for the daemon to confirm an abort.
  void wait(Clock::time_point deadline,
            std::chrono::milliseconds max_wait = std::chrono::milliseconds(100));

  bool stop_requested() const { return stop_.requested(); }

  // This participant's GUID prefix in hex (for messages about the secure
  // handshake order).
  std::string guid_prefix() const;

  // What to add to a "no server answered" message: empty when not secure;
  // secure, the one handshake order Fast DDS 2.9.1 and Cyclone DDS 0.10.2
  // complete (README.md, "Security"), with this participant's GUID.
  std::string no_server_hint() const;

private:
  eprosima::fastdds::dds::Topic *topic(Topic t);
  eprosima::fastdds::dds::Subscriber *subscriber(const std::string &partition);

  StopSignal &stop_;
  eprosima::fastdds::dds::DomainParticipant *participant_ = nullptr;
  eprosima::fastdds::dds::Publisher *publisher_ = nullptr;
  std::map<Topic, eprosima::fastdds::dds::Topic *> topics_;
  std::map<std::string, eprosima::fastdds::dds::Subscriber *> subscribers_;
  std::vector<eprosima::fastdds::dds::Condition *> attached_;
  bool guard_attached_ = false;
  bool secure_ = false;
  eprosima::fastdds::dds::WaitSet waitset_;
  // The liveliness thread, and how the destructor stops it.
  std::thread asserter_;
  std::mutex asserter_lock_;
  std::condition_variable asserter_wake_;
  bool asserter_stop_ = false;
};

// Takes the next sample with valid data (skipping dispose/unregister
// notices) into `out`. Returns false when there is none; throws on error.
template <class T>
bool take_next(eprosima::fastdds::dds::DataReader *r, T *out,
               eprosima::fastdds::dds::SampleInfo *info = nullptr) {
  eprosima::fastdds::dds::SampleInfo local;
  eprosima::fastdds::dds::SampleInfo *si = info ? info : &local;
  for (;;) {
    auto rc = r->take_next_sample(out, si);
    if (rc == eprosima::fastrtps::types::ReturnCode_t::RETCODE_NO_DATA)
      return false;
    check(rc, "DataReader::take_next_sample");
    if (si->valid_data)
      return true;
  }
}

} // namespace tsf

#endif
