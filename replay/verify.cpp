#include "replay/verify.h"

#include <fmt/format.h>

#include <memory>

#include "replay/rerun.h"

namespace medea {

Result<VerifyReport> VerifyLog(const std::string& log_path, const VerifyOptions& options) {
  Result<std::unique_ptr<LogRerun>> opened = LogRerun::Open(log_path, options.overrides);
  if (!opened) return Error{opened.error()};
  LogRerun& rerun = **opened;
  Result<Ok> started = rerun.Start(nullptr);
  if (!started) return Error{started.error()};
  VerifyReport report;
  report.header = rerun.header();
  report.engine_version_differs = rerun.engine_version_differs();
  // A lifetime at a time, so that the re-run stops soon after a divergence or the log's end.
  const Time lifetime = rerun.world().lifetime_time();
  for (Time limit = lifetime; rerun.RunUntil(limit); limit += lifetime) {
  }
  rerun.Finish();

  const DivergenceFinder& finder = rerun.finder();
  report.events_matched = finder.events_matched();
  report.checkpoints_matched = finder.checkpoints_matched();
  report.divergence = finder.divergence();
  report.log_status = rerun.log_status();
  return report;
}

std::string FormatVerifyReport(const std::string& log_path, const VerifyReport& report) {
  std::string out;
  auto it = std::back_inserter(out);
  const LogStatus& status = report.log_status;
  if (report.engine_version_differs) {
    fmt::format_to(it, "note: {} was written by medea {}; this is medea {}\n", log_path,
                   report.header.engine_version, kEngineVersion);
  }
  if (report.divergence) {
    fmt::format_to(it, "verify: {}: DIVERGES from the re-run (seed {}) after {} identical events\n",
                   log_path, report.header.seed, report.events_matched);
    out += FormatDivergence(*report.divergence, "log", "re-run");
    return out;
  }
  if (report.window && status.end == LogEnd::kNotYet) {
    fmt::format_to(it,
                   "verify: {}: identical from step {} to step {}: {} events and {} checkpoint "
                   "digests match (the rest of the log was not checked)\n",
                   log_path, report.window->first / kStep, report.window->second / kStep,
                   report.events_matched, report.checkpoints_matched);
    return out;
  }
  // A window from a snapshot to the log's end (--from alone) checked none of the steps before.
  const std::int64_t start = report.window ? report.window->first / kStep : 0;
  const std::string from = report.window ? fmt::format(" from step {} to the end", start) : "";
  const std::string before =
      report.window ? fmt::format(" (the steps before step {} were not checked)", start) : "";
  switch (status.end) {
    case LogEnd::kComplete:
      fmt::format_to(it, "verify: {}: identical{}: {} events and {} checkpoint digests match{}\n",
                     log_path, from, report.events_matched, report.checkpoints_matched, before);
      break;
    case LogEnd::kTruncated:
      fmt::format_to(it,
                     "verify: {}: the log is truncated at offset {} ({}); its {} events all match "
                     "the re-run, which was not checked past them{}\n",
                     log_path, status.offset, status.message, report.events_matched, before);
      break;
    case LogEnd::kCorrupt:
      fmt::format_to(it,
                     "verify: {}: the log is corrupt at offset {} ({}); the {} events before the "
                     "damage match the re-run\n",
                     log_path, status.offset, status.message, report.events_matched);
      break;
    case LogEnd::kNotYet:
      fmt::format_to(it, "verify: {}: stopped before the end of the log\n", log_path);
      break;
  }
  return out;
}

int VerifyExitCode(const VerifyReport& report) {
  if (report.divergence) return 1;
  if (report.window && report.log_status.end == LogEnd::kNotYet) return 0;
  switch (report.log_status.end) {
    case LogEnd::kComplete:
    case LogEnd::kTruncated: return 0;
    case LogEnd::kCorrupt:
    case LogEnd::kNotYet: return 2;
  }
  return 2;
}

}  // namespace medea
