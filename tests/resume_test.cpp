// ResumeInDirectory without a process: a run stopped by its stop signal, or cut as SIGKILL cuts
// it, goes on to the files of an uninterrupted run; a damaged snapshot is passed over for the one
// before it; and what cannot be resumed is refused with its reason.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "events/log_reader.h"
#include "events/log_writer.h"
#include "runs/run_directory.h"
#include "runs/run_to_directory.h"
#include "test_scenarios.h"

namespace medea {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("medea_resume_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  return dir.string();
}

ScenarioSpec Scenario() { return testing::SmallDenseTwoSuns(8, 2); }

std::string RunWhole(const ScenarioSpec& spec, const std::string& name) {
  RunDirectoryOptions options;
  options.out_dir = TempDir(name);
  REQUIRE(RunToDirectory(spec, 3, options).ok());
  return options.out_dir;
}

void RequireSameFiles(const std::string& a, const std::string& b) {
  for (const char* file : {kRunLogName, kRunIndicatorsName, kRunOutcomeName, kRunScenarioName}) {
    INFO(file);
    REQUIRE(testing::ReadFile(a + "/" + file) == testing::ReadFile(b + "/" + file));
  }
}

// A run stopped, as a signal stops it, after its `generation`-th row.
std::string RunStopped(const ScenarioSpec& spec, const std::string& name, std::uint32_t generation) {
  static volatile std::sig_atomic_t stop = 0;
  stop = 0;
  RunDirectoryOptions options;
  options.out_dir = TempDir(name);
  options.stop_signal = &stop;
  options.on_generation = [generation](const RunProgress& progress) {
    if (progress.row.generation + 1 == generation) stop = SIGTERM;
  };
  const RunResult result = RunToDirectory(spec, 3, options);
  REQUIRE_FALSE(result.ok());
  REQUIRE(result.error().failure == RunFailure::kStopped);
  REQUIRE(result.error().signal == SIGTERM);
  REQUIRE_FALSE(fs::exists(options.out_dir + "/" + kRunOutcomeName));
  return options.out_dir;
}

RunResult Resume(const std::string& dir, std::string* note = nullptr) {
  RunDirectoryOptions options;
  options.out_dir = dir;
  return ResumeInDirectory(options, note);
}

}  // namespace

TEST_CASE("a stopped run, resumed, ends as the uninterrupted run") {
  const ScenarioSpec spec = Scenario();
  const std::string whole = RunWhole(spec, "whole");
  // Stopped at a snapshot point (generation 4) and between them (generation 5).
  for (const std::uint32_t at : {4u, 5u}) {
    const std::string dir = RunStopped(spec, "stopped" + std::to_string(at), at);
    std::string note;
    const RunResult resumed = Resume(dir, &note);
    REQUIRE(resumed.ok());
    CHECK(note.empty());
    CHECK(resumed.summary().generations == spec.generations);
    RequireSameFiles(whole, dir);
  }
}

TEST_CASE("a stopped two_suns_real run, resumed, ends as the uninterrupted run") {
  // Dropouts under way and sun samples on their way must come back from the snapshot.
  Result<ScenarioSpec> spec = testing::ShippedScenario(
      "two_suns_real", {"run.generations=8", "medea.lifetime=200", "run.snapshot_every=2",
                        "reality_gap.dropout_per_minute=3"});
  REQUIRE(spec.ok());
  const std::string whole = RunWhole(*spec, "real_whole");
  for (const std::uint32_t at : {4u, 5u}) {
    const std::string dir = RunStopped(*spec, "real_stopped" + std::to_string(at), at);
    REQUIRE(Resume(dir).ok());
    RequireSameFiles(whole, dir);
  }
}

TEST_CASE("a stopped (1+1) run, resumed, ends as the uninterrupted run") {
  // The champions, their fitness, the evaluation under way and the algorithm's streams are in
  // the snapshot: stopped mid-run (between snapshots too), the run goes on to the same files.
  const ScenarioSpec spec =
      testing::SmallOnePlusOne(AlgorithmKind::kOnePlusOneRestartOnline, 12, 4);
  const std::string whole = RunWhole(spec, "whole-one-plus-one");
  for (const std::uint32_t at : {4u, 7u}) {
    const std::string dir = RunStopped(spec, "stopped-one-plus-one" + std::to_string(at), at);
    const RunResult resumed = Resume(dir);
    REQUIRE(resumed.ok());
    RequireSameFiles(whole, dir);
  }
}

TEST_CASE("a run killed after its log was closed, before outcome.csv, resumes to the same files") {
  const ScenarioSpec spec = Scenario();
  const std::string whole = RunWhole(spec, "whole-closed");
  const std::string dir = RunWhole(spec, "closed");
  fs::remove(dir + "/" + kRunOutcomeName);  // the log has its trailer; outcome.csv is not there
  std::string note;
  REQUIRE(Resume(dir, &note).ok());
  RequireSameFiles(whole, dir);
  // Complete with outcome.csv, it is refused.
  const RunResult again = Resume(dir);
  REQUIRE_FALSE(again.ok());
  CHECK_THAT(again.error().message, Catch::Contains("is complete: nothing to resume"));
}

TEST_CASE("a damaged snapshot is passed over for the one before it, with a note") {
  const ScenarioSpec spec = Scenario();
  const std::string whole = RunWhole(spec, "whole-damaged");
  const std::string dir = RunWhole(spec, "damaged");
  const std::string log = dir + "/" + kRunLogName;
  Result<LogIndex> index = IndexLog(log);
  REQUIRE(index.ok());
  REQUIRE(index->snapshots.size() == 3);  // after generations 2, 4 and 6
  // As SIGKILL leaves it: cut after the last snapshot and a frame of events; then one byte of
  // the last snapshot's payload flipped.
  const SnapshotInfo last = index->snapshots.back();
  const std::string bytes = testing::ReadFile(log);
  std::string cut = bytes.substr(0, last.offset + last.size + 100);
  cut[last.offset + last.size - 10] ^= 0x20;
  std::ofstream(log, std::ios::binary | std::ios::trunc) << cut;
  fs::remove(dir + "/" + kRunOutcomeName);

  // The reader stops at the damaged frame: the snapshot before it is the last good one.
  std::string note;
  const RunResult resumed = Resume(dir, &note);
  REQUIRE(resumed.ok());
  CHECK(note.find("corrupt frame at offset " + std::to_string(last.offset)) != std::string::npos);
  CHECK(note.find("resuming from the last snapshot before it") != std::string::npos);
  RequireSameFiles(whole, dir);
}

TEST_CASE("a snapshot that reads but does not restore is passed over, with a note") {
  const ScenarioSpec spec = Scenario();
  const std::string whole = RunWhole(spec, "whole-junk");
  const std::string dir = RunWhole(spec, "junk");
  const std::string log = dir + "/" + kRunLogName;
  Result<LogIndex> index = IndexLog(log);
  REQUIRE(index.ok());
  const SnapshotInfo last = index->snapshots.back();
  {
    // The log as it was up to the last snapshot, then a snapshot frame whose checksums hold
    // but whose state is not one (a writer's bug, not the disk's), and no trailer.
    Result<std::unique_ptr<LogWriter>> writer =
        LogWriter::Continue(log, last.offset, last.events_before, last.frames_before);
    REQUIRE(writer.ok());
    const std::vector<std::uint8_t> junk(64, 0xab);
    (*writer)->WriteSnapshot(last.time, 6, junk);
    REQUIRE((*writer)->ok());
  }
  fs::remove(dir + "/" + kRunOutcomeName);
  std::string note;
  const RunResult resumed = Resume(dir, &note);
  REQUIRE(resumed.ok());
  CHECK(note.find("passed over a damaged snapshot (at step " + std::to_string(last.time / kStep)) !=
        std::string::npos);
  RequireSameFiles(whole, dir);
}

TEST_CASE("what cannot be resumed is refused with its reason") {
  const ScenarioSpec spec = Scenario();
  SECTION("a complete run") {
    const RunResult r = Resume(RunWhole(spec, "complete"));
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().failure == RunFailure::kBadInput);
    CHECK(r.error().message.ends_with("is complete: nothing to resume"));
  }
  SECTION("a log of another engine version") {
    const std::string dir = RunStopped(spec, "other-engine", 5);
    const std::string log = dir + "/" + kRunLogName;
    Result<LogIndex> index = IndexLog(log);
    REQUIRE(index.ok());
    LogHeader header = index->header;
    header.engine_version = "0.0.0-other";
    REQUIRE(LogWriter::Create(log, header).ok());  // the same run's header, another engine
    const RunResult r = Resume(dir);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find("was written by medea engine 0.0.0-other") != std::string::npos);
  }
  SECTION("a log killed before its header") {
    const std::string dir = RunStopped(spec, "empty-log", 5);
    std::ofstream(dir + "/" + kRunLogName, std::ios::binary | std::ios::trunc);
    const RunResult r = Resume(dir);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().failure == RunFailure::kBadInput);
    CHECK(r.error().message.find("is empty, so it has no snapshot to resume from") !=
          std::string::npos);
  }
  SECTION("a log without a snapshot") {
    ScenarioSpec none = spec;
    none.snapshot_every = 0;
    const std::string dir = RunWhole(none, "no-snapshot");
    const std::string log = dir + "/" + kRunLogName;
    const std::string bytes = testing::ReadFile(log);
    std::ofstream(log, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
    fs::remove(dir + "/" + kRunOutcomeName);
    const RunResult r = Resume(dir);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find("has no snapshot to resume from") != std::string::npos);
  }
}

}  // namespace medea
