#include "blocks.hpp"

#include <cstring>
#include <utility>

#include "trishake/client.h"

namespace tsf {

Results::Results(std::string bench_id, std::string request_id, double rate_hz,
                 tsc_sample_file *out)
    : bench_id_(std::move(bench_id)), request_id_(std::move(request_id)), rate_hz_(rate_hz),
      out_(out) {}

bool Results::fail(const std::string &why) {
  if (problem_.empty())
    problem_ = why;
  return false;
}

// One writer per request and topic, reliable: each topic's blocks come
// 0, 1, 2, ...; anything else means a block was lost (a shared KEEP_LAST
// writer overran us) or the stream is not what it claims.
bool Results::in_sequence(const trishake::BlockHeader &h, int64_t *last_seq, const char *topic) {
  if (complete_)
    return fail(std::string(topic) + " block " + std::to_string(h.block_seq()) +
                " after the last block");
  if (static_cast<int64_t>(h.block_seq()) != *last_seq + 1)
    return fail(std::string(topic) + " block " + std::to_string(h.block_seq()) + " arrived after " +
                std::to_string(*last_seq) + ": blocks were lost");
  *last_seq = h.block_seq();
  return true;
}

// One half of a block (CommandBlock or ForceBlock): checked, kept until the
// other half is here too.
template <class Block>
bool Results::add_half(Block &&b, std::map<uint32_t, Block> *pending, int64_t *last_seq,
                       const char *topic) {
  if (b.bench_id() != bench_id_ || b.request_id() != request_id_)
    return true;
  if (!in_sequence(b.hdr(), last_seq, topic))
    return false;
  const uint32_t seq = b.hdr().block_seq();
  pending->emplace(seq, std::move(b));
  return flush();
}

bool Results::add(trishake::CommandBlock &&b) {
  return add_half(std::move(b), &commands_, &last_command_seq_, "CommandBlock");
}

bool Results::add(trishake::ForceBlock &&b) {
  return add_half(std::move(b), &forces_, &last_force_seq_, "ForceBlock");
}

static bool same_header(const trishake::BlockHeader &a, const trishake::BlockHeader &b) {
  return a.block_seq() == b.block_seq() && a.last() == b.last() &&
         a.first_sample() == b.first_sample() && a.count() == b.count() &&
         a.request_id() == b.request_id();
}

// Writes every block whose two halves are both here, in block order.
bool Results::flush() {
  for (;;) {
    auto c = commands_.find(next_seq_);
    auto f = forces_.find(next_seq_);
    if (c == commands_.end() || f == forces_.end())
      return true;
    const trishake::CommandBlock &cmd = c->second;
    const trishake::ForceBlock &force = f->second;
    const trishake::BlockHeader &h = cmd.hdr();
    const size_t n = h.count(), n3 = 3 * n;
    const std::string where = "block " + std::to_string(h.block_seq()) + " of " + request_id_;
    if (!same_header(h, force.hdr()))
      return fail(where + ": CommandBlock and ForceBlock headers differ");
    if (cmd.pose().size() != n3 || cmd.rho_m().size() != n3 || cmd.rhodot_mps().size() != n3 ||
        cmd.rhoddot_mps2().size() != n3 || force.tau_N().size() != n3)
      return fail(where + ": sequence lengths are not 3 * count");
    if (h.first_sample() != samples_written_)
      return fail(where + ": starts at sample " + std::to_string(h.first_sample()) +
                  ", expected " + std::to_string(samples_written_));

    rows_.resize(n);
    for (size_t i = 0; i < n; i++) {
      tsk_sample &s = rows_[i];
      std::memset(&s, 0, sizeof s);
      s.t_s = static_cast<double>(h.first_sample() + i) / rate_hz_;
      for (size_t j = 0; j < 3; j++) {
        s.p[j] = cmd.pose()[3 * i + j];
        s.rho_m[j] = cmd.rho_m()[3 * i + j];
        s.rhodot_mps[j] = cmd.rhodot_mps()[3 * i + j];
        s.rhoddot_mps2[j] = cmd.rhoddot_mps2()[3 * i + j];
        s.tau_N[j] = force.tau_N()[3 * i + j];
      }
    }
    if (out_ && tsc_sample_file_write(out_, rows_.data(), n) != 0) {
      write_failed_ = true;
      return fail("writing the CSV failed");
    }
    samples_written_ += n;
    complete_ = h.last();
    commands_.erase(c);
    forces_.erase(f);
    next_seq_++;
  }
}

} // namespace tsf
