// RunToDirectory without a process: the files of a complete run, the log that holds the same
// events as a run in memory, and bad input that gives its error and writes nothing.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "events/log_reader.h"
#include "replay_test_util.h"
#include "runs/run_directory.h"
#include "runs/run_to_directory.h"
#include "scenario/scenario_text.h"
#include "test_scenarios.h"

namespace medea {
namespace {

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("medea_runs_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

std::vector<std::string> Lines(const std::string& path) {
  std::istringstream text(testing::ReadFile(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  return lines;
}

// Everything a crowded arena keeps out: one obstacle as thick as the arena is high.
ScenarioSpec NoFreeSpace() {
  ScenarioSpec spec = testing::SmallTwoSuns();
  spec.obstacles = {{{0.0, spec.height / 2}, {spec.width, spec.height / 2}, 2 * spec.height}};
  return spec;
}

}  // namespace

TEST_CASE("RunToDirectory writes the log, scenario, indicators and outcome of a complete run") {
  const ScenarioSpec spec = testing::SmallTwoSuns(20, 3);
  RunDirectoryOptions options;
  options.out_dir = TempDir("complete");
  std::vector<std::uint32_t> seen;
  options.on_generation = [&](const RunProgress& progress) {
    CHECK(progress.generations == 3);
    seen.push_back(progress.row.generation);
  };
  const RunResult result = RunToDirectory(spec, 5, options);
  REQUIRE(result.ok());
  const RunSummary& summary = result.summary();
  CHECK(seen == std::vector<std::uint32_t>{0, 1, 2});
  CHECK(summary.generations == 3);
  CHECK(summary.robot_count == 20);
  CHECK(summary.end_time == 3 * StepsToTime(spec.lifetime));
  CHECK_FALSE(summary.extinction_time.has_value());
  CHECK(summary.log_path == options.out_dir + "/" + kRunLogName);
  CHECK(RunIsComplete(options.out_dir));

  CHECK(testing::ReadFile(summary.scenario_path) == CanonicalScenarioText(spec));
  const std::vector<std::string> rows = Lines(summary.indicators_path);
  REQUIRE(rows.size() == 1 + 3);
  CHECK(rows[0] == IndicatorCsvHeader());
  const std::vector<std::string> outcome = Lines(summary.outcome_path);
  REQUIRE(outcome.size() == 2);
  CHECK(outcome[0] == kOutcomeCsvHeader);
  CHECK(outcome[1] == "survived,,," + std::to_string(summary.robots_with_genome_at_end) + "," +
                          std::to_string(summary.end_time));

  // The events held while the simulation was created reach the log first, in order: the log is
  // the run in memory, event for event.
  Result<LogContents> log = ReadLog(summary.log_path);
  REQUIRE(log.ok());
  CHECK(log->header.seed == 5);
  CHECK(log->header.scenario_text == CanonicalScenarioText(spec));
  CHECK(log->events == testing::RunEvents(spec, 5));
  CHECK(summary.log_events == log->events.size());
}

TEST_CASE("RunToDirectory without a log removes one left by an earlier run") {
  const ScenarioSpec spec = testing::SmallTwoSuns(20, 1);
  RunDirectoryOptions options;
  options.out_dir = TempDir("no_log");
  REQUIRE(RunToDirectory(spec, 1, options).ok());
  REQUIRE(std::filesystem::exists(options.out_dir + "/" + kRunLogName));
  options.write_log = false;
  const RunResult result = RunToDirectory(spec, 1, options);
  REQUIRE(result.ok());
  CHECK(result.summary().log_path.empty());
  CHECK(result.summary().log_events == 0);
  CHECK_FALSE(std::filesystem::exists(options.out_dir + "/" + kRunLogName));
  CHECK(std::filesystem::exists(result.summary().outcome_path));
  CHECK_FALSE(RunIsComplete(options.out_dir));
}

TEST_CASE("a scenario the world rejects gives its error, named, and writes nothing") {
  ScenarioSpec spec = testing::SmallTwoSuns();
  spec.robot_count = 100000;
  RunDirectoryOptions options;
  options.out_dir = TempDir("rejected");
  options.scenario_name = "crowded.toml";
  const RunResult result = RunToDirectory(spec, 1, options);
  REQUIRE_FALSE(result.ok());
  CHECK(result.error().failure == RunFailure::kBadInput);
  CHECK(result.error().message.rfind("crowded.toml: invalid scenario: robots.count = 100000 robots", 0) == 0);
  CHECK_FALSE(std::filesystem::exists(options.out_dir));
}

TEST_CASE("a scenario whose robots cannot be placed fails at creation and writes nothing") {
  RunDirectoryOptions options;
  options.out_dir = TempDir("unplaceable");
  bool called = false;
  options.on_generation = [&](const RunProgress&) { called = true; };
  const RunResult result = RunToDirectory(NoFreeSpace(), 1, options);
  REQUIRE_FALSE(result.ok());
  CHECK(result.error().failure == RunFailure::kBadInput);
  CHECK(result.error().message.rfind("cannot place robot 0 on free space", 0) == 0);
  CHECK_FALSE(std::filesystem::exists(options.out_dir));
  CHECK_FALSE(called);
}

TEST_CASE("an output directory that cannot be created is bad input, an unwritable log is not") {
  const std::string root = TempDir("blocked");
  std::filesystem::create_directories(root);
  std::ofstream(root + "/file") << "in the way";
  RunDirectoryOptions options;
  options.out_dir = root + "/file/run";
  const RunResult blocked = RunToDirectory(testing::SmallTwoSuns(20, 1), 1, options);
  REQUIRE_FALSE(blocked.ok());
  CHECK(blocked.error().failure == RunFailure::kBadInput);
  CHECK(blocked.error().message.rfind("cannot create output directory " + options.out_dir + ": ", 0) == 0);

  // A directory where the log should be: the run cannot write it.
  options.out_dir = root + "/log_is_a_dir";
  std::filesystem::create_directories(options.out_dir + "/" + kRunLogName);
  const RunResult unwritable = RunToDirectory(testing::SmallTwoSuns(20, 1), 1, options);
  REQUIRE_FALSE(unwritable.ok());
  CHECK(unwritable.error().failure == RunFailure::kWriteFailed);
  CHECK_FALSE(std::filesystem::exists(options.out_dir + "/" + kRunScenarioName));
  CHECK_FALSE(RunIsComplete(options.out_dir));
}

}  // namespace medea

namespace medea {

// A run that fails part-way (here its progress callback throws, as a bad_alloc would) leaves no
// outcome.csv, even in a directory that held a complete run before: outcome.csv marks a run
// complete, and the earlier run's would describe another run.
TEST_CASE("a run that fails part-way never leaves a directory that looks complete") {
  const ScenarioSpec spec = testing::SmallTwoSuns(20, 3);
  RunDirectoryOptions options;
  options.out_dir = TempDir("failed_over_complete");
  REQUIRE(RunToDirectory(spec, 5, options).ok());
  REQUIRE(RunIsComplete(options.out_dir));

  options.on_generation = [](const RunProgress& progress) {
    if (progress.row.generation == 1) throw std::runtime_error("stopped part-way");
  };
  CHECK_THROWS_AS(RunToDirectory(spec, 6, options), std::runtime_error);
  CHECK_FALSE(std::filesystem::exists(std::filesystem::path(options.out_dir) / kRunOutcomeName));
  CHECK_FALSE(RunIsComplete(options.out_dir));
  CHECK(Lines(options.out_dir + "/" + kRunIndicatorsName).size() == 3);  // header, 0 and 1
}

}  // namespace medea
