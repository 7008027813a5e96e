#include "cli/replay_commands.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <ostream>

#include "replay/diff.h"
#include "replay/dump.h"
#include "replay/verify.h"
#include "replay/verify_stretches.h"

namespace medea {

int DumpCommand(const DumpCommandOptions& options, std::ostream& out, std::ostream& err) {
  DumpOptions dump;
  if (options.kinds) {  // "" too: an empty list is refused, not read as every kind
    Result<EventKindSet> kinds = ParseEventKinds(*options.kinds);
    if (!kinds) {
      err << "medea dump: --kinds: " << kinds.error() << "\n";
      return 2;
    }
    dump.kinds = *kinds;
  }
  dump.from = options.from;
  dump.to = options.to;
  dump.header = options.header;
  Result<LogStatus> status = DumpLog(options.log_path, dump, out);
  if (!status) {
    err << "medea dump: " << status.error() << "\n";
    return 2;
  }
  if (status->end == LogEnd::kTruncated) {
    fmt::print(err, "medea dump: {}: note: the log is truncated at offset {} ({}): its {} "
               "events were read\n", options.log_path, status->offset, status->message,
               status->events);
  } else if (status->end == LogEnd::kCorrupt) {
    fmt::print(err, "medea dump: {}: the log is corrupt at offset {}: {} ({} events before it "
               "were read)\n", options.log_path, status->offset, status->message, status->events);
    return 2;
  }
  return 0;
}

int VerifyCommand(const VerifyCommandOptions& options, std::ostream& out, std::ostream& err) {
  const bool stretches = options.jobs > 1 || options.from_generation || options.to_generation;
  if (stretches && !options.overrides.empty()) {
    err << "medea verify: --set re-runs another scenario, which has no snapshots in this log: it "
           "cannot be combined with --jobs, --from or --to\n";
    return 2;
  }
  if (options.from_generation && options.to_generation &&
      *options.from_generation > *options.to_generation) {
    err << "medea verify: --from " << *options.from_generation << " is after --to "
        << *options.to_generation << "\n";
    return 2;
  }
  Result<VerifyReport> report = Error{""};
  if (stretches) {
    ParallelVerifyOptions parallel;
    parallel.jobs = options.jobs;
    if (options.from_generation) parallel.from_generation = *options.from_generation;
    if (options.to_generation) parallel.to_generation = *options.to_generation;
    report = VerifyLogInStretches(options.log_path, parallel);
  } else {
    VerifyOptions verify;
    verify.overrides = options.overrides;
    report = VerifyLog(options.log_path, verify);
  }
  if (!report) {
    err << "medea verify: " << report.error() << "\n";
    return 2;
  }
  out << FormatVerifyReport(options.log_path, *report);
  return VerifyExitCode(*report);
}

int DiffCommand(const DiffCommandOptions& options, std::ostream& out, std::ostream& err) {
  DiffOptions diff;
  diff.drift_checkpoints = options.drift_checkpoints;
  Result<DiffReport> report = DiffLogs(options.path_a, options.path_b, diff);
  if (!report) {
    err << "medea diff: " << report.error() << "\n";
    return 2;
  }
  out << FormatDiffReport(options.path_a, options.path_b, *report, diff);
  return DiffExitCode(*report);
}

}  // namespace medea
