// The energy rules of the study's configuration (docs/model.md, "Energy" and "Deaths and
// revivals"): the initial level, the revival level set at death, maturity, and the indicators
// that show the energy budget.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "engine/simulation.h"
#include "replay/indicators.h"
#include "test_scenarios.h"

using namespace medea;

namespace {

std::unique_ptr<Simulation> Make(const std::string& name, const std::vector<std::string>& overrides,
                                 std::uint64_t seed, EventSink* sink, std::uint32_t pose_every = 0) {
  Result<ScenarioSpec> spec = testing::ShippedScenario(name, overrides);
  REQUIRE(spec.ok());
  Result<World> world = World::Compile(*spec);
  REQUIRE(world.ok());
  RunOptions options;
  options.seed = seed;
  options.pose_every = pose_every;
  Result<std::unique_ptr<Simulation>> sim = Simulation::Create(std::move(world.value()), options, sink);
  REQUIRE(sim.ok());
  return std::move(sim.value());
}

std::vector<GenerationRow> Rows(const Simulation& sim, const std::vector<Event>& events) {
  std::vector<GenerationRow> rows;
  IndicatorTracker tracker(sim.world().lifetime_time(),
                           CoverageCellCount(sim.world().width(), sim.world().height()),
                           [&](const GenerationRow& row) { rows.push_back(row); });
  for (const Event& e : events) tracker.Record(e);
  tracker.Finish();
  return rows;
}

// Follows every robot through the events of a run logged with a pose every step: whether it is
// active, and how many active steps it has taken since its last revival.
struct MaturityWatch {
  explicit MaturityWatch(std::uint32_t robots)
      : active(robots, 1), revived(robots, 0), since_revival(robots, 0),
        generation_ends(robots, 0), inactive_steps(robots, 0), first_broadcast_seen(robots, 1) {}

  std::vector<std::uint8_t> active;
  std::vector<std::uint8_t> revived;
  std::vector<std::uint32_t> since_revival;    // active steps since the last revival
  std::vector<std::uint32_t> generation_ends;  // selections since the last revival
  std::vector<std::uint32_t> inactive_steps;   // steps spent inactive since the last revival
  std::vector<std::uint8_t> first_broadcast_seen;
  std::size_t revivals = 0;
  std::size_t early_broadcasts = 0;   // by a revived robot within its first N active steps
  std::size_t matured = 0;            // first broadcasts after a revival
  std::size_t matured_at_step_n_plus_1 = 0;
  std::size_t matured_across_generation_end = 0;
  std::size_t matured_after_inactive_steps = 0;

  void Record(const Event& e, std::uint32_t n) {
    if (const auto* b = std::get_if<BirthEvent>(&e)) {
      active[b->robot] = 1;
    } else if (const auto* d = std::get_if<DeathEvent>(&e)) {
      active[d->robot] = 0;
    } else if (const auto* i = std::get_if<InactiveEvent>(&e)) {
      active[i->robot] = 0;
    } else if (const auto* s = std::get_if<SelectionEvent>(&e)) {
      ++generation_ends[s->robot];
    } else if (const auto* r = std::get_if<RevivalEvent>(&e)) {
      revived[r->robot] = 1;
      since_revival[r->robot] = 0;
      generation_ends[r->robot] = 0;
      inactive_steps[r->robot] = 0;
      first_broadcast_seen[r->robot] = 0;
      ++revivals;
    } else if (const auto* p = std::get_if<PoseEvent>(&e)) {
      if (active[p->robot]) {
        ++since_revival[p->robot];
      } else {
        ++inactive_steps[p->robot];
      }
    } else if (const auto* c = std::get_if<ReceptionEvent>(&e)) {
      const RobotId s = c->sender;
      if (!revived[s]) return;
      if (since_revival[s] <= n) ++early_broadcasts;
      if (first_broadcast_seen[s]) return;
      first_broadcast_seen[s] = 1;
      ++matured;
      if (since_revival[s] == n + 1) ++matured_at_step_n_plus_1;
      // The selection at the revival itself is the first generation end.
      if (generation_ends[s] > 1) ++matured_across_generation_end;
      if (inactive_steps[s] > 0) ++matured_after_inactive_steps;
    }
  }
};

// Watches a run for broadcasts by revived robots within their first `silent` active steps.
MaturityWatch WatchMaturity(const std::string& scenario, const std::vector<std::string>& overrides,
                            std::uint64_t seed, std::uint32_t silent) {
  VectorSink sink;
  std::unique_ptr<Simulation> sim = Make(scenario, overrides, seed, &sink, 1);
  sim->Run();
  MaturityWatch watch(sim->robots().count);
  for (const Event& e : sink.events) watch.Record(e, silent);
  return watch;
}

}  // namespace

TEST_CASE("robots start at energy.initial: 100 in commons, 100 at the switch of the free run",
          "[energy]") {
  SECTION("commons") {
    std::unique_ptr<Simulation> sim = Make("commons", {}, 1, nullptr);
    for (double e : sim->robots().energy) CHECK(e == 100.0);
  }
  SECTION("free_run_then_energy, at the end of the free run") {
    std::unique_ptr<Simulation> sim =
        Make("free_run_then_energy", {"run.generations=4", "energy.from_generation=2"}, 1, nullptr);
    const Time lifetime = sim->world().lifetime_time();
    sim->RunUntil(2 * lifetime);
    for (double e : sim->robots().energy) CHECK(e == 100.0);  // held, unspent, until then
    sim->RunUntil(2 * lifetime + 1);                           // the switch and one step
    const RobotTable& robots = sim->robots();
    for (RobotId r = 0; r < robots.count; ++r) {
      INFO("robot " << r);
      CHECK(robots.consumed[r] <= 1.0);
      CHECK(robots.energy[r] == 100.0 + robots.harvested[r] - robots.consumed[r]);
    }
  }
}

TEST_CASE("a robot that dies is set to the revival level at once and keeps it until it revives",
          "[energy]") {
  for (const char* refill : {"at_death", "on_revival"}) {
    INFO("energy.refill = " << refill);
    VectorSink sink;
    std::unique_ptr<Simulation> sim =
        Make("commons", {"run.generations=6", std::string("energy.refill=") + refill}, 2, &sink);
    const bool at_death = std::string(refill) == "at_death";
    const RobotTable& robots = sim->robots();
    std::size_t dead_seen = 0;
    // Every 50 steps, every robot waiting to revive (deaf or listening) holds the level.
    for (Time t = 50 * kStep; sim->RunUntil(t); t += 50 * kStep) {
      for (RobotId r = 0; r < robots.count; ++r) {
        if (!robots.needs_revival[r]) continue;
        ++dead_seen;
        CHECK(robots.energy[r] == (at_death ? 400.0 : 0.0));
      }
    }
    CHECK(dead_seen > 100);
    std::size_t revivals = 0;
    for (const Event& e : sink.events) {
      if (const auto* r = std::get_if<RevivalEvent>(&e)) {
        CHECK(r->energy == 400.0);
        ++revivals;
      }
    }
    CHECK(revivals > 0);
  }
}

TEST_CASE("a revived robot does not broadcast during its first 410 active steps", "[energy]") {
  // With a global radio a robot's first broadcast of a genome nobody has heard reaches every
  // robot that is not deaf, so the first reception from a robot is its first broadcast.
  SECTION("the rule, over a run of commons with a global radio") {
    const MaturityWatch w = WatchMaturity("commons_global_radio", {"run.generations=9"}, 3, 410);
    INFO("revivals " << w.revivals << ", matured " << w.matured << ", across a generation end "
         << w.matured_across_generation_end << ", after inactive steps "
         << w.matured_after_inactive_steps);
    REQUIRE(w.revivals > 10);
    CHECK(w.early_broadcasts == 0);
    REQUIRE(w.matured > 5);
    // Its first broadcast is at its 411th active step exactly: the count went on across the
    // generation end 400 steps after the revival (selecting again did not restart it) ...
    CHECK(w.matured_at_step_n_plus_1 == w.matured);
    CHECK(w.matured_across_generation_end == w.matured);
  }
  SECTION("inactive steps do not count") {
    // Step by step, in the state: a revived robot's silent steps go down by one for each step
    // it takes active, and stay while it is inactive (dead again, or without a genome after an
    // empty list).
    std::unique_ptr<Simulation> sim = Make("commons", {"run.generations=12"}, 4, nullptr);
    const RobotTable& robots = sim->robots();
    std::vector<std::uint32_t> before = robots.silent_steps;
    std::vector<std::uint8_t> waiting = robots.needs_revival;
    std::size_t counted = 0, held = 0, held_with_no_genome = 0, wrong = 0;
    for (Time t = 0; sim->RunUntil(t + 1); t += kStep) {
      for (RobotId r = 0; r < robots.count; ++r) {
        std::uint32_t expected = before[r];
        if (waiting[r] && !robots.needs_revival[r]) expected = 410;  // revived at t
        if (robots.active[r] && expected > 0) {
          --expected;
          ++counted;
        } else if (!robots.active[r] && expected > 0) {
          ++held;
          if (!robots.needs_revival[r]) ++held_with_no_genome;
        }
        wrong += robots.silent_steps[r] != expected;
        before[r] = robots.silent_steps[r];
        waiting[r] = robots.needs_revival[r];
      }
    }
    INFO("counted " << counted << ", held " << held << " (no genome " << held_with_no_genome
         << ")");
    CHECK(wrong == 0);
    CHECK(counted > 1000);
    CHECK(held_with_no_genome > 1000);
  }
  SECTION("without the rule, revived robots broadcast at once") {
    const MaturityWatch w = WatchMaturity("commons_global_radio",
                                          {"run.generations=9", "energy.maturity_steps=0"}, 3, 410);
    CHECK(w.early_broadcasts > 0);
  }
}

TEST_CASE("the energy budget columns add up over a run", "[energy]") {
  VectorSink sink;
  std::unique_ptr<Simulation> sim = Make("commons", {"run.generations=12"}, 4, &sink);
  sim->Run();
  const std::vector<GenerationRow> rows = Rows(*sim, sink.events);
  REQUIRE(rows.size() == 12);
  double harvested = 0.0;
  std::size_t revival_events = 0;
  for (const Event& e : sink.events) {
    if (const auto* h = std::get_if<HarvestEvent>(&e)) harvested += h->gained;
    if (std::holds_alternative<RevivalEvent>(e)) ++revival_events;
  }
  double from_harvests = 0.0, from_revivals = 0.0;
  std::size_t revivals = 0;
  for (const GenerationRow& row : rows) {
    INFO("generation " << row.generation);
    CHECK(row.energy_from_revivals == 400.0 * row.revivals);
    from_harvests += row.energy_from_harvests;
    from_revivals += row.energy_from_revivals;
    revivals += row.revivals;
  }
  REQUIRE(revival_events > 0);
  CHECK(revivals == revival_events);
  CHECK(from_revivals == 400.0 * static_cast<double>(revival_events));
  CHECK(harvested > 1000.0);
  CHECK(from_harvests == Approx(harvested).epsilon(1e-12));
}
