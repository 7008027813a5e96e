#include "cli/consensus_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <ostream>

#include "cli/file_output.h"
#include "replay/consensus_run.h"
#include "replay/verify.h"

namespace medea {

int ConsensusCommand(const ConsensusCommandOptions& options, std::ostream& out, std::ostream& err) {
  ConsensusOptions consensus;
  consensus.log_path = options.log_path;
  consensus.generations = options.generations;
  for (const std::string& assignment : options.thresholds) {
    Result<Ok> set = SetConsensusThreshold(assignment, &consensus.thresholds);
    if (!set) {
      fmt::print(err, "medea consensus: {}\n", set.error());
      return 2;
    }
  }
  Result<ConsensusReport> report = RunConsensus(consensus);
  if (!report) {
    fmt::print(err, "medea consensus: {}\n", report.error());
    return 2;
  }
  const SamplerOutcome& rerun = report->rerun;
  if (rerun.divergence) {
    fmt::print(err, "medea consensus: {}: DIVERGES from the re-run (seed {}) after {} identical "
               "events\n", options.log_path, rerun.header.seed, rerun.events_matched);
    err << FormatDivergence(*rerun.divergence, "log", "re-run");
    return 1;
  }
  if (rerun.log_status.end == LogEnd::kTruncated) {
    fmt::print(err, "medea consensus: {}: note: the log is truncated at offset {} ({}); {} of {} "
               "moments classified\n", options.log_path, rerun.log_status.offset,
               rerun.log_status.message, report->rows.size(), report->generations_asked);
  }
  if (!options.out.empty() &&
      !WriteFileWhole(options.out, ConsensusCsv(report->rows), "consensus", err)) {
    return 1;
  }
  out << ConsensusVerdict(options.log_path, *report) << "\n";
  return 0;
}

}  // namespace medea
