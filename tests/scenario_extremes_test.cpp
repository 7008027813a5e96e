// Every numeric scenario key at the bounds the parser documents (scenario/scenario_keys.h), and
// seeded random scenarios drawn within them: each must run briefly or be refused with an error,
// never crash. CI runs these under AddressSanitizer and UndefinedBehaviorSanitizer too
// (build-asan), which is where a value that reaches memory corruption or an overflow shows.
// MEDEA_EXTREMES_TRACE=1 prints each scenario tried on stderr (to find the one that hangs).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "engine/coverage_map.h"
#include "engine/simulation.h"
#include "engine/world.h"
#include "replay/indicators.h"
#include "runs/scenario_files.h"
#include "scenario/scenario_keys.h"

namespace medea {
namespace {

const std::string kSource = MEDEA_SOURCE_DIR;

// The bases the keys are tried on: with energy and food (asynchronous, obstacles), without
// (two suns, asynchronous clocks with drift), and (1+1)-RESTART-ONLINE (obstacles, no radio).
const std::vector<std::string> kBases = {
    kSource + "/scenarios/golden/commons_30x8.toml",
    kSource + "/scenarios/golden/two_suns_async_20x10.toml",
    kSource + "/scenarios/golden/one_plus_one_restart_4x40.toml"};

bool IsOnePlusOne(const std::string& base) { return base.find("one_plus_one") != std::string::npos; }

// A key of the other algorithm's table is refused by design ([medea] in a (1+1) scenario,
// [one_plus_one] in a mEDEA one): it is tried on the bases of its own algorithm.
bool KeyFits(const std::string& base, const NumericKey& key) {
  if (key.path.starts_with("medea.")) return !IsOnePlusOne(base);
  if (key.path.starts_with("one_plus_one.")) return IsOnePlusOne(base);
  return true;
}

// Few robots and short generations (evaluations), so that a brief run crosses a period's end.
std::vector<std::string> Short(const std::string& base) {
  if (IsOnePlusOne(base)) {
    return {"robots.count=6", "one_plus_one.evaluation_steps=12", "one_plus_one.recovery_steps=2",
            "run.generations=2"};
  }
  return {"robots.count=6", "medea.lifetime=12", "run.generations=2"};
}
constexpr std::int64_t kStepsPerRun = 30;

// "key=value" in TOML for --set. The obstacle key stands for each obstacle's thickness: it is
// set on one inline obstacle that replaces the base's.
std::string Override(const NumericKey& key, double value) {
  const std::string text =
      key.type == KeyType::kNumber ? fmt::format("{}", value) : fmt::format("{:.0f}", value);
  if (key.path == "world.obstacle.thickness") {
    return fmt::format("world.obstacle=[{{a=[100.0, 100.0], b=[300.0, 120.0], thickness={}}}]",
                       text);
  }
  return fmt::format("{}={}", key.path, text);
}

std::string Joined(const std::vector<std::string>& overrides) {
  std::string text;
  for (const std::string& o : overrides) text += " --set " + o;
  return text;
}

enum class Outcome { kRefused, kRan };

// Parses, compiles and creates the scenario, then runs it for at most kStepsPerRun steps with
// the indicators computed from its events. A refusal must say why.
Outcome TryScenario(const std::string& base, const std::vector<std::string>& overrides,
                    std::uint64_t seed) {
  if (std::getenv("MEDEA_EXTREMES_TRACE")) std::fprintf(stderr, "%s\n", Joined(overrides).c_str());
  Result<ScenarioSpec> spec = LoadScenarioFile(base, overrides);
  if (!spec) {
    CHECK_FALSE(spec.error().empty());
    return Outcome::kRefused;
  }
  Result<World> world = World::Compile(*spec);
  if (!world) {
    CHECK_FALSE(world.error().empty());
    return Outcome::kRefused;
  }
  const Time lifetime = world->lifetime_time();
  std::uint64_t rows = 0;
  IndicatorTracker tracker(lifetime, CoverageCellCount(world->width(), world->height()),
                           [&](const GenerationRow&) { ++rows; });
  RunOptions options;
  options.seed = seed;
  Result<std::unique_ptr<Simulation>> sim =
      Simulation::Create(std::move(world.value()), options, &tracker);
  if (!sim) {
    CHECK_FALSE(sim.error().empty());
    return Outcome::kRefused;
  }
  (*sim)->RunUntil(StepsToTime(kStepsPerRun));
  tracker.Finish();
  CHECK((*sim)->now() <= StepsToTime(kStepsPerRun));
  return Outcome::kRan;
}


}  // namespace

TEST_CASE("the table of numeric keys has finite bounds that its own range contains") {
  REQUIRE(ScenarioNumericKeys().size() >= 40);
  for (const NumericKey& key : ScenarioNumericKeys()) {
    INFO(key.path);
    CHECK(std::isfinite(key.min));
    CHECK(std::isfinite(key.max));
    CHECK(key.Contains(key.Lowest()));
    CHECK(key.Contains(key.Highest()));
    CHECK(&NumericKeyOf(key.path) == &key);
  }
}

TEST_CASE("every numeric key runs briefly or is refused at its minimum and maximum") {
  std::uint64_t ran = 0;
  for (const std::string& base : kBases) {
    for (const NumericKey& key : ScenarioNumericKeys()) {
      if (!KeyFits(base, key)) continue;
      for (const double value : {key.Lowest(), key.Highest()}) {
        std::vector<std::string> overrides = Short(base);
        overrides.push_back(Override(key, value));
        INFO(base << Joined(overrides));
        ran += TryScenario(base, overrides, 1) == Outcome::kRan ? 1 : 0;
      }
    }
  }
  // Most extremes are runnable: a table or engine change that refuses them all would show here.
  CHECK(ran >= ScenarioNumericKeys().size());
}

namespace {

// Peak resident memory of this process in MB (each test case runs in a process of its own).
double PeakMegabytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::strtod(line.c_str() + 6, nullptr) / 1024;
  }
  return 0;
}

}  // namespace

TEST_CASE("the largest documented arena runs a generation in memory that follows the robots") {
  for (const std::string& base : {kBases[0], kBases[1]}) {
    INFO(base);
    Result<ScenarioSpec> spec = LoadScenarioFile(
        base, {"robots.count=4", "world.width=1000000", "world.height=1000000", "medea.lifetime=20",
               "run.generations=1"});
    REQUIRE(spec.ok());
    Result<World> world = World::Compile(*spec);
    REQUIRE(world.ok());
    Result<std::unique_ptr<Simulation>> sim = Simulation::Create(std::move(world.value()), {}, nullptr);
    REQUIRE(sim.ok());
    (*sim)->Run();
    CHECK((*sim)->now() == StepsToTime(20));
    const CoverageMap& coverage = (*sim)->coverage();
    CHECK(coverage.total_cells() == 62500000000ULL);
    for (RobotId r = 0; r < 4; ++r) {
      // At most one new cell per step (one visit each), and the set's table sized by what it
      // holds, not by the arena's 6.25e10 cells.
      CHECK(coverage.visited(r) >= 1);
      CHECK(coverage.visited(r) <= 21);
      CHECK(coverage.cells(r).capacity() <= 64);
    }
  }
  // The grids over the arena have bounded cells (MinGridCell): no memory grows with the area
  // (a bitmap of the cells per robot took 31 GB). The bound leaves room for the shadow memory
  // of sanitizer builds (about 200 MB there, under 200 in a Release build).
  CHECK(PeakMegabytes() < 400);
}

TEST_CASE("a run whose length in time units would overflow is refused") {
  for (const std::vector<std::string>& overrides :
       {std::vector<std::string>{"medea.lifetime=4294967295", "run.generations=4294967295"},
        std::vector<std::string>{"medea.lifetime=4294967295", "sun.switch_every_generations=4294967295"}}) {
    INFO(Joined(overrides));
    Result<ScenarioSpec> spec = LoadScenarioFile(kBases[1], overrides);
    REQUIRE(spec.ok());
    Result<World> world = World::Compile(*spec);
    REQUIRE_FALSE(world.ok());
    CHECK_THAT(world.error(), Catch::Contains("at most 1e+15"));
  }
}

// A value drawn within a key's documented range: either bound, or a value between them, evenly
// spread in magnitude (log-uniform) so that small and large values both come up.
double DrawWithin(const NumericKey& key, std::mt19937_64& rng) {
  const std::uint64_t pick = rng() % 4;
  if (pick == 0) return key.Lowest();
  if (pick == 1) return key.Highest();
  const double lo = key.Lowest();
  const double hi = key.Highest();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double value = 0;
  if (lo > 0) {
    value = std::exp(std::log(lo) + unit(rng) * (std::log(hi) - std::log(lo)));
  } else {
    const double magnitude = std::exp(unit(rng) * std::log1p(hi - lo)) - 1;
    value = std::clamp(lo + magnitude, lo, hi);
  }
  if (key.type != KeyType::kNumber) value = std::floor(value);
  return std::clamp(value, lo, hi);
}

// The keys whose size is the run's cost, kept within a brief run's budget (a scenario at the
// top of every one of them at once takes gigabytes and minutes: the test above tries each top
// alone).
double WithinBudget(const NumericKey& key, double value) {
  if (key.path == "robots.count") return std::min(value, 40.0);
  if (key.path == "food.count") return std::min(value, 5000.0);
  if (key.path == "controller.hidden") return std::min(value, 50.0);
  if (key.path == "world.width" || key.path == "world.height") return std::min(value, 4000.0);
  // Near 1, a RESTART-ONLINE robot out of re-evaluations restarts about 1 / (1 - p) times in a row.
  if (key.path == "one_plus_one.p_reevaluate") return std::min(value, 0.9);
  return value;
}

// MEDEA_SOAK_SCENARIOS sets how many (default 50).
TEST_CASE("seeded random scenarios within the documented ranges run briefly or are refused") {
  const char* count_text = std::getenv("MEDEA_SOAK_SCENARIOS");
  const int count = count_text != nullptr ? std::atoi(count_text) : 50;
  std::mt19937_64 rng(16);
  int ran = 0;
  for (int i = 0; i < count; ++i) {
    const std::string& base = kBases[rng() % kBases.size()];
    std::vector<std::string> overrides;
    for (const NumericKey& key : ScenarioNumericKeys()) {
      if (rng() % 8 != 0 || !KeyFits(base, key)) continue;
      overrides.push_back(Override(key, WithinBudget(key, DrawWithin(key, rng))));
    }
    INFO("scenario " << i << ": " << base << Joined(overrides));
    ran += TryScenario(base, overrides, rng()) == Outcome::kRan ? 1 : 0;
  }
  if (std::getenv("MEDEA_EXTREMES_TRACE")) std::fprintf(stderr, "%d of %d ran\n", ran, count);
  INFO(ran << " of " << count << " ran");
  CHECK(ran > 0);
}

}  // namespace medea
