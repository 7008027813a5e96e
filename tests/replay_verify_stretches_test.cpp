// verify in stretches (replay/verify_stretches.h): the same verdict as the serial verify, on
// any number of threads, and on a log with a divergence injected into one stretch, the same
// first divergent event, context and counts.
#include <catch2/catch.hpp>

#include <filesystem>

#include "events/log_reader.h"
#include "events/log_writer.h"
#include "replay/verify.h"
#include "replay/verify_stretches.h"
#include "replay_test_util.h"
#include "runs/run_to_directory.h"

using namespace medea;

namespace {

// A run with a snapshot after every generation, dense enough to live through all 8.
std::string RunWithSnapshots() {
  const ScenarioSpec spec = testing::SmallDenseTwoSuns(8, 1);
  RunDirectoryOptions options;
  options.out_dir = testing::ReplayTempPath("stretches");
  std::filesystem::remove_all(options.out_dir);
  REQUIRE(RunToDirectory(spec, 9, options).ok());
  return options.out_dir + "/run.mlog";
}

// The log again, with the event at index `k` changed and its snapshots where they were.
std::string WithChangedEvent(const std::string& path, std::uint64_t k) {
  Result<LogIndex> index = IndexLog(path);
  REQUIRE(index.ok());
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open(path);
  REQUIRE(reader.ok());
  const std::string out = path + ".changed";
  Result<std::unique_ptr<LogWriter>> writer = LogWriter::Create(out, index->header);
  REQUIRE(writer.ok());
  std::size_t next_snapshot = 0;
  std::uint64_t at = 0;
  Event event;
  while ((*reader)->Next(&event)) {
    if (at == k) {
      auto* reception = std::get_if<ReceptionEvent>(&event);
      REQUIRE(reception != nullptr);
      reception->sigma += 0.001;
    }
    (*writer)->Record(event);
    ++at;
    const auto& snapshots = index->snapshots;
    if (next_snapshot < snapshots.size() && snapshots[next_snapshot].events_before == at) {
      Result<SnapshotContents> s = (*reader)->ReadSnapshot(snapshots[next_snapshot]);
      REQUIRE(s.ok());
      (*writer)->WriteSnapshot(s->time, s->generation, s->state);
      ++next_snapshot;
    }
  }
  REQUIRE((*writer)->Finish().ok());
  return out;
}

// The index of the first reception after event `from`.
std::uint64_t ReceptionAfter(const std::string& path, std::uint64_t from) {
  Result<LogContents> log = ReadLog(path);
  REQUIRE(log.ok());
  for (std::uint64_t i = from; i < log->events.size(); ++i) {
    if (std::holds_alternative<ReceptionEvent>(log->events[i])) return i;
  }
  FAIL("no reception");
  return 0;
}

void RequireSameReport(const VerifyReport& a, const VerifyReport& b) {
  CHECK(a.events_matched == b.events_matched);
  CHECK(a.checkpoints_matched == b.checkpoints_matched);
  CHECK(a.log_status.end == b.log_status.end);
  REQUIRE(a.divergence.has_value() == b.divergence.has_value());
  if (!a.divergence) return;
  CHECK(a.divergence->index == b.divergence->index);
  CHECK(a.divergence->a == b.divergence->a);
  CHECK(a.divergence->b == b.divergence->b);
  CHECK(a.divergence->context == b.divergence->context);
  CHECK(a.divergence->last_agreeing_checkpoint == b.divergence->last_agreeing_checkpoint);
}

}  // namespace

TEST_CASE("verify in stretches agrees with the serial verify on every thread count") {
  const std::string log = RunWithSnapshots();
  Result<LogIndex> index = IndexLog(log);
  REQUIRE(index.ok());
  REQUIRE(index->snapshots.size() == 7);  // after generations 1 to 7
  Result<VerifyReport> serial = VerifyLog(log);
  REQUIRE(serial.ok());
  REQUIRE(serial->Identical());
  for (unsigned jobs : {1u, 2u, 3u, 8u}) {
    INFO("jobs " << jobs);
    Result<VerifyReport> parallel = VerifyLogInStretches(log, {.jobs = jobs});
    REQUIRE(parallel.ok());
    RequireSameReport(*serial, *parallel);
  }
}

TEST_CASE("verify in stretches finds an injected divergence at the serial verify's event") {
  const std::string log = RunWithSnapshots();
  Result<LogIndex> index = IndexLog(log);
  REQUIRE(index.ok());
  // In the fourth stretch (between the snapshots after generations 3 and 4), and right at the
  // start of a stretch, where the context comes from the stretch before.
  for (std::size_t s : {3u, 5u}) {
    const std::uint64_t from = index->snapshots[s - 1].events_before;
    const std::uint64_t k = ReceptionAfter(log, s == 3 ? from + 200 : from);
    const std::string changed = WithChangedEvent(log, k);
    Result<VerifyReport> serial = VerifyLog(changed);
    REQUIRE(serial.ok());
    REQUIRE(serial->divergence);
    CHECK(serial->divergence->index == k);
    for (unsigned jobs : {2u, 4u}) {
      INFO("stretch " << s << ", jobs " << jobs);
      Result<VerifyReport> parallel = VerifyLogInStretches(changed, {.jobs = jobs});
      REQUIRE(parallel.ok());
      RequireSameReport(*serial, *parallel);
    }
    // A window before the damage passes; one over it finds the same event.
    Result<VerifyReport> before = VerifyLogInStretches(changed, {.jobs = 2, .to_generation = 1});
    REQUIRE(before.ok());
    CHECK_FALSE(before->divergence);
    CHECK(before->window);
    Result<VerifyReport> over =
        VerifyLogInStretches(changed, {.jobs = 2, .from_generation = 2, .to_generation = 6});
    REQUIRE(over.ok());
    REQUIRE(over->divergence);
    CHECK(over->divergence->index == k);
  }
}

TEST_CASE("verify in stretches refuses a window past the run's last generation") {
  const std::string log = RunWithSnapshots();  // 8 generations: 0 to 7
  CHECK(VerifyLogInStretches(log, {.jobs = 1, .to_generation = 7}).ok());
  CHECK(VerifyLogInStretches(log, {.jobs = 1, .from_generation = 7}).ok());
  Result<VerifyReport> past = VerifyLogInStretches(log, {.jobs = 1, .to_generation = 8});
  REQUIRE(!past.ok());
  CHECK_THAT(past.error(), Catch::Contains("--to 8 is past the run's last generation, 7"));
  Result<VerifyReport> from = VerifyLogInStretches(log, {.jobs = 1, .from_generation = 8});
  REQUIRE(!from.ok());
  CHECK_THAT(from.error(), Catch::Contains("--from 8 is past the run's last generation, 7"));
}

TEST_CASE("verify in stretches of a log cut right after its last snapshot says it is truncated") {
  // Cut inside the events frame that follows the last snapshot: that frame is not in the index,
  // so the last stretch has no frame of its own to start from.
  const std::string log = RunWithSnapshots();
  Result<LogIndex> index = IndexLog(log);
  REQUIRE(index.ok());
  const SnapshotInfo& last = index->snapshots.back();
  const std::string cut = log + ".cut";
  std::filesystem::copy_file(log, cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, last.offset + last.size + 40);
  Result<VerifyReport> serial = VerifyLog(cut);
  REQUIRE(serial.ok());
  REQUIRE(serial->log_status.end == LogEnd::kTruncated);
  for (unsigned jobs : {1u, 2u}) {
    INFO("jobs " << jobs);
    Result<VerifyReport> parallel = VerifyLogInStretches(cut, {.jobs = jobs});
    REQUIRE(parallel.ok());
    RequireSameReport(*serial, *parallel);
    CHECK(parallel->log_status.offset == serial->log_status.offset);
  }
  Result<VerifyReport> window = VerifyLogInStretches(cut, {.jobs = 1, .from_generation = 7});
  REQUIRE(window.ok());
  CHECK(window->log_status.end == LogEnd::kTruncated);
  CHECK(window->events_matched == 0);
  REQUIRE(window->window);
  CHECK(window->window->first == last.time);
}
