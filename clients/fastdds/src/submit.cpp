#include "submit.hpp"

#include <algorithm>
#include <cinttypes>
#include <vector>

#include "record.hpp"

namespace tsf {

namespace dds = eprosima::fastdds::dds;

static trishake::Axis wire_axis(const tsk_profile &p, int axis) {
  trishake::Axis a;
  a.offset(p.axis[axis].offset);
  std::vector<trishake::Harmonic> hs;
  for (size_t i = 0; i < p.axis[axis].n_harm; i++) {
    trishake::Harmonic h;
    h.amp(p.axis[axis].harm[i].amp);
    h.freq_hz(p.axis[axis].harm[i].freq_hz);
    h.phase_rad(p.axis[axis].harm[i].phase_rad);
    hs.push_back(h);
  }
  a.harmonics(std::move(hs));
  return a;
}

trishake::ProfileRequest make_request(const tsc_profile_view &view, trishake::Mode mode,
                                      const std::string &bench_id, const std::string &request_id,
                                      const Identity &who, const tsr_record *record) {
  trishake::ProfileRequest rq;
  rq.bench_id(bench_id);
  rq.request_id(request_id);
  rq.client_name(who.client_name());
  rq.mode(mode);
  rq.rate_hz(view.rate_hz);
  rq.duration_s(view.profile.duration_s);
  rq.ramp_s(view.profile.ramp_s);
  rq.theta(wire_axis(view.profile, TSK_AXIS_THETA));
  rq.x(wire_axis(view.profile, TSK_AXIS_X));
  rq.y(wire_axis(view.profile, TSK_AXIS_Y));
  // No record: its sequences stay empty and dt_s 0 ("no record").
  if (record)
    rq.record(wire_record(*record));
  rq.reply_partition(who.reply_partition());
  return rq;
}

Submitter::Submitter(Session &s, Identity &who)
    : session_(s), who_(who), servers_(s), status_(s.reader(Topic::status)),
      // Readers before the request writer: the daemon sends a prediction
      // only once its result writers have matched readers of the requesting
      // participant, and a status only reaches a reader that exists.
      command_(s.reader(Topic::command, who.reply_partition())),
      force_(s.reader(Topic::force, who.reply_partition())), state_(s.reader(Topic::bench_state)),
      request_(s.writer(Topic::request)),
      control_(s, who) {}

const trishake::ServerInfo *Submitter::connect(const std::string &bench_id,
                                               Clock::time_point deadline) {
  return servers_.wait_for(bench_id, deadline, [this] {
    return Session::matched(request_) > 0 && Session::matched(status_) > 0 &&
           Session::matched(command_) > 0 && Session::matched(force_) > 0 &&
           Session::matched(state_) > 0 && control_.matched();
  });
}

// Samples taken per topic between two looks at the stop flag and the
// deadline (some 20 ms of CSV rows): a reader holding a whole prediction
// (the daemon delivers faster than rows are printed) must not keep SIGINT
// waiting for seconds.
static constexpr uint64_t samples_per_pass = 8192;

// Takes the statuses and about samples_per_pass samples' worth of blocks of
// each topic into `results` and o->last_status (and the arrival of the
// first block into o). Returns false on a protocol error in the blocks;
// *more tells whether blocks may be left, *took whether any was taken.
bool Submitter::drain(const trishake::ProfileRequest &rq, Results *results, Outcome *o,
                      bool *more, bool *took) {
  std::optional<trishake::RequestStatus> *last = &o->last_status;
  trishake::RequestStatus st;
  while (take_next(status_, &st)) {
    // Someone else's request with the same id is answered on the same
    // instance: client_name says whose it is.
    if (st.bench_id() != rq.bench_id() || st.request_id() != rq.request_id() ||
        st.client_name() != who_.client_name())
      continue;
    // status_seq: a durable copy may arrive after a newer live status.
    if (!*last || st.status_seq() > (*last)->status_seq() || st.state() == trishake::REQ_REJECTED)
      *last = st;
  }
  uint64_t commands = 0, forces = 0; // samples taken
  trishake::CommandBlock cb;
  while (commands < samples_per_pass && take_next(command_, &cb)) {
    // Taken, before any work on it: what bench-server times for Cyclone.
    if (o->first_block_at == Clock::time_point{} && cb.request_id() == rq.request_id() &&
        cb.bench_id() == rq.bench_id())
      o->first_block_at = Clock::now();
    commands += cb.hdr().count() + 1; // + 1: empty blocks count too
    if (!results->add(std::move(cb)))
      return false;
  }
  trishake::ForceBlock fb;
  while (forces < samples_per_pass && take_next(force_, &fb)) {
    forces += fb.hdr().count() + 1;
    if (!results->add(std::move(fb)))
      return false;
  }
  *more = commands >= samples_per_pass || forces >= samples_per_pass;
  *took = commands + forces > 0;
  return true;
}

// Blocks may still be in flight when the final status arrives (they travel
// on other topics, from other writers); this long after the final status
// and after the last block taken they get to catch up. Counted from the
// last block too: the daemon may finish a large prediction seconds before
// this client has written the rows it already holds (seen: a 60 s, 10 kHz
// record, REQ_DONE 2 s before the CSV was written, reported as lost).
static constexpr double blocks_grace_s = TSC_BLOCKS_GRACE_S;

Outcome Submitter::run(const trishake::ProfileRequest &rq, tsc_sample_file *out, double timeout_s,
                       const Progress &progress) {
  Outcome o;
  Results results(rq.bench_id(), rq.request_id(), rq.rate_hz(), out);
  const std::optional<trishake::RequestStatus> &last = o.last_status;
  // Fast DDS's write takes a void *; it does not change the sample.
  check(request_->write(const_cast<trishake::ProfileRequest *>(&rq), dds::HANDLE_NIL),
        "DataWriter::write(ProfileRequest)");
  o.written_at = Clock::now();
  tsc_resend resend;
  tsc_resend_start(&resend, mono_s());
  uint32_t attempts = 0;
  Clock::time_point deadline = deadline_in(timeout_s), final_at{}, block_at{};
  auto next_alive_check = deadline_in(0.1);
  StateWatch watch(rq.bench_id());
  const trishake::ServerInfo *server = servers_.find(rq.bench_id()); // from connect()
  trishake::BenchState state;
  bool aborting = false;
  uint64_t shown_samples = 0;
  uint32_t shown_seq = 0;
  for (;;) {
    bool more = false, took = false;
    const bool ok = drain(rq, &results, &o, &more, &took);
    // Taken on every pass, not only at the checks: a reader left holding
    // data would keep the session's wait from sleeping.
    while (take_next(state_, &state))
      watch.note(state);
    const auto now = Clock::now();
    if (took)
      block_at = now;
    o.samples = results.samples_written();
    o.complete = results.complete();
    if (progress && (o.samples != shown_samples || (last && last->status_seq() != shown_seq))) {
      shown_samples = o.samples;
      shown_seq = last ? last->status_seq() : 0;
      progress(o.samples, last ? &*last : nullptr);
    }
    if (!ok) {
      o.exit_status = TSC_EXIT_ERROR;
      o.message = results.problem();
      return o;
    }
    const bool final = last && is_terminal(last->state());
    if (final && final_at == Clock::time_point{})
      final_at = now;
    const bool done = final && last->state() == trishake::REQ_DONE;
    const bool grace_over = final && now - std::max(final_at, block_at) >
                                         std::chrono::duration<double>(blocks_grace_s);
    if (final && aborting && done && !results.complete()) {
      // Interrupted after the daemon had sent everything: stop printing
      // rows now rather than when the last one is written.
      o.done_at = now;
      o.exit_status = TSC_EXIT_ABORTED;
      o.message = "interrupted while the results were being written";
      return o;
    }
    // An aborted run ramps down to rest and its blocks say so to the end:
    // complete, though not done, and worth the grace to collect. The rest of
    // a prediction that did not finish is of no use to anyone.
    const bool rest_wanted = done || rq.mode() == trishake::MODE_RUN;
    if (final && (last->state() == trishake::REQ_REJECTED || results.complete() || grace_over ||
                  !rest_wanted)) {
      // A done request whose blocks stopped short is lost data.
      o.done_at = now;
      if (last->state() == trishake::REQ_REJECTED)
        o.exit_status = TSC_EXIT_REJECTED;
      else if (!done)
        o.exit_status = TSC_EXIT_ABORTED;
      else if (!results.complete()) {
        o.exit_status = TSC_EXIT_ERROR;
        o.message = format("request done, but blocks from sample %" PRIu64 " on never arrived",
                           results.samples_written());
      } else {
        o.exit_status = last->summary().violations().empty() ? TSC_EXIT_OK : TSC_EXIT_LIMIT;
      }
      return o;
    }
    // A repeat that times out (the first copy still unacknowledged) is
    // tried again at the next interval.
    if (!last && !aborting && tsc_resend_due(&resend, mono_s())) {
      trishake::ProfileRequest again = rq;
      again.attempt(++attempts);
      (void)request_->write(&again, dds::HANDLE_NIL);
    }
    if (session_.stop_requested() && !aborting) {
      // The bench must not go on moving for a client that is gone: abort,
      // then wait (bounded) for the daemon to say it stopped.
      aborting = true;
      (void)control_.send_abort(rq.bench_id(), rq.request_id());
      deadline = std::min(deadline, deadline_in(5.0));
    }
    if (now >= deadline) {
      o.exit_status = aborting ? TSC_EXIT_ABORTED : TSC_EXIT_TIMEOUT;
      o.message = aborting ? "interrupted; the daemon did not confirm the abort"
                           : format("no complete answer within %g s (%" PRIu64 " samples received)",
                                    timeout_s, results.samples_written());
      return o;
    }
    if (now >= next_alive_check) {
      next_alive_check = deadline_in(0.1);
      const bool silent = watch.gone(server);
      if (silent || Session::matched(status_) == 0) {
        o.exit_status = TSC_EXIT_TIMEOUT;
        o.message = "the server of bench \"" + rq.bench_id() + "\" went away" +
                    (silent ? " (its bench state stopped: it died or stopped)" : "");
        return o;
      }
    }
    if (!more)
      session_.wait(deadline);
  }
}

} // namespace tsf
