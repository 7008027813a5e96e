// LogComparer: an EventSink that compares a re-run's events, as the engine emits them, with a
// log's next events (replay/divergence.h), and passes the matching ones on to an observer. The
// comparison stops at the first divergence, or where a truncated or damaged log ends. Shared by
// LogRerun (replay/rerun.h) and the parallel verify (replay/verify_stretches.h).
#pragma once

#include <cstdint>

#include "events/event_sink.h"
#include "events/log_reader.h"
#include "replay/divergence.h"

namespace medea {

class LogComparer final : public EventSink {
 public:
  // REQUIRES: log and observer (may be null) outlive the comparer. first_index: the log index of
  // the first event compared (when the log is entered at a frame boundary).
  // mid_stream: the log is entered after its start (a snapshot), even at index 0 (a branch's).
  LogComparer(LogReader* log, EventSink* observer, std::uint64_t first_index = 0,
              bool mid_stream = false)
      : log_(log), observer_(observer), finder_(first_index, mid_stream) {}

  void Record(const Event& event) override {
    if (stopped_) return;
    Event logged;
    if (log_->Next(&logged)) {
      if (!finder_.Match(&logged, &event)) {
        stopped_ = true;
      } else if (observer_ != nullptr) {
        observer_->Record(event);
      }
      return;
    }
    // The log ended before the re-run. A complete log that ends early is a divergence; a cut or
    // damaged one just ends what can be checked.
    stopped_ = true;
    if (log_->status().end == LogEnd::kComplete) finder_.Match(nullptr, &event);
  }

  // The re-run has ended: a log with events left over diverges at the first of them.
  void FinishRun() {
    if (stopped_) return;
    stopped_ = true;
    Event logged;
    if (log_->Next(&logged)) finder_.Match(&logged, nullptr);
  }

  bool stopped() const { return stopped_; }
  const DivergenceFinder& finder() const { return finder_; }

 private:
  LogReader* log_;
  EventSink* observer_;
  DivergenceFinder finder_;
  bool stopped_ = false;
};

}  // namespace medea
