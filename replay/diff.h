// `medea diff A B`: compares two logs without re-running either (docs/replay.md): whether their
// headers describe the same run, the first event where they part, and how far they drift
// afterwards.
//
// Finding the divergence is cheap: frames close at every checkpoint and at deterministic event
// counts, so two logs with the same events up to a point have byte-identical frames up to it.
// The frames of both logs are indexed (IndexLog: frame headers only), compared as raw bytes
// frame by frame, and only from the frame before the first differing one are the events
// decompressed and compared one by one. The drift summary then reads both logs to their ends.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "events/log_format.h"
#include "events/log_reader.h"
#include "replay/divergence.h"

namespace medea {

struct DiffOptions {
  std::size_t drift_checkpoints = 10;  // checkpoints after the divergence shown side by side
};

// One checkpoint time, as each log saw it (nullopt: that log has no checkpoint at that time).
struct CheckpointPair {
  Time time = 0;
  std::optional<CheckpointEvent> a;
  std::optional<CheckpointEvent> b;
};

// When one log is a branch of the other (`medea run --from`): they are compared from the branch
// point on, the parent from its snapshot there and the branch from its start.
struct BranchRelation {
  bool b_is_branch = true;  // B is the branch of A (else A of B)
  std::uint32_t generation = 0;
  Time time = 0;
  bool same_state = false;  // the branch starts from the very state the parent's snapshot holds
};

struct DiffReport {
  LogHeader header_a;
  LogHeader header_b;
  // What differs between the headers, one line each ("seed: 1 vs 2", a scenario line, ...).
  // Provenance is ignored.
  std::vector<std::string> header_differences;
  std::optional<BranchRelation> branch;

  std::uint64_t frames_skipped = 0;   // leading frames found byte-identical, not decompressed
  std::uint64_t events_skipped = 0;   // the events in them
  std::uint64_t events_matched = 0;   // all identical leading events (skipped ones included),
                                      // counted from the branch point for a branch
  std::optional<Divergence> divergence;

  // From the divergence on (the divergent events included), each log to its end.
  std::array<std::uint64_t, kEventKindCount> kinds_after_a{};
  std::array<std::uint64_t, kEventKindCount> kinds_after_b{};
  std::vector<CheckpointPair> checkpoints_after;  // in time order, including disagreeing ones
  Time generation_time = 0;  // lifetime in time units, from A's scenario; 0 if unknown

  LogStatus status_a;
  LogStatus status_b;

  bool Identical() const { return !divergence && header_differences.empty(); }
};

// Fails (naming the file) when a log cannot be opened.
Result<DiffReport> DiffLogs(const std::string& path_a, const std::string& path_b,
                            const DiffOptions& options = {});

std::string FormatDiffReport(const std::string& path_a, const std::string& path_b,
                             const DiffReport& report, const DiffOptions& options = {});

// 0: identical; 1: different; 2: a log is corrupt and nothing was found to differ before the
// damage (so the comparison is incomplete).
int DiffExitCode(const DiffReport& report);

}  // namespace medea
