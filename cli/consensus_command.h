// `medea consensus LOG`: prints the consensus verdict of a logged run and writes the classes of
// its chosen moments as CSV (replay/consensus_run.h does the work). Exit codes: 0 done, 1 the
// re-run diverged from the log or the CSV cannot be written, 2 bad input.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace medea {

struct ConsensusCommandOptions {
  std::string log_path;
  std::vector<std::string> thresholds;     // "key=value", in order
  std::vector<std::uint32_t> generations;  // empty: the default moments
  std::string out;                         // the CSV; empty: none (the verdict only)
};
int ConsensusCommand(const ConsensusCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
