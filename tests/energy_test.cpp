// Food, energy, deaths and revivals (docs/model.md, "Food and energy"): accounting, regrowth, the
// death rules, the harvest formulas, and the behaviour of the two energy scenarios.
#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/food_rules.h"
#include "engine/simulation.h"
#include "replay/indicators.h"
#include "test_scenarios.h"

using namespace medea;

namespace {

struct Run {
  std::unique_ptr<Simulation> sim;
  std::vector<Event> events;
};

Run RunShipped(const std::string& name, const std::vector<std::string>& overrides,
               std::uint64_t seed, std::uint32_t pose_every = 0) {
  Result<ScenarioSpec> spec = testing::ShippedScenario(name, overrides);
  REQUIRE(spec.ok());
  Result<World> world = World::Compile(*spec);
  REQUIRE(world.ok());
  auto sink = std::make_unique<VectorSink>();
  RunOptions options;
  options.seed = seed;
  options.pose_every = pose_every;
  auto sim = Simulation::Create(std::move(world.value()), options, sink.get());
  REQUIRE(sim.ok());
  (*sim)->Run();
  return Run{std::move(sim.value()), std::move(sink->events)};
}

std::vector<GenerationRow> Rows(const Run& run) {
  std::vector<GenerationRow> rows;
  const World& world = run.sim->world();
  IndicatorTracker tracker(world.lifetime_time(), CoverageCellCount(world.width(), world.height()),
                           [&](const GenerationRow& row) { rows.push_back(row); });
  for (const Event& e : run.events) tracker.Record(e);
  tracker.Finish();
  return rows;
}

}  // namespace

TEST_CASE("energy is accounted for over a whole run, robot by robot", "[energy]") {
  const Run run = RunShipped("commons", {"run.generations=12"}, 4);
  const RobotTable& robots = run.sim->robots();
  const ScenarioSpec& spec = run.sim->world().spec();
  std::vector<double> gained(robots.count, 0.0), consumed(robots.count, 0.0),
      refilled(robots.count, 0.0), lost(robots.count, 0.0);
  std::size_t harvests = 0, revivals = 0;
  for (const Event& e : run.events) {
    if (const auto* h = std::get_if<HarvestEvent>(&e)) {
      gained[h->robot] += h->gained;
      lost[h->robot] += h->amount - h->gained;
      CHECK(h->gained <= h->amount);
      ++harvests;
    } else if (const auto* l = std::get_if<LifetimeEvent>(&e)) {
      consumed[l->robot] += l->energy_consumed;
    } else if (const auto* r = std::get_if<RevivalEvent>(&e)) {
      refilled[r->robot] += r->energy;  // a dead robot has 0 left
      ++revivals;
    }
  }
  REQUIRE(harvests > 100);
  REQUIRE(revivals > 0);
  for (RobotId r = 0; r < robots.count; ++r) {
    INFO("robot " << r);
    consumed[r] += robots.consumed[r];  // the lifetime still under way
    double expected = spec.energy_initial + gained[r] - consumed[r] + refilled[r];
    // Refilled at its death (energy.refill), it has not revived yet.
    if (robots.needs_revival[r] && spec.refill == RefillRule::kAtDeath) {
      expected += spec.energy_revival;
    }
    CHECK(robots.energy[r] == Approx(expected).margin(1e-6));
    CHECK(robots.energy[r] >= 0.0);
    CHECK(robots.energy[r] <= spec.energy_max + 1e-9);
  }
}

TEST_CASE("a harvested item is away until its one regrowth, after the scenario's delay",
          "[energy]") {
  SECTION("commons: delay = amount / 50 x EP_LagMax") {
    const Run run = RunShipped("commons", {"run.generations=8", "food.lag_max=200"}, 2);
    std::map<FoodId, Time> back_at;
    std::size_t checked = 0;
    for (const Event& e : run.events) {
      const auto* h = std::get_if<HarvestEvent>(&e);
      if (h == nullptr) continue;
      if (back_at.count(h->item)) CHECK(h->time >= back_at[h->item]);  // never while away
      const double steps = h->amount / 50.0 * 200.0;
      const Time expected = std::max<Time>(1, static_cast<Time>(std::floor(steps * kStep + 0.5)));
      CHECK(h->regrow_at - h->time == expected);
      back_at[h->item] = h->regrow_at;
      ++checked;
    }
    CHECK(checked > 100);
  }
  SECTION("free_run_then_energy: 400 steps below 50 active robots, else 72 n - 3200") {
    const Run run = RunShipped("free_run_then_energy",
                               {"run.generations=6", "energy.from_generation=2"}, 1);
    std::map<FoodId, Time> back_at;
    std::size_t checked = 0;
    for (const Event& e : run.events) {
      const auto* h = std::get_if<HarvestEvent>(&e);
      if (h == nullptr) continue;
      CHECK(h->time >= 2 * 400 * kStep);  // no food during the free run
      if (back_at.count(h->item)) CHECK(h->time >= back_at[h->item]);
      const Time steps = (h->regrow_at - h->time) / kStep;
      CHECK((h->regrow_at - h->time) % kStep == 0);
      const bool below = steps == 400;
      const bool formula = (steps + 3200) % 72 == 0 && (steps + 3200) / 72 >= 50 &&
                           (steps + 3200) / 72 <= 100;
      CHECK((below || formula));
      back_at[h->item] = h->regrow_at;
      ++checked;
    }
    CHECK(checked > 100);
  }
  SECTION("the field's items come back exactly at their regrow time") {
    const Run run = RunShipped("commons", {"run.generations=3"}, 3);
    const Time now = run.sim->now();
    std::map<FoodId, Time> last_back;
    for (const Event& e : run.events) {
      if (const auto* h = std::get_if<HarvestEvent>(&e)) last_back[h->item] = h->regrow_at;
    }
    for (const auto& [item, at] : last_back) {
      INFO("item " << item);
      CHECK(run.sim->food().available(item) == (at <= now));
    }
  }
}

TEST_CASE("a dead robot neither moves, nor broadcasts, nor records genomes while deaf",
          "[energy]") {
  const Run run = RunShipped("commons", {"run.generations=10"}, 5, /*pose_every=*/1);
  const std::uint32_t n = run.sim->robots().count;
  std::vector<int> state(n, 0);  // 0 alive, 1 deaf, 2 listening (dead, still)
  std::vector<double> x(n, 0.0), y(n, 0.0);
  std::size_t deaths = 0, deaf_steps = 0;
  for (const Event& e : run.events) {
    if (const auto* d = std::get_if<DeathEvent>(&e)) {
      state[d->robot] = 1;
      x[d->robot] = -1;
      ++deaths;
    } else if (const auto* i = std::get_if<InactiveEvent>(&e)) {
      if (state[i->robot] == 1) state[i->robot] = 2;
    } else if (const auto* b = std::get_if<BirthEvent>(&e)) {
      state[b->robot] = 0;
    } else if (const auto* r = std::get_if<ReceptionEvent>(&e)) {
      CHECK(state[r->receiver] != 1);  // deaf
      CHECK(state[r->sender] == 0);    // only the living broadcast
    } else if (const auto* p = std::get_if<PoseEvent>(&e)) {
      if (state[p->robot] == 0) continue;
      if (x[p->robot] < 0) {
        x[p->robot] = p->x;
        y[p->robot] = p->y;
      }
      CHECK(p->x == x[p->robot]);
      CHECK(p->y == y[p->robot]);
      ++deaf_steps;
    }
  }
  CHECK(deaths > 10);
  CHECK(deaf_steps > 1000);
}

TEST_CASE("harvest formulas follow docs/model.md", "[energy]") {
  ScenarioSpec spec;
  spec.energy_enabled = true;
  spec.energy_max = 800;
  spec.food_value = 50;
  SECTION("fraction: E = h x 50, gain min(E, room), cost max(0, min(50, room) - E)") {
    spec.harvest = HarvestMode::kFraction;
    HarvestOutcome o = ComputeHarvest(spec, 700, 0.4);
    CHECK(o.amount == Approx(20));
    CHECK(o.gained == Approx(20));
    CHECK(o.altruism_cost == Approx(30));
    o = ComputeHarvest(spec, 790, 1.0);  // room 10: greedy loses 40 to the cap
    CHECK(o.amount == Approx(50));
    CHECK(o.gained == Approx(10));
    CHECK(o.altruism_cost == 0);
  }
  SECTION("fixed cost: E = max(0, min(50, room) - cost)") {
    spec.harvest = HarvestMode::kFixedCost;
    spec.fixed_cost = 15;
    HarvestOutcome o = ComputeHarvest(spec, 700, 0.0);
    CHECK(o.amount == Approx(35));
    CHECK(o.altruism_cost == Approx(15));
    o = ComputeHarvest(spec, 790, 0.0);  // room 10 < cost
    CHECK(o.amount == 0);
    CHECK(o.altruism_cost == Approx(10));
  }
  SECTION("h = 1 with fixed cost 0 is the greedy harvest") {
    for (double energy : {0.0, 400.0, 760.0, 790.0, 800.0}) {
      spec.harvest = HarvestMode::kFixedCost;
      spec.fixed_cost = 0;
      const HarvestOutcome fixed = ComputeHarvest(spec, energy, 0.0);
      spec.harvest = HarvestMode::kFraction;
      const HarvestOutcome greedy = ComputeHarvest(spec, energy, 1.0);
      CHECK(fixed.gained == greedy.gained);
      CHECK(fixed.altruism_cost == 0);
      CHECK(greedy.altruism_cost == 0);
    }
  }
  SECTION("regrowth delays") {
    spec.regrow = RegrowRule::kActiveRobots;
    CHECK(RegrowDelay(spec, 100, 49, 0) == 400 * kStep);
    CHECK(RegrowDelay(spec, 100, 50, 0) == 400 * kStep);
    CHECK(RegrowDelay(spec, 100, 100, 0) == 4000 * kStep);
    spec.regrow = RegrowRule::kHarvestFraction;
    CHECK(RegrowDelay(spec, 25, 0, 400) == 200 * kStep);
    CHECK(RegrowDelay(spec, 1e-9, 0, 25) == 1);
  }
}

TEST_CASE("commons without maturity survives 100 generations at EP_LagMax 25",
          "[energy][behaviour]") {
  // With maturity (energy.maturity_steps = 410, the shipped value) seeds 1 to 3 die out within 7
  // generations: most robots die before they feed, and revived ones cannot pass genomes on
  // until they have fed. Without it seed 1 lives on revivals (seeds 2 and 3 die out even then:
  // starting at 100 is harsh too).
  const Run run = RunShipped("commons", {"run.generations=100", "energy.maturity_steps=0"}, 1);
  CHECK(run.sim->extinction_time() < 0);
  const std::vector<GenerationRow> rows = Rows(run);
  REQUIRE(rows.size() == 100);
  double active = 0;
  for (std::size_t g = 90; g < 100; ++g) active += rows[g].active_robots;
  CHECK(active / 10 >= 20);  // seeds 1 to 3 gave 46 to 84
  CHECK(rows.back().harvests > 0);
  CHECK(rows.back().area_covered > 0);
}

TEST_CASE("free_run_then_energy: many active robots in the free run, fewer after the switch",
          "[energy][behaviour]") {
  // The switch moved from generation 75 to 10 to keep the test short; seeds 1 to 3 gave 82 to
  // 97 active before and 55 to 59 after.
  for (std::uint64_t seed : {1u, 2u}) {
    const Run run = RunShipped("free_run_then_energy",
                               {"run.generations=20", "energy.from_generation=10"}, seed);
    const std::vector<GenerationRow> rows = Rows(run);
    REQUIRE(rows.size() == 20);
    double before = 0, after = 0;
    for (std::size_t g = 5; g < 10; ++g) before += rows[g].active_robots / 5.0;
    for (std::size_t g = 12; g < 20; ++g) after += rows[g].active_robots / 8.0;
    INFO("seed " << seed << ": before " << before << ", after " << after);
    CHECK(before >= 75);
    CHECK(after <= 70);
    CHECK(after < before - 15);
    for (std::size_t g = 0; g < 10; ++g) CHECK(rows[g].harvests == 0);
  }
}
