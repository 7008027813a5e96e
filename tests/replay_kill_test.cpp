// A run into a directory (RunToDirectory, what `medea run` does) killed with SIGKILL mid-way
// leaves a log that reads as a prefix ending at a checkpoint, and that prefix verifies against a
// re-run.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "events/log_reader.h"
#include "replay/verify.h"
#include "runs/run_to_directory.h"
#include "runs/scenario_files.h"
#include "replay_test_util.h"

namespace medea {
namespace {

TEST_CASE("a run killed with SIGKILL leaves a log that is a prefix ending at a checkpoint",
          "[replay]") {
  const std::string dir = testing::ReplayTempPath("killed_run");
  const std::string path = dir + "/run.mlog";
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // Far longer than the test waits: the kill always lands mid-way.
    Result<ScenarioSpec> spec = LoadScenarioFile(
        std::string(MEDEA_SOURCE_DIR) + "/scenarios/golden/two_suns_20x10.toml", {"run.generations=100000"});
    if (!spec) ::_exit(2);
    RunDirectoryOptions options;
    options.out_dir = dir;
    (void)RunToDirectory(*spec, 1, options);
    ::_exit(3);
  }
  // Wait for a few closed frames (one per generation here), then kill.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::size_t frames = 0;
  while (frames < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    Result<LogIndex> index = IndexLog(path);
    if (index.ok()) frames = index->frames.size();
  }
  ::kill(child, SIGKILL);
  int wstatus = 0;
  REQUIRE(::waitpid(child, &wstatus, 0) == child);
  REQUIRE(WIFSIGNALED(wstatus));
  CHECK(WTERMSIG(wstatus) == SIGKILL);
  REQUIRE(frames >= 3);

  Result<LogContents> log = ReadLog(path);
  REQUIRE(log.ok());
  CHECK(log->status.end == LogEnd::kTruncated);
  REQUIRE(!log->events.empty());
  // 20 robots make far fewer than a frame's 4096 events per generation, so frames close only at
  // checkpoints: the prefix ends with one.
  CHECK(std::holds_alternative<CheckpointEvent>(log->events.back()));
  CHECK(log->status.offset <= std::filesystem::file_size(path));

  auto report = VerifyLog(path);
  REQUIRE(report.ok());
  CHECK(!report->divergence);
  CHECK(report->log_status.end == LogEnd::kTruncated);
  CHECK(report->events_matched == log->events.size());
  CHECK(VerifyExitCode(*report) == 0);
}

}  // namespace
}  // namespace medea
