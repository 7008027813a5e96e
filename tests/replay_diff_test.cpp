// medea diff as a library: identical logs are identical; a divergence injected at a known event
// is found (after skipping the identical frames) and named; one log ending early, different
// headers and the drift summary are reported.
#include <catch2/catch.hpp>

#include "replay/diff.h"
#include "replay_test_util.h"

namespace medea {
namespace {

using testing::ReplayTempPath;
using testing::RunEvents;
using testing::RunHeader;
using testing::SmallTwoSuns;
using testing::WriteEvents;

// The index of the first reception after the n-th checkpoint.
std::size_t FirstReceptionAfterCheckpoint(const std::vector<Event>& events, int n) {
  int seen = 0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (std::holds_alternative<CheckpointEvent>(events[i])) ++seen;
    if (seen >= n && std::holds_alternative<ReceptionEvent>(events[i])) return i;
  }
  FAIL("no reception after checkpoint " << n);
  return 0;
}

TEST_CASE("diff reports two logs of the same run as identical", "[replay]") {
  const ScenarioSpec spec = SmallTwoSuns(20, 4);
  const std::string a = ReplayTempPath("same_a.mlog");
  const std::string b = ReplayTempPath("same_b.mlog");
  testing::WriteRunLog(a, spec, 4);
  testing::WriteRunLog(b, spec, 4);
  auto report = DiffLogs(a, b);
  REQUIRE(report.ok());
  CHECK(report->Identical());
  CHECK(report->header_differences.empty());
  CHECK(report->events_matched == RunEvents(spec, 4).size());
  CHECK(report->frames_skipped > 0);
  CHECK(DiffExitCode(*report) == 0);
  CHECK_THAT(FormatDiffReport(a, b, *report), Catch::Contains("identical"));
}

TEST_CASE("diff finds a divergence injected at a known event and names it", "[replay]") {
  const ScenarioSpec spec = SmallTwoSuns(20, 6);
  const std::vector<Event> events = RunEvents(spec, 1);
  const std::size_t k = FirstReceptionAfterCheckpoint(events, 3);
  std::vector<Event> changed = events;
  std::get<ReceptionEvent>(changed[k]).sigma += 1e-9;

  const std::string a = ReplayTempPath("inject_a.mlog");
  const std::string b = ReplayTempPath("inject_b.mlog");
  WriteEvents(a, RunHeader(spec, 1), events);
  WriteEvents(b, RunHeader(spec, 1), changed);
  auto report = DiffLogs(a, b);
  testing::RequireDivergenceAt(report, k, events[k], changed[k]);
  const Divergence& d = *report->divergence;
  REQUIRE(d.fields.size() == 1);
  CHECK(d.fields[0].name == "sigma");
  // The checkpoint just before it is the last that agreed, and earlier frames were skipped as
  // identical bytes without being decoded.
  REQUIRE(d.last_agreeing_checkpoint);
  int checkpoints = 0;
  for (std::size_t i = 0; i < k; ++i) {
    if (const auto* c = std::get_if<CheckpointEvent>(&events[i])) {
      ++checkpoints;
      if (checkpoints == 3) CHECK(*d.last_agreeing_checkpoint == *c);
    }
  }
  CHECK(report->frames_skipped >= 2);
  CHECK(report->events_skipped > 0);
  CHECK(report->events_skipped <= k);
  // Only one event changed: the drift is nil and every later checkpoint agrees.
  CHECK(report->kinds_after_a == report->kinds_after_b);
  REQUIRE(!report->checkpoints_after.empty());
  for (const CheckpointPair& c : report->checkpoints_after) CHECK(c.a == c.b);
  CHECK(DiffExitCode(*report) == 1);

  const std::string text = FormatDiffReport(a, b, *report);
  CHECK_THAT(text, Catch::Contains("first divergent event: #" + std::to_string(k) + " at t=" +
                                   std::to_string(EventTime(events[k])) + ", reception"));
  CHECK_THAT(text, Catch::Contains("sigma: A"));
  CHECK_THAT(text, Catch::Contains("headers: the same run"));
}

TEST_CASE("diff of runs with different seeds names the seed and the drift", "[replay]") {
  const ScenarioSpec spec = SmallTwoSuns(20, 4);
  const std::string a = ReplayTempPath("seed1.mlog");
  const std::string b = ReplayTempPath("seed2.mlog");
  testing::WriteRunLog(a, spec, 1);
  testing::WriteRunLog(b, spec, 2);
  auto report = DiffLogs(a, b);
  REQUIRE(report.ok());
  REQUIRE(report->header_differences.size() == 1);
  CHECK(report->header_differences[0] == "seed: 1 vs 2");
  REQUIRE(report->divergence);
  CHECK(report->divergence->index == 0);  // the first birth's weights already differ
  CHECK(report->checkpoints_after.size() == 4);
  CHECK(DiffExitCode(*report) == 1);
  const std::string text = FormatDiffReport(a, b, *report);
  CHECK_THAT(text, Catch::Contains("active robots at the checkpoints"));
  CHECK_THAT(text, Catch::Contains("digests differ at 4 of the 4 checkpoints"));
}

TEST_CASE("diff reports a truncated log that is a prefix of the other as ending early",
          "[replay]") {
  const ScenarioSpec spec = SmallTwoSuns(20, 4);
  const std::vector<Event> events = RunEvents(spec, 1);
  const std::string a = ReplayTempPath("full.mlog");
  const std::string b = ReplayTempPath("prefix.mlog");
  WriteEvents(a, RunHeader(spec, 1), events);
  {
    auto writer = LogWriter::Create(b, RunHeader(spec, 1));
    REQUIRE(writer.ok());
    for (std::size_t i = 0; i < events.size() / 2; ++i) (*writer)->Record(events[i]);
    (*writer)->Abandon();
  }
  auto report = DiffLogs(a, b);
  REQUIRE(report.ok());
  REQUIRE(report->divergence);
  CHECK(report->divergence->a);
  CHECK(!report->divergence->b);
  CHECK(report->status_b.end == LogEnd::kTruncated);
  CHECK(DiffExitCode(*report) == 1);
  CHECK_THAT(FormatDiffReport(a, b, *report), Catch::Contains("B ends here: TRUNCATED"));
}

TEST_CASE("diff fails on a file that is not a log, naming it", "[replay]") {
  const std::string a = ReplayTempPath("real.mlog");
  testing::WriteRunLog(a, SmallTwoSuns(10, 1), 1);
  auto report = DiffLogs(a, ReplayTempPath("missing.mlog"));
  REQUIRE(!report.ok());
  CHECK_THAT(report.error(), Catch::Contains("missing.mlog"));
}

}  // namespace
}  // namespace medea

namespace medea {
namespace {

Divergence DivergeAtSecond(DivergenceFinder finder) {
  const Event same = CheckpointEvent{1000, 7, 3};
  const Event a = CheckpointEvent{2000, 8, 3};
  const Event b = CheckpointEvent{2000, 9, 3};
  finder.Match(&same, &same);
  REQUIRE_FALSE(finder.Match(&a, &b));
  return *finder.divergence();
}

}  // namespace

TEST_CASE("the last checkpoint that agreed: none is said apart from the streams' start",
          "[replay]") {
  // Entered from the start, a divergence before any agreeing checkpoint has none.
  const Event shared = EnvironmentChangeEvent{};
  DivergenceFinder from_start;
  const Event a = CheckpointEvent{1000, 1, 1};
  const Event b = CheckpointEvent{1000, 2, 1};
  from_start.Match(&shared, &shared);
  REQUIRE_FALSE(from_start.Match(&a, &b));
  CHECK_THAT(FormatDivergence(*from_start.divergence(), "A", "B"),
             Catch::Contains("none (the streams part before the first checkpoint)"));
  // Entered at a snapshot or a branch point, the checkpoints before were not compared.
  for (const DivergenceFinder& entered : {DivergenceFinder(390), DivergenceFinder(0, true)}) {
    DivergenceFinder finder = entered;
    finder.Match(&shared, &shared);
    REQUIRE_FALSE(finder.Match(&a, &b));
    const std::string text = FormatDivergence(*finder.divergence(), "A", "B");
    CHECK_THAT(text, Catch::Contains("none among the events compared"));
    CHECK_THAT(text, !Catch::Contains("before the first checkpoint"));
  }
  // A checkpoint that agreed is named whichever way the streams were entered.
  const Divergence later = DivergeAtSecond(DivergenceFinder(390));
  REQUIRE(later.last_agreeing_checkpoint);
  CHECK(later.last_agreeing_checkpoint->time == 1000);
}

}  // namespace medea
