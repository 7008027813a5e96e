#include "sweep/summary_consensus.h"

#include <filesystem>

#include "replay/consensus_run.h"
#include "runs/run_directory.h"

namespace medea {

Result<std::string> FinalConsensusClass(const std::string& run_dir) {
  ConsensusOptions options;
  options.log_path = (std::filesystem::path(run_dir) / kRunLogName).string();
  options.no_sun_is_empty = true;
  Result<ConsensusReport> report = RunConsensus(options);
  if (!report) return Error{report.error()};
  if (!report->has_sun) return std::string();
  if (report->rerun.divergence) return Error{options.log_path + ": the re-run diverges from the log"};
  if (report->rows.empty()) return Error{options.log_path + ": no moment could be classified"};
  return std::string(ConsensusClassName(report->rows.back().moment.cls));
}

}  // namespace medea
