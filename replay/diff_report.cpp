// What `medea diff` prints of a DiffReport, and the exit code it implies.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "replay/diff.h"
#include "replay/event_text.h"

namespace medea {
namespace {

std::string DescribeEnd(const LogStatus& s) {
  switch (s.end) {
    case LogEnd::kComplete: return fmt::format("complete ({} events)", s.events);
    case LogEnd::kTruncated:
      return fmt::format("TRUNCATED at offset {} after {} events ({})", s.offset, s.events,
                         s.message);
    case LogEnd::kCorrupt:
      return fmt::format("CORRUPT at offset {} after {} events ({})", s.offset, s.events,
                         s.message);
    case LogEnd::kNotYet: return "not read to the end";
  }
  return "?";
}

void FormatHeaders(const DiffReport& r, std::string* out) {
  auto it = std::back_inserter(*out);
  if (r.header_differences.empty()) {
    fmt::format_to(it, "headers: the same run (scenario 0x{:016x}, seed {}, engine {})\n",
                   r.header_a.scenario_hash, r.header_a.seed, r.header_a.engine_version);
  } else {
    *out += "headers differ:\n";
    for (const std::string& line : r.header_differences) fmt::format_to(it, "  {}\n", line);
  }
  if (r.branch) {
    fmt::format_to(it,
                   "branch: {} is a branch of {} from generation {} (step {}), {}; compared from "
                   "there (events counted from the branch point)\n",
                   r.branch->b_is_branch ? "B" : "A", r.branch->b_is_branch ? "A" : "B",
                   r.branch->generation, r.branch->time / kStep,
                   r.branch->same_state ? "from the parent's very state there"
                                        : "from a state that DIFFERS from the parent's there");
  }
}

// The events are the same: how many, and whether the logs still end differently.
void FormatSameEvents(const DiffReport& r, std::string* out) {
  auto it = std::back_inserter(*out);
  if (r.branch) {
    fmt::format_to(it, "after the branch point the events are identical ({} events)",
                   r.events_matched);
  } else if (r.header_differences.empty()) {
    fmt::format_to(it, "identical: {} events", r.events_matched);
  } else {
    fmt::format_to(it, "the events are identical ({} events), the headers are not",
                   r.events_matched);
  }
  // A parent's frames before the branch point are not compared: count the branch's own.
  if (r.branch) {
    fmt::format_to(it, " in the branch's {} frames\n",
                   r.branch->b_is_branch ? r.status_b.frames : r.status_a.frames);
  } else {
    fmt::format_to(it, " in {} frames\n", r.status_a.frames);
  }
  // The same events, but a log cut short (or damaged) is not the same log: say so.
  if (r.status_a.end != LogEnd::kComplete || r.status_b.end != LogEnd::kComplete) {
    fmt::format_to(it, "but the logs end differently or early: A {}, B {}\n",
                   DescribeEnd(r.status_a), DescribeEnd(r.status_b));
  }
}

// The events of each kind from the divergence on, in each log.
void FormatDriftCounts(const DiffReport& r, std::string* out) {
  auto it = std::back_inserter(*out);
  *out += "drift from the divergence on:\n";
  fmt::format_to(it, "  {:<12} {:>10} {:>10}\n", "events", "A", "B");
  std::uint64_t total_a = 0;
  std::uint64_t total_b = 0;
  for (int k = 0; k < kEventKindCount; ++k) {
    const std::uint64_t na = r.kinds_after_a[static_cast<std::size_t>(k)];
    const std::uint64_t nb = r.kinds_after_b[static_cast<std::size_t>(k)];
    total_a += na;
    total_b += nb;
    if (na == 0 && nb == 0) continue;
    fmt::format_to(it, "  {:<12} {:>10} {:>10}\n", EventKindName(k), na, nb);
  }
  fmt::format_to(it, "  {:<12} {:>10} {:>10}\n", "total", total_a, total_b);
}

void FormatCheckpointRow(const CheckpointPair& c, Time generation_time, std::string* out) {
  const Time g = generation_time;
  const std::string gen =
      (g > 0 && c.time > 0 && c.time % g == 0) ? fmt::format("{}", c.time / g - 1) : "-";
  const std::string na = c.a ? fmt::format("{}", c.a->active_robots) : "-";
  const std::string nb = c.b ? fmt::format("{}", c.b->active_robots) : "-";
  const char* digest = (c.a && c.b) ? (c.a->digest == c.b->digest ? "same" : "differs")
                                    : "one side only";
  fmt::format_to(std::back_inserter(*out), "  {:>10} {:>14} {:>8} {:>8}  {}\n", gen, c.time, na,
                 nb, digest);
}

// The active robots and digests at the checkpoints after the divergence: the first few, and the
// last.
void FormatDriftCheckpoints(const DiffReport& r, const DiffOptions& options, std::string* out) {
  if (r.checkpoints_after.empty()) return;
  auto it = std::back_inserter(*out);
  *out += "  active robots at the checkpoints after the divergence:\n";
  fmt::format_to(it, "  {:>10} {:>14} {:>8} {:>8}  {}\n", "generation", "time", "A", "B",
                 "digest");
  std::size_t differing = 0;
  for (const CheckpointPair& c : r.checkpoints_after) {
    if (!(c.a && c.b && c.a->digest == c.b->digest)) ++differing;
  }
  const std::size_t n = r.checkpoints_after.size();
  const std::size_t shown = std::min(n, options.drift_checkpoints);
  for (std::size_t i = 0; i < shown; ++i) {
    FormatCheckpointRow(r.checkpoints_after[i], r.generation_time, out);
  }
  if (n > shown + 1) fmt::format_to(it, "  {:>10}\n", "...");
  if (n > shown) FormatCheckpointRow(r.checkpoints_after.back(), r.generation_time, out);
  fmt::format_to(it, "  digests differ at {} of the {} checkpoints after the divergence\n",
                 differing, n);
}

}  // namespace

std::string FormatDiffReport(const std::string& path_a, const std::string& path_b,
                             const DiffReport& r, const DiffOptions& options) {
  std::string out;
  auto it = std::back_inserter(out);
  fmt::format_to(it, "A: {}\nB: {}\n", path_a, path_b);
  FormatHeaders(r, &out);
  if (!r.divergence) {
    FormatSameEvents(r, &out);
    return out;
  }
  const Divergence& d = *r.divergence;
  fmt::format_to(it, "the logs agree on their first {} events{} ({} frames skipped as identical "
                 "bytes)\n", r.events_matched, r.branch ? " after the branch point" : "",
                 r.frames_skipped);
  out += FormatDivergence(d, "A", "B");
  if (!d.a) fmt::format_to(it, "  A ends here: {}\n", DescribeEnd(r.status_a));
  if (!d.b) fmt::format_to(it, "  B ends here: {}\n", DescribeEnd(r.status_b));
  FormatDriftCounts(r, &out);
  FormatDriftCheckpoints(r, options, &out);
  fmt::format_to(it, "ends: A {}; B {}\n", DescribeEnd(r.status_a), DescribeEnd(r.status_b));
  return out;
}

int DiffExitCode(const DiffReport& report) {
  const bool corrupt_a = report.status_a.end == LogEnd::kCorrupt;
  const bool corrupt_b = report.status_b.end == LogEnd::kCorrupt;
  if (report.divergence) {
    // A log that stops at damage does not "end early": what would follow is unknown.
    const Divergence& d = *report.divergence;
    if ((!d.a && corrupt_a) || (!d.b && corrupt_b)) return 2;
    return 1;
  }
  if (!report.header_differences.empty()) return 1;
  if (corrupt_a || corrupt_b) return 2;
  return 0;
}

}  // namespace medea
