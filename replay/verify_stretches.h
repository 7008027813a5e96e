// Verify in parallel (`medea verify --jobs N`): a log with snapshots (format 1.1) falls into
// stretches, from the start to its first snapshot, from each snapshot to the next, and from the
// last to the end. Each stretch is re-run from its snapshot (Simulation::Restore) and compared
// with the log's events of that stretch, on its own thread. The verdict is that of the serial
// verify: the first divergent event in log order, the same counts, and the same context, which a
// divergence found in a later stretch gets by checking the stretch before it again with it.
#pragma once

#include <cstdint>
#include <string>

#include "common/result.h"
#include "replay/verify.h"

namespace medea {

struct ParallelVerifyOptions {
  unsigned jobs = 1;  // threads, >= 1
  // A window (`--from G --to G`): checks from the last snapshot at or before generation `from`
  // to the end of generation `to`; the events before are taken on trust. -1: from the start,
  // to the end.
  std::int64_t from_generation = -1;
  std::int64_t to_generation = -1;
};

// As VerifyLog, without overrides (a what-if re-run has no snapshots of its own).
Result<VerifyReport> VerifyLogInStretches(const std::string& log_path,
                                          const ParallelVerifyOptions& options);

}  // namespace medea
