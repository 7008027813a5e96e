#include "replay/diff.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <string_view>

#include "events/log_hash.h"
#include "replay/event_text.h"
#include "scenario/scenario_parse.h"

namespace medea {
namespace {

// Raw bytes of a log's frames, for comparing frames without decompressing them.
class RawFrames {
 public:
  explicit RawFrames(const std::string& path) : in_(path, std::ios::binary) {}

  // Reads the frame's bytes into *bytes; false if the file cannot give them.
  bool Read(const FrameInfo& frame, std::vector<char>* bytes) {
    bytes->resize(frame.size);
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(frame.offset));
    in_.read(bytes->data(), static_cast<std::streamsize>(frame.size));
    return static_cast<bool>(in_);
  }

 private:
  std::ifstream in_;
};

// Where each log's comparison starts: frame and event indexes (both 0, unless one log is a
// branch of the other: then the parent starts at its snapshot at the branch time).
struct Start {
  std::size_t frame_a = 0;
  std::size_t frame_b = 0;
  std::uint64_t event_a = 0;
  std::uint64_t event_b = 0;
};

// The first frame (counted from the starts) at which the two logs' frames differ as bytes (or
// the number of frames they both have from there, when all of those agree).
std::size_t FirstDifferingFrame(const std::string& path_a, const LogIndex& a,
                                const std::string& path_b, const LogIndex& b, const Start& start) {
  RawFrames raw_a(path_a);
  RawFrames raw_b(path_b);
  std::vector<char> bytes_a;
  std::vector<char> bytes_b;
  const std::size_t n = std::min(a.frames.size() - std::min(a.frames.size(), start.frame_a),
                                 b.frames.size() - std::min(b.frames.size(), start.frame_b));
  for (std::size_t i = 0; i < n; ++i) {
    const FrameInfo& fa = a.frames[start.frame_a + i];
    const FrameInfo& fb = b.frames[start.frame_b + i];
    if (fa.size != fb.size || fa.event_count != fb.event_count ||
        fa.first_event - start.event_a != fb.first_event - start.event_b) {
      return i;
    }
    if (!raw_a.Read(fa, &bytes_a) || !raw_b.Read(fb, &bytes_b) || bytes_a != bytes_b) return i;
  }
  return n;
}

std::vector<std::string> SplitLines(std::string_view text) {
  std::vector<std::string> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    lines.emplace_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

// The canonical texts have one key per line in a fixed order, so a line-by-line comparison
// names the keys that differ. Lines are shown with the [table] they are in.
void AddScenarioDifferences(const std::string& a, const std::string& b,
                            std::vector<std::string>* out) {
  constexpr std::size_t kMaxLines = 12;
  const std::vector<std::string> la = SplitLines(a);
  const std::vector<std::string> lb = SplitLines(b);
  std::string table;
  std::size_t shown = 0;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < std::max(la.size(), lb.size()); ++i) {
    const std::string* x = i < la.size() ? &la[i] : nullptr;
    const std::string* y = i < lb.size() ? &lb[i] : nullptr;
    if (x != nullptr && x->starts_with('[')) table = *x;
    if (x != nullptr && y != nullptr && *x == *y) continue;
    ++differing;
    if (shown++ < kMaxLines) {
      out->push_back(fmt::format("scenario line {} {}: {} vs {}", i + 1, table,
                                 x != nullptr ? *x : "(none)", y != nullptr ? *y : "(none)"));
    }
  }
  if (differing > kMaxLines) {
    out->push_back(fmt::format("... and {} more scenario lines", differing - kMaxLines));
  }
}

std::vector<std::string> HeaderDifferences(const LogHeader& a, const LogHeader& b) {
  std::vector<std::string> out;
  if (a.format_major != b.format_major || a.format_minor != b.format_minor) {
    out.push_back(fmt::format("log format: {}.{} vs {}.{}", a.format_major, a.format_minor,
                              b.format_major, b.format_minor));
  }
  if (a.engine_version != b.engine_version) {
    out.push_back(fmt::format("engine version: {} vs {}", a.engine_version, b.engine_version));
  }
  if (a.seed != b.seed) out.push_back(fmt::format("seed: {} vs {}", a.seed, b.seed));
  if (a.pose_every != b.pose_every) {
    out.push_back(fmt::format("pose_every: {} vs {}", a.pose_every, b.pose_every));
  }
  if (a.scenario_hash != b.scenario_hash || a.scenario_text != b.scenario_text) {
    out.push_back(fmt::format("scenario hash: 0x{:016x} vs 0x{:016x}", a.scenario_hash,
                              b.scenario_hash));
    AddScenarioDifferences(a.scenario_text, b.scenario_text, &out);
  }
  return out;
}

// The lifetime in time units of the scenario in a header, for numbering generations.
Time GenerationTime(const LogHeader& header) {
  ScenarioSource source;
  source.text = header.scenario_text;
  source.name = "header";
  Result<ScenarioSpec> spec = ParseScenario(source);
  if (!spec) return 0;
  return StepsToTime(spec->lifetime);
}

// Reads a log to its end from its current position, counting kinds and collecting checkpoints;
// `first` is an event already read there (or null).
void Drain(LogReader* log, const Event* first, std::array<std::uint64_t, kEventKindCount>* kinds,
           std::map<Time, CheckpointPair>* checkpoints, bool side_a) {
  auto count = [&](const Event& e) {
    ++(*kinds)[e.index()];
    if (const auto* c = std::get_if<CheckpointEvent>(&e)) {
      CheckpointPair& pair = (*checkpoints)[c->time];
      pair.time = c->time;
      (side_a ? pair.a : pair.b) = *c;
    }
  };
  if (first != nullptr) count(*first);
  Event e;
  while (log->Next(&e)) count(e);
}

// The snapshot of `index` at time t, if it has one.
const SnapshotInfo* SnapshotAt(const LogIndex& index, Time t) {
  for (const SnapshotInfo& s : index.snapshots) {
    if (s.time == t) return &s;
  }
  return nullptr;
}

// Whether the two snapshots hold the same state; false if either does not read.
bool SameState(const std::string& path_a, const SnapshotInfo& a, const std::string& path_b,
               const SnapshotInfo& b) {
  Result<std::unique_ptr<LogReader>> ra = LogReader::Open(path_a);
  Result<std::unique_ptr<LogReader>> rb = LogReader::Open(path_b);
  if (!ra || !rb) return false;
  Result<SnapshotContents> ca = (*ra)->ReadSnapshot(a);
  Result<SnapshotContents> cb = (*rb)->ReadSnapshot(b);
  return ca && cb && ca->state == cb->state;
}

// If one log is a branch of the other: how they relate, and where each one's comparison starts.
Result<std::optional<BranchRelation>> FindBranch(const std::string& path_a, const LogIndex& a,
                                                 const std::string& path_b, const LogIndex& b,
                                                 Start* start) {
  const bool b_child = b.header.is_branch();
  if (!b_child && !a.header.is_branch()) return std::optional<BranchRelation>{};
  const std::string& parent_path = b_child ? path_a : path_b;
  const LogIndex& parent = b_child ? a : b;
  const LogIndex& child = b_child ? b : a;
  Result<std::uint64_t> hash = LogFileHash(parent_path);
  if (!hash) return Error{hash.error()};
  if (*hash != child.header.parent_log_hash) return std::optional<BranchRelation>{};
  BranchRelation relation{b_child, child.header.branch_generation, child.header.branch_time};
  const SnapshotInfo* from = SnapshotAt(parent, relation.time);
  if (from == nullptr || child.snapshots.empty()) {
    return Error{fmt::format("{} is a branch of {} from step {}, but the parent has no snapshot "
                             "there", b_child ? path_b : path_a, parent_path,
                             relation.time / kStep)};
  }
  relation.same_state = SameState(parent_path, *from, b_child ? path_b : path_a,
                                  child.snapshots.front());
  (b_child ? start->frame_a : start->frame_b) = from->frames_before;
  (b_child ? start->event_a : start->event_b) = from->events_before;
  return std::optional<BranchRelation>{relation};
}

}  // namespace

Result<DiffReport> DiffLogs(const std::string& path_a, const std::string& path_b,
                            const DiffOptions&) {
  Result<LogIndex> index_a = IndexLog(path_a);
  if (!index_a) return Error{index_a.error()};
  Result<LogIndex> index_b = IndexLog(path_b);
  if (!index_b) return Error{index_b.error()};
  Result<std::unique_ptr<LogReader>> opened_a = LogReader::Open(path_a);
  if (!opened_a) return Error{opened_a.error()};
  Result<std::unique_ptr<LogReader>> opened_b = LogReader::Open(path_b);
  if (!opened_b) return Error{opened_b.error()};
  LogReader& a = **opened_a;
  LogReader& b = **opened_b;

  DiffReport report;
  report.header_a = a.header();
  report.header_b = b.header();
  report.header_differences = HeaderDifferences(report.header_a, report.header_b);
  report.generation_time = GenerationTime(report.header_a);
  Start start;
  Result<std::optional<BranchRelation>> branch =
      FindBranch(path_a, *index_a, path_b, *index_b, &start);
  if (!branch) return Error{branch.error()};
  report.branch = *branch;

  // Skip the byte-identical frames, but decode the last of them again: it gives the context
  // before the divergence and, usually, the last checkpoint that agreed.
  const std::size_t first_differing =
      FirstDifferingFrame(path_a, *index_a, path_b, *index_b, start);
  std::uint64_t first_index = 0;
  if (first_differing > 0 || report.branch) {
    const std::size_t skipped = first_differing > 0 ? first_differing - 1 : 0;
    if (start.frame_a + skipped < index_a->frames.size()) {
      a.Seek(index_a->frames[start.frame_a + skipped]);
    }
    if (start.frame_b + skipped < index_b->frames.size()) {
      b.Seek(index_b->frames[start.frame_b + skipped]);
    }
    report.frames_skipped = skipped;
    report.events_skipped =
        skipped == 0 ? 0 : index_a->frames[start.frame_a + skipped].first_event - start.event_a;
    first_index = report.events_skipped;
  }

  DivergenceFinder finder(first_index, first_differing > 1 || report.branch.has_value());
  Event ea;
  Event eb;
  bool has_a = false;
  bool has_b = false;
  while (true) {
    has_a = a.Next(&ea);
    has_b = b.Next(&eb);
    if (!has_a && !has_b) break;
    if (!finder.Match(has_a ? &ea : nullptr, has_b ? &eb : nullptr)) break;
  }
  report.events_matched = finder.next_index();
  report.divergence = finder.divergence();

  if (report.divergence) {
    std::map<Time, CheckpointPair> checkpoints;
    Drain(&a, has_a ? &ea : nullptr, &report.kinds_after_a, &checkpoints, true);
    Drain(&b, has_b ? &eb : nullptr, &report.kinds_after_b, &checkpoints, false);
    for (auto& [time, pair] : checkpoints) report.checkpoints_after.push_back(pair);
  }
  report.status_a = a.status();
  report.status_b = b.status();
  return report;
}

}  // namespace medea
