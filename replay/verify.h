// `medea verify`: re-runs the scenario a log's header describes and compares the re-run with
// the log, event by event and digest by digest (docs/replay.md).
//
// The log is streamed: events are read frame by frame as the re-run produces them, so memory
// stays bounded by a frame and the context window (replay/divergence.h), whatever the run's
// length. The re-run stops at the first divergence.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "common/result.h"
#include "events/log_format.h"
#include "events/log_reader.h"
#include "replay/divergence.h"

namespace medea {

struct VerifyOptions {
  std::vector<std::string> overrides;  // "key=value", applied to the header's scenario (what-if)
};

struct VerifyReport {
  LogHeader header;
  std::uint64_t events_matched = 0;
  std::uint64_t checkpoints_matched = 0;
  std::optional<Divergence> divergence;  // a = the log, b = the re-run
  // How the log ended. kTruncated or kCorrupt with no divergence: the prefix that was there
  // matched the re-run (which was stopped at the end of that prefix).
  LogStatus log_status;
  bool engine_version_differs = false;  // the log was written by another engine version
  // Set when only a window of the log was checked (verify --from/--to): its first and last
  // times; the counts are the window's.
  std::optional<std::pair<Time, Time>> window;

  bool Identical() const { return !divergence && log_status.end == LogEnd::kComplete; }
};

// Fails (with a message naming the log) when the log cannot be opened, or when its scenario does
// not parse, does not compile, or has a hash that does not match its text, or an override is bad.
Result<VerifyReport> VerifyLog(const std::string& log_path, const VerifyOptions& options = {});

// The report for people: one line when identical; otherwise the divergence or how the log ends.
std::string FormatVerifyReport(const std::string& log_path, const VerifyReport& report);

// 0: identical, or a truncated log whose whole prefix matched (the report says so);
// 1: the re-run diverged; 2: the log is corrupt and nothing diverged before the damage.
int VerifyExitCode(const VerifyReport& report);

}  // namespace medea
