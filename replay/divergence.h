// Where two event streams part: the shared machinery of `medea verify` (a log against a
// re-run) and `medea diff` (a log against a log).
//
// A DivergenceFinder is fed the two streams in lockstep, one pair of events at a time, and
// stops at the first pair that differs (or where one stream ends before the other). It keeps
// only a bounded window of recent events, for context, so a whole run never sits in memory.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "events/event.h"

namespace medea {

// One field of an event whose value differs between the two sides. Names are those of the text
// form (replay/event_text.h): "t", "kind", "robot", "sigma", ...; a birth's weights are named
// "weights[i]" at the first index that differs, or "weights.size".
struct FieldDifference {
  std::string name;
  std::string a;  // the value on side A, as text
  std::string b;
};

// The fields that differ between a and b (all of them, one entry each; empty when a == b). When
// the kinds differ, a single entry named "kind".
std::vector<FieldDifference> DifferingFields(const Event& a, const Event& b);

// The robots an event is about: the robot, or a reception's receiver and sender. Empty for
// global events (environment changes, checkpoints).
std::vector<RobotId> EventRobots(const Event& event);

struct Divergence {
  std::uint64_t index = 0;  // position of the first differing event in both streams (0-based)
  std::optional<Event> a;   // side A's event there; nullopt when stream A ended first
  std::optional<Event> b;
  std::vector<FieldDifference> fields;  // empty when one side ended
  std::optional<CheckpointEvent> last_agreeing_checkpoint;
  // The comparison began at a snapshot or a branch point, not at the streams' start: the
  // checkpoints before it were not compared.
  bool began_mid_stream = false;
  std::uint64_t first_compared = 0;  // the index it began at
  std::vector<Event> context;  // the last few shared events for the robots involved, in order
};

class DivergenceFinder {
 public:
  // How many recent shared events are kept to pick the context from, and how many of them
  // (about the robots involved) a Divergence reports.
  static constexpr std::size_t kWindow = 4096;
  static constexpr std::size_t kContext = 5;

  // Starts counting at `first_index` (when the streams are entered at a frame boundary);
  // mid_stream: they were entered after their start (at a snapshot, a branch point or past
  // frames known to agree), even at index 0.
  explicit DivergenceFinder(std::uint64_t first_index = 0, bool mid_stream = false)
      : next_index_(first_index), first_index_(first_index), mid_stream_(mid_stream) {}

  // Compares the next pair; null means that stream has ended. Returns true while they agree.
  // REQUIRES: at least one side non-null; not called after it returned false.
  bool Match(const Event* a, const Event* b);

  bool diverged() const { return divergence_.has_value(); }
  const std::optional<Divergence>& divergence() const { return divergence_; }
  std::uint64_t events_matched() const { return matched_; }
  std::uint64_t checkpoints_matched() const { return checkpoints_matched_; }
  std::uint64_t next_index() const { return next_index_; }
  const std::optional<CheckpointEvent>& last_checkpoint() const { return last_checkpoint_; }

 private:
  std::uint64_t next_index_;
  std::uint64_t first_index_;
  bool mid_stream_;
  std::uint64_t matched_ = 0;
  std::uint64_t checkpoints_matched_ = 0;
  std::optional<CheckpointEvent> last_checkpoint_;
  std::deque<Event> recent_;
  std::optional<Divergence> divergence_;
};

// Lines describing a divergence, for people: the index, both events in the text form
// (FormatEvent), each differing field with both values, the last checkpoint that agreed and the
// context. label_a and label_b name the sides ("log", "re-run").
std::string FormatDivergence(const Divergence& divergence, std::string_view label_a,
                             std::string_view label_b);

}  // namespace medea
