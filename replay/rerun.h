// LogRerun: re-runs the scenario a log's header describes, checking the re-run against the log
// event by event as it goes. `medea verify` is a LogRerun run to its end; `medea view` and
// `medea frame` run one step by step and look at the simulation between steps.
//
// Only events that matched the log are passed on to the observer, so whatever an observer
// builds (a genealogy, indicators, a page) describes the logged run, never a diverging one.
// The re-run stops at the first divergence, or where a truncated or damaged log ends.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "engine/simulation.h"
#include "engine/world.h"
#include "events/event_sink.h"
#include "events/log_format.h"
#include "events/log_reader.h"
#include "replay/divergence.h"
#include "replay/log_comparer.h"

namespace medea {

class LogRerun {
 public:
  // Opens the log and compiles its scenario. Fails (with a message naming the log) when the
  // log cannot be opened, its scenario does not parse or compile, its hash does not match its
  // text, or an override is bad.
  static Result<std::unique_ptr<LogRerun>> Open(const std::string& log_path,
                                                const std::vector<std::string>& overrides);
  ~LogRerun();

  // Builds the simulation; from here on its events are compared with the log's. `observer`
  // (may be null) must outlive the rerun. REQUIRES: called once, before RunUntil.
  Result<Ok> Start(EventSink* observer);

  // Handles the re-run's events before `limit` (never past the run's end). Returns false once
  // the re-run cannot go on: it has ended, diverged, or passed the log's readable end.
  bool RunUntil(Time limit);
  // After the last RunUntil: a log with events left over diverges at the first of them.
  // REQUIRES: called once.
  void Finish();

  const LogHeader& header() const { return header_; }
  const Simulation& simulation() const { return *simulation_; }
  const World& world() const { return *world_; }
  // True once the comparison has stopped (divergence or the end of the log's readable part).
  bool stopped() const;
  const DivergenceFinder& finder() const;
  // How reading the log ended so far.
  const LogStatus& log_status() const { return reader_->status(); }
  bool engine_version_differs() const { return header_.engine_version != kEngineVersion; }

 private:
  LogRerun() = default;

  LogHeader header_;
  std::string log_path_;
  std::string scenario_name_;  // how errors name the header's scenario
  std::optional<World> world_;
  std::unique_ptr<LogReader> reader_;
  std::unique_ptr<LogComparer> comparer_;
  std::unique_ptr<Simulation> simulation_;
};

}  // namespace medea
