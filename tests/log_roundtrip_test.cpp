// Writing and reading the event log: every field survives, output is deterministic, frames
// close where the format says, and an unfinished writer leaves a readable prefix.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "events/log_reader.h"
#include "events/log_writer.h"

namespace medea {
namespace {

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("medea_log_roundtrip_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

LogHeader SampleHeader() {
  LogHeader header;
  header.engine_version = "0.1.0";
  header.scenario_text = "name = \"two_suns\"\nrobots = 20\n";
  header.scenario_hash = 0x0123456789ABCDEFull;
  header.seed = 42;
  header.pose_every = 10;
  return header;
}

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kDenorm = std::numeric_limits<double>::denorm_min();

// One event of every kind, with extreme values in every field that can hold them.
std::vector<Event> EveryKind() {
  std::vector<double> weights(67);
  for (std::size_t i = 0; i < weights.size(); ++i) weights[i] = (double(i) - 33.0) / 7.0;
  return {
      BirthEvent{0, 0, 0, kNoGenome, 0, 0.1, BirthCause::kInitial, {}},
      BirthEvent{12000, 3, 105, 42, 2, 0.135, BirthCause::kSelection, weights},
      BirthEvent{std::numeric_limits<Time>::max(), ~RobotId{0}, kNoGenome - 1, 7,
                 ~std::uint32_t{0}, -kMax, BirthCause::kInjected, {-0.0, kDenorm, -kInf, kInf}},
      BirthEvent{std::numeric_limits<Time>::min(), 1, 2, kNoGenome, 0, kDenorm,
                 BirthCause::kRestart, {1e-300, -1e300}},
      ReceptionEvent{13000, 4, 3, 105, -0.5},
      ReceptionEvent{-1, 0, ~RobotId{0}, kNoGenome, kInf},
      SelectionEvent{400000, 3, 105, 17, 99, SelectionKind::kKinTournament},
      SelectionEvent{400000, 4, kNoGenome, 1, 105, SelectionKind::kRandom},
      InactiveEvent{800000, 5, kNoGenome, 4},
      InactiveEvent{800000, 6, 77, 1},
      RestartEvent{1200000, 5, 5},
      DeathEvent{1300000, 8, 120},
      RevivalEvent{1700000, 8, 500.0},
      HarvestEvent{1800000, 9, 1999, 37.5, 12.25, -1e-17, 2200000},
      EnvironmentChangeEvent{2000000, EnvironmentChangeKind::kSunMove, 1.0},
      EnvironmentChangeEvent{2000001, EnvironmentChangeKind::kSetupSwitch, 0.0},
      EnvironmentChangeEvent{2000002, EnvironmentChangeKind::kPressure, 105.0},
      PoseEvent{2000003, 11, 1023.999999, -0.0, -3.141592653589793},
      CheckpointEvent{2400000, 0xFFFFFFFFFFFFFFFFull, 100},
      CheckpointEvent{2400001, 0, 0},
      LifetimeEvent{2400002, 12, 105, 400, 34048, 1e-300, -kInf},
      LifetimeEvent{2400003, 13, kNoGenome, 0, 1, 0.0, 0.0},
  };
}

void WriteLog(const std::string& path, const LogHeader& header, const std::vector<Event>& events,
              const LogWriterOptions& options = {}) {
  auto writer = LogWriter::Create(path, header, options);
  REQUIRE(writer.ok());
  for (const Event& e : events) (*writer)->Record(e);
  REQUIRE((*writer)->Finish().ok());
}

// A run-like stream: receptions, births, checkpoints every `checkpoint_every` events.
std::vector<Event> RunLike(int count, int checkpoint_every) {
  std::vector<Event> events;
  for (int i = 0; i < count; ++i) {
    const Time t = 1000 * (i / 10);
    if ((i + 1) % checkpoint_every == 0) {
      events.push_back(CheckpointEvent{t, std::uint64_t(i) * 0x9E3779B97F4A7C15ull, 50});
    } else if (i % 20 == 0) {
      events.push_back(BirthEvent{t, RobotId(i % 50), GenomeId(i), GenomeId(i / 2), 3, 0.1,
                                  BirthCause::kSelection, std::vector<double>(67, i * 0.01)});
    } else {
      events.push_back(ReceptionEvent{t, RobotId(i % 50), RobotId((i * 7) % 50), GenomeId(i / 3),
                                      0.05 + i * 1e-6});
    }
  }
  return events;
}

}  // namespace

TEST_CASE("every event kind round-trips with all its fields", "[log]") {
  const std::string path = TempPath("every_kind.medealog");
  const std::vector<Event> events = EveryKind();
  WriteLog(path, SampleHeader(), events);

  auto log = ReadLog(path);
  REQUIRE(log.ok());
  CHECK(log->status.end == LogEnd::kComplete);
  CHECK(log->status.events == events.size());
  REQUIRE(log->events == events);
  // operator== cannot see the sign of zero: check it bit for bit.
  const auto& pose = std::get<PoseEvent>(log->events[17]);
  CHECK(std::signbit(pose.y));
  const auto& odd = std::get<BirthEvent>(log->events[2]);
  CHECK(std::signbit(odd.weights[0]));
}

TEST_CASE("NaN survives the round trip bit for bit", "[log]") {
  const std::string path = TempPath("nan.medealog");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WriteLog(path, SampleHeader(), {PoseEvent{1, 2, nan, -nan, 0.0}});
  auto log = ReadLog(path);
  REQUIRE(log.ok());
  REQUIRE(log->events.size() == 1);
  const auto& pose = std::get<PoseEvent>(log->events[0]);
  CHECK(std::memcmp(&pose.x, &nan, sizeof nan) == 0);
  CHECK(std::isnan(pose.y));
  CHECK(std::signbit(pose.y));
}

TEST_CASE("the header round-trips, provenance and branch point included", "[log]") {
  const std::string path = TempPath("header.medealog");
  LogHeader header = SampleHeader();
  header.provenance = "built by hand\non a test";
  header.parent_log_hash = 0xfedcba9876543210ULL;
  header.branch_time = -7;  // any value round-trips, even one no branch has
  header.branch_generation = 4294967295u;
  WriteLog(path, header, {});
  auto log = ReadLog(path);
  REQUIRE(log.ok());
  CHECK(log->header == header);
  CHECK(log->header.format_major == kFormatMajor);
  CHECK(log->header.format_minor == kFormatMinor);
  CHECK(log->status.end == LogEnd::kComplete);
  CHECK(log->events.empty());
}

TEST_CASE("empty and very long weight vectors round-trip", "[log]") {
  const std::string path = TempPath("weights.medealog");
  std::vector<double> huge(300000);
  for (std::size_t i = 0; i < huge.size(); ++i) huge[i] = std::sin(double(i)) * 1e3;
  const std::vector<Event> events = {
      BirthEvent{0, 1, 1, kNoGenome, 0, 0.1, BirthCause::kInitial, {}},
      BirthEvent{1, 2, 2, 1, 1, 0.2, BirthCause::kSelection, huge},
      BirthEvent{2, 3, 3, 2, 2, 0.3, BirthCause::kSelection, huge},
      BirthEvent{3, 4, 4, kNoGenome, 0, 0.4, BirthCause::kRestart, {}},
  };
  WriteLog(path, SampleHeader(), events);
  auto log = ReadLog(path);
  REQUIRE(log.ok());
  CHECK(log->status.end == LogEnd::kComplete);
  CHECK(log->events == events);
}

TEST_CASE("the same header and events give a byte-identical file", "[log]") {
  const std::string a = TempPath("same_a.medealog");
  const std::string b = TempPath("same_b.medealog");
  const std::vector<Event> events = RunLike(20000, 4000);
  WriteLog(a, SampleHeader(), events);
  WriteLog(b, SampleHeader(), events);
  const std::string bytes = Slurp(a);
  CHECK(bytes.size() > 1000);
  CHECK(bytes == Slurp(b));
}

TEST_CASE("a frame closes at every checkpoint and at the event cap", "[log]") {
  const std::string path = TempPath("frames.medealog");
  const std::vector<Event> events = RunLike(10000, 3000);  // checkpoints at 2999, 5999, 8999
  LogWriterOptions options;
  options.frame_events = 1000;
  WriteLog(path, SampleHeader(), events, options);

  auto index = IndexLog(path);
  REQUIRE(index.ok());
  CHECK(index->status.end == LogEnd::kComplete);
  std::vector<std::uint64_t> firsts;
  for (const FrameInfo& f : index->frames) firsts.push_back(f.first_event);
  // 1000 per frame, except that a checkpoint closes its frame and the next starts after it.
  const std::vector<std::uint64_t> expected = {0,    1000, 2000, 3000, 4000, 5000,
                                               6000, 7000, 8000, 9000};
  CHECK(firsts == expected);
  for (const FrameInfo& f : index->frames) {
    const std::size_t last = f.first_event + f.event_count - 1;
    CHECK(f.first_time == EventTime(events[f.first_event]));
    CHECK(f.last_time == EventTime(events[last]));
    if ((last + 1) % 3000 == 0) CHECK(std::holds_alternative<CheckpointEvent>(events[last]));
  }
  CHECK(index->status.events == events.size());
}

TEST_CASE("a checkpoint ends its frame even before the event cap", "[log]") {
  const std::string path = TempPath("checkpoint_frames.medealog");
  std::vector<Event> events;
  for (int i = 0; i < 25; ++i) {
    events.push_back(ReceptionEvent{i, 1, 2, GenomeId(i), 0.1});
    if (i % 10 == 9) events.push_back(CheckpointEvent{i, GenomeId(i), 3});
  }
  WriteLog(path, SampleHeader(), events);
  auto index = IndexLog(path);
  REQUIRE(index.ok());
  REQUIRE(index->frames.size() == 3);
  CHECK(index->frames[0].event_count == 11);
  CHECK(index->frames[1].event_count == 11);
  CHECK(index->frames[2].event_count == 5);
}

TEST_CASE("frames can be read one by one and revisited with Seek", "[log]") {
  const std::string path = TempPath("seek.medealog");
  const std::vector<Event> events = RunLike(5000, 1000);
  WriteLog(path, SampleHeader(), events);

  auto reader = LogReader::Open(path);
  REQUIRE(reader.ok());
  std::vector<FrameInfo> frames;
  std::vector<Event> all;
  FrameInfo frame;
  std::vector<Event> batch;
  while ((*reader)->ReadFrame(&frame, &batch)) {
    CHECK(frame.event_count == batch.size());
    CHECK(frame.first_event == all.size());
    CHECK(std::holds_alternative<CheckpointEvent>(batch.back()));
    all.insert(all.end(), batch.begin(), batch.end());
    frames.push_back(frame);
  }
  CHECK((*reader)->status().end == LogEnd::kComplete);
  CHECK(all == events);
  REQUIRE(frames.size() == 5);

  (*reader)->Seek(frames[3]);
  std::vector<Event> rest;
  Event e;
  while ((*reader)->Next(&e)) rest.push_back(e);
  CHECK((*reader)->status().end == LogEnd::kComplete);
  CHECK(rest == std::vector<Event>(events.begin() + 3000, events.end()));
}

TEST_CASE("a writer destroyed without Finish leaves a truncated log of all its events", "[log]") {
  const std::string path = TempPath("unfinished.medealog");
  const std::vector<Event> events = RunLike(2500, 1000);
  {
    auto writer = LogWriter::Create(path, SampleHeader());
    REQUIRE(writer.ok());
    for (const Event& e : events) (*writer)->Record(e);
  }
  auto log = ReadLog(path);
  REQUIRE(log.ok());
  CHECK(log->status.end == LogEnd::kTruncated);
  CHECK(log->status.offset == std::filesystem::file_size(path));
  CHECK(log->events == events);
}

TEST_CASE("an abandoned writer leaves exactly its closed frames", "[log]") {
  const std::string path = TempPath("abandoned.medealog");
  const std::vector<Event> events = RunLike(2500, 1000);  // frames close at 1000 and 2000
  auto writer = LogWriter::Create(path, SampleHeader());
  REQUIRE(writer.ok());
  for (const Event& e : events) (*writer)->Record(e);
  (*writer)->Abandon();
  auto log = ReadLog(path);
  REQUIRE(log.ok());
  CHECK(log->status.end == LogEnd::kTruncated);
  CHECK(log->status.frames == 2);
  CHECK(log->status.events == 2000);
  CHECK(log->events == std::vector<Event>(events.begin(), events.begin() + 2000));
}

TEST_CASE("a writer killed with SIGKILL leaves every closed frame readable", "[log]") {
  const std::string path = TempPath("killed.medealog");
  const std::vector<Event> events = RunLike(3500, 1000);  // 3 closed frames + 500 pending
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    auto writer = LogWriter::Create(path, SampleHeader());
    if (!writer.ok()) ::_exit(2);
    for (const Event& e : events) (*writer)->Record(e);
    ::raise(SIGKILL);
    ::_exit(3);  // not reached
  }
  int wstatus = 0;
  REQUIRE(::waitpid(child, &wstatus, 0) == child);
  REQUIRE(WIFSIGNALED(wstatus));
  CHECK(WTERMSIG(wstatus) == SIGKILL);

  auto log = ReadLog(path);
  REQUIRE(log.ok());
  CHECK(log->status.end == LogEnd::kTruncated);
  CHECK(log->status.frames == 3);
  CHECK(log->events == std::vector<Event>(events.begin(), events.begin() + 3000));
}

TEST_CASE("the writer refuses options outside the format's limits", "[log]") {
  LogWriterOptions options;
  options.frame_events = kMaxFrameEvents + 1;
  auto writer = LogWriter::Create(TempPath("bad_options.medealog"), SampleHeader(), options);
  CHECK_FALSE(writer.ok());
  auto nowhere = LogWriter::Create("/nonexistent-dir/x.medealog", SampleHeader());
  REQUIRE_FALSE(nowhere.ok());
  CHECK_THAT(nowhere.error(), Catch::Contains("/nonexistent-dir/x.medealog"));
}

}  // namespace medea
