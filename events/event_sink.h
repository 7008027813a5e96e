// Where the engine sends its events. Observers never mutate the simulation: a sink sees a const
// event and has no handle on the state, so recording a run cannot change it.
#pragma once

#include <vector>

#include "events/event.h"

namespace medea {

class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void Record(const Event& event) = 0;
};

// Sends every event to several sinks, in the order they were added.
class FanOutSink final : public EventSink {
 public:
  void Add(EventSink* sink) { sinks_.push_back(sink); }  // REQUIRES: sink outlives this
  void Record(const Event& event) override {
    for (EventSink* sink : sinks_) sink->Record(event);
  }

 private:
  std::vector<EventSink*> sinks_;
};

// Keeps every event in memory: for tests and for verify.
class VectorSink final : public EventSink {
 public:
  void Record(const Event& event) override { events.push_back(event); }
  std::vector<Event> events;
};

}  // namespace medea
