// The results of one request: CommandBlock and ForceBlock arrive on two
// topics, each in order; a block becomes CSV rows once both halves are
// here. Gaps, mismatched halves and blocks out of place are errors (the
// file would otherwise silently differ from `trishake predict`).
#ifndef TSF_BLOCKS_HPP
#define TSF_BLOCKS_HPP

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "trishake.h"
#include "trishake/client.h"
#include "trishake/model.h"

namespace tsf {

class Results {
public:
  // Rows go to `out` (may be null: count only, for the benchmark), through
  // the sample file's writer as `trishake submit` writes them. t_s of row i
  // of a block is (first_sample + i) / rate_hz, in double, exactly as
  // tsk_predict_block computes it, so the CSV equals a local prediction's.
  Results(std::string bench_id, std::string request_id, double rate_hz, tsc_sample_file *out);

  // Each returns false on a protocol error (see problem()); blocks of other
  // requests are ignored (true).
  bool add(trishake::CommandBlock &&b);
  bool add(trishake::ForceBlock &&b);

  bool complete() const { return complete_; }
  uint64_t samples_written() const { return samples_written_; }
  const std::string &problem() const { return problem_; }
  // The CSV stream failed (errno is set): not a protocol problem.
  bool write_failed() const { return write_failed_; }

private:
  template <class Block>
  bool add_half(Block &&b, std::map<uint32_t, Block> *pending, int64_t *last_seq,
                const char *topic);
  bool in_sequence(const trishake::BlockHeader &h, int64_t *last_seq, const char *topic);
  bool flush();
  bool fail(const std::string &why);

  std::string bench_id_, request_id_;
  double rate_hz_;
  tsc_sample_file *out_;
  std::map<uint32_t, trishake::CommandBlock> commands_;
  std::map<uint32_t, trishake::ForceBlock> forces_;
  int64_t last_command_seq_ = -1, last_force_seq_ = -1;
  uint32_t next_seq_ = 0;
  uint64_t samples_written_ = 0;
  bool complete_ = false, write_failed_ = false;
  std::string problem_;
  std::vector<tsk_sample> rows_;
};

} // namespace tsf

#endif
