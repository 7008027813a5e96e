// BranchToDirectory, the what-if branch of `medea run --from LOG --at G`: without changes it
// reproduces its parent after the branch point; with changes it verifies on its own and diff
// reports where it branched; what cannot be branched is refused with its reason.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <vector>

#include "events/log_reader.h"
#include "replay/diff.h"
#include "replay/verify.h"
#include "replay/verify_stretches.h"
#include "runs/run_directory.h"
#include "runs/run_to_directory.h"
#include "test_scenarios.h"

namespace medea {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("medea_branch_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  return dir.string();
}

// A parent run of 8 generations with a snapshot every 2; its log's path.
std::string Parent(const std::string& name) {
  RunDirectoryOptions options;
  options.out_dir = TempDir(name);
  REQUIRE(RunToDirectory(testing::SmallDenseTwoSuns(8, 2), 3, options).ok());
  return options.out_dir + "/" + kRunLogName;
}

RunResult Branch(const std::string& parent, std::uint32_t at, std::vector<std::string> overrides,
                 const std::string& out, std::string* note = nullptr) {
  BranchSpec branch;
  branch.parent_log = parent;
  branch.at_generation = at;
  branch.overrides = std::move(overrides);
  RunDirectoryOptions options;
  options.out_dir = out;
  std::string ignored;
  return BranchToDirectory(branch, options, note != nullptr ? note : &ignored);
}

std::vector<Event> Events(const std::string& log) {
  Result<LogContents> contents = ReadLog(log);
  REQUIRE(contents.ok());
  REQUIRE(contents->status.end == LogEnd::kComplete);
  return contents->events;
}

std::string RefusalOf(const RunResult& result) {
  REQUIRE_FALSE(result.ok());
  CHECK(result.error().failure == RunFailure::kBadInput);
  return result.error().message;
}

}  // namespace

TEST_CASE("a branch without changes has its parent's events after the branch point") {
  const std::string parent = Parent("parent");
  const std::string out = TempDir("same");
  // Generation 5 falls between snapshots: the branch goes on from the one at generation 4.
  REQUIRE(Branch(parent, 5, {}, out).ok());
  const std::string log = out + "/" + kRunLogName;
  Result<LogIndex> index = IndexLog(log);
  REQUIRE(index.ok());
  CHECK(index->header.is_branch());
  CHECK(index->header.branch_generation == 4);
  REQUIRE_FALSE(index->snapshots.empty());
  CHECK(index->snapshots.front().events_before == 0);

  Result<LogIndex> parent_index = IndexLog(parent);
  REQUIRE(parent_index.ok());
  const SnapshotInfo* from = nullptr;
  for (const SnapshotInfo& s : parent_index->snapshots) {
    if (s.time == index->header.branch_time) from = &s;
  }
  REQUIRE(from != nullptr);
  const std::vector<Event> all = Events(parent);
  const std::vector<Event> after(all.begin() + static_cast<std::ptrdiff_t>(from->events_before),
                                 all.end());
  CHECK(Events(log) == after);
  // indicators.csv: the parent's rows before the branch point, then the same rows after it.
  const std::string parent_dir = fs::path(parent).parent_path().string();
  for (const char* file : {kRunIndicatorsName, kRunOutcomeName, kRunScenarioName}) {
    INFO(file);
    CHECK(testing::ReadFile(parent_dir + "/" + file) == testing::ReadFile(out + "/" + file));
  }

  Result<VerifyReport> verified = VerifyLog(log);
  REQUIRE(verified.ok());
  CHECK(verified->Identical());
  CHECK(verified->events_matched == after.size());
  ParallelVerifyOptions parallel;
  parallel.jobs = 2;
  Result<VerifyReport> stretches = VerifyLogInStretches(log, parallel);
  REQUIRE(stretches.ok());
  CHECK(stretches->Identical());
  CHECK(stretches->events_matched == after.size());

  Result<DiffReport> diff = DiffLogs(parent, log);
  REQUIRE(diff.ok());
  REQUIRE(diff->branch.has_value());
  CHECK(diff->branch->b_is_branch);
  CHECK(diff->branch->generation == 4);
  CHECK(diff->branch->same_state);
  CHECK_FALSE(diff->divergence.has_value());
  CHECK(diff->events_matched == after.size());
  CHECK(DiffExitCode(*diff) == 0);
}

TEST_CASE("a branch with a changed key verifies on its own and diff reports its branch point") {
  const std::string parent = Parent("parent_changed");
  const std::string out = TempDir("wider_radio");
  REQUIRE(Branch(parent, 4, {"medea.radio_radius=90"}, out).ok());
  const std::string log = out + "/" + kRunLogName;
  Result<VerifyReport> verified = VerifyLog(log);
  REQUIRE(verified.ok());
  CHECK(verified->Identical());

  Result<DiffReport> diff = DiffLogs(parent, log);
  REQUIRE(diff.ok());
  REQUIRE(diff->branch.has_value());
  CHECK(diff->branch->same_state);
  REQUIRE(diff->divergence.has_value());
  CHECK(DiffExitCode(*diff) == 1);
  const std::string text = FormatDiffReport(parent, log, *diff);
  CHECK_THAT(text, Catch::Contains("B is a branch of A from generation 4"));
  CHECK_THAT(text, Catch::Contains("radio_radius"));
  // The other way round the parent is B.
  Result<DiffReport> reversed = DiffLogs(log, parent);
  REQUIRE(reversed.ok());
  REQUIRE(reversed->branch.has_value());
  CHECK_FALSE(reversed->branch->b_is_branch);
  CHECK(reversed->divergence.has_value());
}

TEST_CASE("what cannot be branched is refused, and leaves no complete directory") {
  const std::string parent = Parent("parent_refusals");
  const std::string out = TempDir("refused");
  CHECK_THAT(RefusalOf(Branch(parent, 1, {}, out)),
             Catch::Contains("no snapshot at or before generation 1: its first is at generation 2"));
  CHECK_THAT(RefusalOf(Branch(parent, 4, {"robots.count=31"}, out)),
             Catch::Contains("cannot change what sizes the state"));
  CHECK_THAT(RefusalOf(Branch(parent, 6, {"run.generations=5"}, out)),
             Catch::Contains("at or past the end of the changed scenario's run"));
  CHECK_THAT(RefusalOf(Branch(parent, 4, {"medea.no_such_key=1"}, out)),
             Catch::Contains("no_such_key"));
  CHECK_THAT(RefusalOf(Branch(parent, 4, {}, fs::path(parent).parent_path().string())),
             Catch::Contains("would overwrite the parent log"));
  CHECK_FALSE(fs::exists(out + "/" + kRunOutcomeName));

  const std::string child = TempDir("child");
  REQUIRE(Branch(parent, 4, {}, child).ok());
  CHECK_THAT(RefusalOf(Branch(child + "/" + kRunLogName, 6, {}, TempDir("grandchild"))),
             Catch::Contains("is itself a branch"));
  // A branch cut short, as a kill leaves it, still cannot be resumed: its indicators start
  // with the parent's rows, which its own log cannot give again.
  RunDirectoryOptions resume;
  resume.out_dir = child;
  fs::remove(child + "/" + kRunOutcomeName);
  const std::string child_log = child + "/" + kRunLogName;
  fs::resize_file(child_log, fs::file_size(child_log) - 64);
  CHECK_THAT(RefusalOf(ResumeInDirectory(resume, nullptr)), Catch::Contains("cannot be resumed"));
}

}  // namespace medea
