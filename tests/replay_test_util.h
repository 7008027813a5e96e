// Runs and logs for the replayer tests: a scenario run in-process, its events in memory or in a
// log whose header is what `medea run` writes.
#pragma once

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/simulation.h"
#include "engine/world.h"
#include "events/event_sink.h"
#include "events/log_writer.h"
#include "scenario/scenario_text.h"
#include "test_scenarios.h"
#include "test_simulation.h"

namespace medea::testing {

inline std::string ReplayTempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("medea_replay_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

inline LogHeader RunHeader(const ScenarioSpec& spec, std::uint64_t seed,
                           std::uint32_t pose_every = 0) {
  LogHeader header;
  header.engine_version = kEngineVersion;
  header.scenario_text = CanonicalScenarioText(spec);
  header.scenario_hash = ScenarioTextHash(header.scenario_text);
  header.seed = seed;
  header.pose_every = pose_every;
  return header;
}

inline std::vector<Event> RunEvents(const ScenarioSpec& spec, std::uint64_t seed,
                                    std::uint32_t pose_every = 0) {
  VectorSink sink;
  StartSimulation(spec, seed, &sink, pose_every)->Run();
  return std::move(sink.events);
}

inline void WriteEvents(const std::string& path, const LogHeader& header,
                        const std::vector<Event>& events) {
  auto writer = LogWriter::Create(path, header);
  REQUIRE(writer.ok());
  for (const Event& e : events) (*writer)->Record(e);
  REQUIRE((*writer)->Finish().ok());
}

// The log `medea run` would write for this spec and seed.
inline void WriteRunLog(const std::string& path, const ScenarioSpec& spec, std::uint64_t seed,
                        std::uint32_t pose_every = 0) {
  WriteEvents(path, RunHeader(spec, seed, pose_every), RunEvents(spec, seed, pose_every));
}

// Index of the first event where a and b differ (the shorter length if one is a prefix).
inline std::size_t FirstDifference(const std::vector<Event>& a, const std::vector<Event>& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  return i;
}

// The report's first divergence is event k, with these two versions of it.
template <typename Report>
void RequireDivergenceAt(const Report& report, std::size_t k, const Event& a, const Event& b) {
  REQUIRE(report.ok());
  REQUIRE(report->divergence);
  const auto& d = *report->divergence;
  CHECK(d.index == k);
  REQUIRE(d.a);
  REQUIRE(d.b);
  CHECK(*d.a == a);
  CHECK(*d.b == b);
}

}  // namespace medea::testing
