// The frozen logs of format 1.0 and 1.2 (golden/format-X.Y/every_kind.mlog) must keep loading in
// every later version, with every field as it was written. Each holds one event of each kind of
// its version with unusual values; tests/golden/run_golden.sh also dumps them against their
// stored text form.
//
// To write the current version's (only ever for a new format version, into a new
// golden/format-X.Y folder, after adding its kinds to FrozenEvents):
//   MEDEA_WRITE_FROZEN=PATH build/tests/log_frozen_tests
#include <catch2/catch.hpp>

#include <cstdlib>
#include <limits>

#include "events/log_reader.h"
#include "events/log_writer.h"

namespace medea {
namespace {

LogHeader FrozenHeader() {
  LogHeader header;
  header.engine_version = "0.1.0";
  header.scenario_text = "name = \"frozen\"\n\n[robots]\ncount = 3\n";
  header.scenario_hash = 0x1234567890ABCDEFull;
  header.seed = 18446744073709551615ull;
  header.pose_every = 7;
  return header;
}

// The events of the format 1.0 log.
std::vector<Event> FrozenEvents10() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return {
      BirthEvent{0, 0, 0, kNoGenome, 0, 0.1, BirthCause::kInitial, {0.5, -0.25, -0.0, 1e-300}},
      BirthEvent{12000, 2, 105, 42, 3, 0.135, BirthCause::kSelection, {1.0, 2.0, 3.0}},
      BirthEvent{13000, 1, 106, kNoGenome, 0, 0.1, BirthCause::kRestart, {}},
      BirthEvent{14000, 1, 107, 105, 4, 0.5, BirthCause::kInjected, {kInf, -kInf}},
      ReceptionEvent{15000, 1, 2, 105, 0.0877499999},
      SelectionEvent{400000, 2, 105, 4, 42, SelectionKind::kKinTournament},
      SelectionEvent{400000, 0, kNoGenome, 1, 105, SelectionKind::kRandom},
      InactiveEvent{400000, 1, 106, 1},
      RestartEvent{800000, 1, 2},
      DeathEvent{810000, 0, 0},
      RevivalEvent{820000, 0, 250.5},
      HarvestEvent{830000, 2, 17, 37.5, 12.25, 0.125, 1200000},
      EnvironmentChangeEvent{840000, EnvironmentChangeKind::kSunMove, 1.0},
      EnvironmentChangeEvent{850000, EnvironmentChangeKind::kSetupSwitch, 0.0},
      EnvironmentChangeEvent{860000, EnvironmentChangeKind::kPressure, 105.0},
      PoseEvent{870000, 1, 1023.999999, 0.5, -3.141592653589793},
      CheckpointEvent{1200000, 0xFEDCBA9876543210ull, 2},
      BirthEvent{1200000, 0, 108, 105, 4, 0.01, BirthCause::kSelection, {0.1}},
      LifetimeEvent{2400000, 2, 105, 400, 37, 12.5, 0.75},
      CheckpointEvent{2400000, 0, 0},
  };
}

// The events of the format 1.2 log: 1.0's, then the (1+1) kinds of 1.2.
std::vector<Event> FrozenEvents() {
  std::vector<Event> events = FrozenEvents10();
  events.push_back(EvaluationEvent{2550000, 1, 109, EvaluationRole::kChallenger, 67.25, 3});
  events.push_back(EvaluationEvent{2550000, 2, 105, EvaluationRole::kChampion, 0.0, 4294967295u});
  events.push_back(ChampionEvent{2550000, 1, 109, 106, 67.25});
  events.push_back(ChampionEvent{2550000, 0, 110, kNoGenome, 1e-300});
  events.push_back(CheckpointEvent{2550000, 1, 3});
  return events;
}

TEST_CASE("the frozen format 1.0 log still loads with every field intact", "[log][golden]") {
  if (const char* out = std::getenv("MEDEA_WRITE_FROZEN")) {
    auto writer = LogWriter::Create(out, FrozenHeader());
    REQUIRE(writer.ok());
    for (const Event& e : FrozenEvents()) (*writer)->Record(e);
    REQUIRE((*writer)->Finish().ok());
  }
  auto log = ReadLog(std::string(MEDEA_SOURCE_DIR) + "/golden/format-1.0/every_kind.mlog");
  REQUIRE(log.ok());
  CHECK(log->status.end == LogEnd::kComplete);
  CHECK(log->header.format_major == 1);
  CHECK(log->header.format_minor == 0);
  CHECK(log->header == [] {
    LogHeader h = FrozenHeader();
    h.format_major = 1;
    h.format_minor = 0;
    return h;
  }());
  CHECK(log->events == FrozenEvents10());
  CHECK(log->status.skipped_unknown == 0);
}

TEST_CASE("the frozen format 1.2 log still loads with every field intact", "[log][golden]") {
  auto log = ReadLog(std::string(MEDEA_SOURCE_DIR) + "/golden/format-1.2/every_kind.mlog");
  REQUIRE(log.ok());
  CHECK(log->status.end == LogEnd::kComplete);
  CHECK(log->header.format_major == 1);
  CHECK(log->header.format_minor == 2);
  CHECK(log->header == [] {
    LogHeader h = FrozenHeader();
    h.format_major = 1;
    h.format_minor = 2;
    return h;
  }());
  CHECK(log->events == FrozenEvents());
  CHECK(log->status.skipped_unknown == 0);
}

}  // namespace
}  // namespace medea
