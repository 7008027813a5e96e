// medea dump as a library: kinds and time filters, the header, and a clear error for an unknown
// kind name.
#include <catch2/catch.hpp>

#include <sstream>

#include "replay/dump.h"
#include "replay/event_text.h"
#include "replay_test_util.h"

namespace medea {
namespace {

using testing::ReplayTempPath;
using testing::RunEvents;
using testing::SmallTwoSuns;

int Lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST_CASE("an unknown kind name is an error listing the valid ones", "[replay]") {
  auto kinds = ParseEventKinds("birth,births");
  REQUIRE(!kinds.ok());
  CHECK_THAT(kinds.error(), Catch::Contains("\"births\""));
  CHECK_THAT(kinds.error(), Catch::Contains("birth, reception, selection"));
  auto good = ParseEventKinds("checkpoint,pose");
  REQUIRE(good.ok());
  CHECK(good->count() == 2);
}

TEST_CASE("dump prints every event, or those of the kinds and times asked for", "[replay]") {
  const ScenarioSpec spec = SmallTwoSuns(20, 4);
  const std::string path = ReplayTempPath("dump.mlog");
  testing::WriteRunLog(path, spec, 1);
  const std::vector<Event> events = RunEvents(spec, 1);

  std::ostringstream all;
  auto status = DumpLog(path, {}, all);
  REQUIRE(status.ok());
  CHECK(status->end == LogEnd::kComplete);
  std::string expected;
  for (const Event& e : events) expected += FormatEvent(e) + "\n";
  CHECK(all.str() == expected);

  DumpOptions options;
  options.kinds = *ParseEventKinds("checkpoint");
  options.from = 200000;  // lifetime 100 steps: checkpoints every 100000
  options.to = 300000;
  options.header = true;
  std::ostringstream some;
  REQUIRE(DumpLog(path, options, some).ok());
  const std::string text = some.str();
  CHECK(text.starts_with("# format: 1.2\n"));
  std::string filtered;
  for (const Event& e : events) {
    const Time t = EventTime(e);
    if (std::holds_alternative<CheckpointEvent>(e) && t >= 200000 && t <= 300000) {
      filtered += FormatEvent(e) + "\n";
    }
  }
  CHECK(Lines(filtered) == 2);
  CHECK(text.ends_with(filtered));
  CHECK(text.find("\nt=") == text.size() - filtered.size() - 1);
}

}  // namespace
}  // namespace medea
