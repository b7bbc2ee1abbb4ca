#include "session.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#include <unistd.h>

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace tsf {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

static const char *retcode_name(const ReturnCode_t &rc) {
  static const char *const names[] = {
      "RETCODE_OK",           "RETCODE_ERROR",            "RETCODE_UNSUPPORTED",
      "RETCODE_BAD_PARAMETER", "RETCODE_PRECONDITION_NOT_MET", "RETCODE_OUT_OF_RESOURCES",
      "RETCODE_NOT_ENABLED",  "RETCODE_IMMUTABLE_POLICY", "RETCODE_INCONSISTENT_POLICY",
      "RETCODE_ALREADY_DELETED", "RETCODE_TIMEOUT",       "RETCODE_NO_DATA",
      "RETCODE_ILLEGAL_OPERATION", "RETCODE_NOT_ALLOWED_BY_SECURITY"};
  const uint32_t v = rc();
  return v < sizeof names / sizeof names[0] ? names[v] : "RETCODE_?";
}

void check(const ReturnCode_t &rc, const char *what) {
  if (rc != ReturnCode_t::RETCODE_OK)
    throw DdsError(std::string(what) + ": " + retcode_name(rc));
}

// For the calls of a teardown, which must not throw: reported, and the
// teardown goes on (the process ends anyway).
static void report(const ReturnCode_t &rc, const char *what) {
  if (rc != ReturnCode_t::RETCODE_OK)
    error("shutdown", "%s: %s", what, retcode_name(rc));
}

// Fast DDS returns null pointers where it fails to create an entity.
template <class T> static T *created(T *p, const std::string &what) {
  if (!p)
    throw DdsError(what + " failed");
  return p;
}

Clock::time_point deadline_in(double seconds) {
  // A year is "forever" here and keeps the arithmetic far from overflow.
  const double s = std::min(std::max(seconds, 0.0), 365.0 * 86400.0);
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The standard DDS Security properties of Fast DDS's builtin plugins, the
// files as tools/trishake-make-pki lays them out (Fast DDS wants file://
// URIs with an absolute path).
static void add_security(dds::DomainParticipantQos &q, const std::string &dir) {
  char abs[PATH_MAX];
  if (!realpath(dir.c_str(), abs))
    throw DdsError("--secure " + dir + ": " + std::strerror(errno));
  static const char *const files[][2] = {
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", "identity_ca.pem"},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", "cert.pem"},
      {"dds.sec.auth.builtin.PKI-DH.private_key", "key.pem"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", "permissions_ca.pem"},
      {"dds.sec.access.builtin.Access-Permissions.governance", "governance.p7s"},
      {"dds.sec.access.builtin.Access-Permissions.permissions", "permissions.p7s"},
  };
  auto &props = q.properties().properties();
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  for (const auto &f : files) {
    const std::string path = std::string(abs) + "/" + f[1];
    if (access(path.c_str(), R_OK) != 0)
      throw DdsError("--secure: " + path + ": " + std::strerror(errno));
    props.emplace_back(f[0], "file://" + path);
  }
}

static dds::DomainParticipantQos participant_qos(const std::string &name) {
  dds::DomainParticipantFactory *f = dds::DomainParticipantFactory::get_instance();
  // Reads $FASTRTPS_DEFAULT_PROFILES_FILE (and ./DEFAULT_FASTRTPS_PROFILES.xml).
  // Fast DDS 2.9 returns OK for a missing or broken file too (it logs the
  // XML error on stderr): the profile lookup below is what tells.
  check(f->load_profiles(), "DomainParticipantFactory::load_profiles");
  const char *env = std::getenv("TRISHAKE_FASTDDS_PROFILE");
  const std::string profile = env && *env ? env : "trishake";
  dds::DomainParticipantQos q;
  if (f->get_participant_qos_from_profile(profile, q) != ReturnCode_t::RETCODE_OK) {
    if (env && *env)
      throw DdsError("no Fast DDS participant profile '" + profile +
                     "' in the XML profiles (FASTRTPS_DEFAULT_PROFILES_FILE)");
    // No trishake profile: whatever the site made its default.
    q = f->get_default_participant_qos();
  }
  q.name(name.c_str());
  return q;
}

Session::Session(const NetOptions &net, const std::string &participant_name, StopSignal &stop)
    : stop_(stop) {
  dds::DomainParticipantFactory *f = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos pq = participant_qos(participant_name);
  dds::PublisherQos wq = dds::PUBLISHER_QOS_DEFAULT;
  if (!net.secure_dir.empty()) {
    add_security(pq, net.secure_dir);
    secure_ = true;
    wq.partition().push_back((bench_partition_prefix + net.bench_id).c_str());
  }
  participant_ = f->create_participant(net.domain_id, pq);
  if (!participant_ && !net.secure_dir.empty())
    throw DdsError("--secure " + net.secure_dir +
                   ": the DDS Security plugins refused these credentials (Fast DDS's log "
                   "above says why)");
  participant_ = created(participant_, "DomainParticipantFactory::create_participant");
  try {
    publisher_ = created(participant_->create_publisher(wq), "DomainParticipant::create_publisher");
    check(waitset_.attach_condition(stop_.guard()), "WaitSet::attach_condition(guard)");
    guard_attached_ = true;
  } catch (...) {
    report(participant_->delete_contained_entities(), "DomainParticipant::delete_contained_entities");
    report(f->delete_participant(participant_), "DomainParticipantFactory::delete_participant");
    throw;
  }
}

Session::~Session() {
  if (asserter_.joinable()) {
    {
      std::lock_guard<std::mutex> g(asserter_lock_);
      asserter_stop_ = true;
    }
    asserter_wake_.notify_all();
    asserter_.join();
  }
  // Conditions first: a StatusCondition belongs to its reader and goes
  // with it.
  for (dds::Condition *c : attached_)
    report(waitset_.detach_condition(*c), "WaitSet::detach_condition");
  if (guard_attached_)
    report(waitset_.detach_condition(stop_.guard()), "WaitSet::detach_condition(guard)");
  report(participant_->delete_contained_entities(), "DomainParticipant::delete_contained_entities");
  report(dds::DomainParticipantFactory::get_instance()->delete_participant(participant_),
         "DomainParticipantFactory::delete_participant");
}

std::string Session::guid_prefix() const {
  std::string hex;
  for (auto b : participant_->guid().guidPrefix.value)
    hex += format("%02x", static_cast<unsigned>(b));
  return hex;
}

std::string Session::no_server_hint() const {
  if (!secure_)
    return "";
  return "; secure, a Cyclone daemon authenticates a Fast DDS client only when the daemon's "
         "participant GUID is the lower (it starts the handshake; the other way Cyclone logs "
         "'Begin handshake reply failed'): this client's GUID is " +
         guid_prefix() +
         ", the daemon logs its own at start; trishake-make-pki gives daemons the lowest";
}

dds::Topic *Session::topic(Topic t) {
  auto it = topics_.find(t);
  if (it != topics_.end())
    return it->second;
  dds::TypeSupport type = topic_type(t);
  check(type.register_type(participant_), "TypeSupport::register_type");
  dds::Topic *tp = created(participant_->create_topic(topic_name(t), type.get_type_name(),
                                                      dds::TOPIC_QOS_DEFAULT),
                           std::string("create_topic ") + topic_name(t));
  topics_[t] = tp;
  return tp;
}

dds::Subscriber *Session::subscriber(const std::string &partition) {
  auto it = subscribers_.find(partition);
  if (it != subscribers_.end())
    return it->second;
  dds::Subscriber *s = created(participant_->create_subscriber(subscriber_qos(partition)),
                               "DomainParticipant::create_subscriber");
  subscribers_[partition] = s;
  return s;
}

dds::DataWriter *Session::writer(Topic t) {
  dds::DataWriter *w = created(publisher_->create_datawriter(topic(t), writer_qos(t)),
                               std::string("create_datawriter ") + topic_name(t));
  if (!asserter_.joinable()) {
    // A thread of this process, not Fast DDS's: the daemon sees a client
    // that hangs as lost too, as it does the Cyclone clients.
    asserter_ = std::thread([this] {
      std::unique_lock<std::mutex> g(asserter_lock_);
      while (!asserter_stop_) {
        report(participant_->assert_liveliness(), "DomainParticipant::assert_liveliness");
        asserter_wake_.wait_for(g, std::chrono::milliseconds(assert_ms));
      }
    });
  }
  return w;
}

dds::DataReader *Session::reader(Topic t, const std::string &partition) {
  dds::DataReader *r = created(subscriber(partition)->create_datareader(topic(t), reader_qos(t)),
                               std::string("create_datareader ") + topic_name(t));
  dds::StatusCondition &c = r->get_statuscondition();
  check(c.set_enabled_statuses(dds::StatusMask::data_available()),
        "StatusCondition::set_enabled_statuses");
  check(waitset_.attach_condition(c), "WaitSet::attach_condition");
  attached_.push_back(&c);
  return r;
}

int32_t Session::matched(dds::DataReader *r) {
  dds::SubscriptionMatchedStatus st;
  check(r->get_subscription_matched_status(st), "DataReader::get_subscription_matched_status");
  return st.current_count;
}

int32_t Session::matched(dds::DataWriter *w) {
  dds::PublicationMatchedStatus st;
  check(w->get_publication_matched_status(st), "DataWriter::get_publication_matched_status");
  return st.current_count;
}

void Session::wait(Clock::time_point deadline, std::chrono::milliseconds max_wait) {
  const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now());
  const auto ns = std::max(std::chrono::nanoseconds(0),
                           std::min(left, std::chrono::nanoseconds(max_wait)));
  if (ns.count() == 0)
    return;
  if (guard_attached_ && stop_.requested()) {
    // The guard stays triggered: left attached, every wait would return at
    // once and a bounded wait after the stop would spin.
    check(waitset_.detach_condition(stop_.guard()), "WaitSet::detach_condition(guard)");
    guard_attached_ = false;
    return;
  }
  dds::ConditionSeq active;
  const auto secs = std::chrono::duration_cast<std::chrono::seconds>(ns);
  const eprosima::fastrtps::Duration_t timeout(static_cast<int32_t>(secs.count()),
                                               static_cast<uint32_t>((ns - secs).count()));
  ReturnCode_t rc = waitset_.wait(active, timeout);
  if (rc != ReturnCode_t::RETCODE_TIMEOUT)
    check(rc, "WaitSet::wait");
}

} // namespace tsf
