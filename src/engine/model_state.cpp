#include "engine/model_state.h"

#include "engine/prefetch_line.h"
#include "engine/state_digest.h"

namespace medea {
namespace {

// The digest reads each robot's state in one long chain of dependent mixes, so what it reads
// anywhere in memory (its weights, its visited cells, the weights its list refers to) is asked
// for a robot or two ahead, while the chain runs; the columns themselves are read front to back.
void PrefetchRobot(const ModelState& state, std::uint32_t row) {
  const RobotTable& robots = state.robots;
  const std::span<const double> weights = robots.Weights(row);
  PrefetchBytes(weights.data(), weights.size_bytes());
  const std::span<const double> previous = robots.PreviousWeights(row);
  PrefetchBytes(previous.data(), previous.size_bytes());
  state.coverage.cells(row).PrefetchTable();
  robots.lists[row].PrefetchEntries();
}

// One robot's part of the digest: r is the row that holds robot id.
void DigestRobot(const ModelState& state, RobotId id, std::uint32_t r, bool maturity_rule,
                 Digest64* d) {
  const RobotTable& robots = state.robots;
  d->AddDouble(robots.position[r].x);
  d->AddDouble(robots.position[r].y);
  d->AddDouble(robots.heading[r]);
  d->Add(robots.active[r]);
  d->Add(robots.genome[r]);
  d->AddDouble(robots.sigma[r]);
  d->Add(robots.depth[r]);
  d->AddDoubles(robots.Weights(r));
  d->Add(robots.has_previous[r]);
  d->AddDoubles(robots.PreviousWeights(r));
  d->Add(robots.inactive_generations[r]);
  d->AddDouble(robots.energy[r]);
  d->Add(robots.deaf[r]);
  d->Add(robots.needs_revival[r]);
  // Only when the rule is on, so that the digests of runs without it stay what they were.
  if (maturity_rule) d->Add(robots.silent_steps[r]);
  d->Add(robots.active_steps[r]);
  d->AddDouble(robots.harvested[r]);
  d->AddDouble(robots.consumed[r]);
  // The visited cells as a set (a snapshot restores the set, not the order of the visits),
  // at a cost proportional to what the robot visited, not to the arena.
  d->Add(state.coverage.visited(r));
  d->Add(state.coverage.cells(r).OrderFreeHash());
  d->Add(static_cast<std::uint64_t>(robots.period[id]));
  d->Add(robots.steps[r]);
  d->Add(robots.epoch[id]);
  d->Add(robots.genome_draws[r]);
  d->Add(robots.selection_draws[r]);
  d->Add(robots.mutation_draws[r]);
  const GenomeList& list = robots.lists[r];
  d->Add(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    d->Add(list.entry(i).id);
    d->Add(list.entry(i).sender);
    d->AddDouble(list.entry(i).sigma);
    d->Add(list.entry(i).depth);
    d->AddDoubles(list.weights(i));
  }
}

// Only in a (1+1) run, so that mEDEA digests stay what they were before there was a choice.
void DigestOnePlusOne(const OnePlusOneTable& o, const StorageOrder& order, Digest64* d) {
  for (RobotId id = 0; id < o.count; ++id) {
    const std::uint32_t r = order.row_of(id);
    d->Add(o.champion[r]);
    d->Add(o.champion_depth[r]);
    d->AddDouble(o.champion_fitness[r]);
    d->AddDoubles(o.ChampionWeights(r));
    d->Add(o.reevaluations[r]);
    d->Add(o.evaluating_champion[r]);
    d->AddDouble(o.fitness[r]);
    d->Add(o.choice_rng[r].counter());
    d->Add(o.mutation_rng[r].counter());
    d->Add(o.genome_rng[r].counter());
  }
}

// Empty without the reality gap, so that the digests of other runs stay what they were.
void DigestRealityGap(const RealityGapState& gap, const StorageOrder& order, Digest64* d) {
  for (RobotId id = 0; id < gap.offline_steps.size(); ++id) {
    d->Add(gap.offline_steps[order.row_of(id)]);
  }
  for (const std::vector<double>* pairs : {&gap.sun_seen, &gap.sun_sample}) {
    for (RobotId id = 0; 2 * std::size_t{id} < pairs->size(); ++id) {
      d->AddDouble((*pairs)[2 * std::size_t{order.row_of(id)}]);
      d->AddDouble((*pairs)[2 * std::size_t{order.row_of(id)} + 1]);
    }
  }
  for (RobotId id = 0; id < gap.sun_sample_due.size(); ++id) {
    d->Add(gap.sun_sample_due[order.row_of(id)]);
  }
}

}  // namespace

std::uint64_t DigestOf(const ModelState& state, bool maturity_rule) {
  const RobotTable& robots = state.robots;
  Digest64 d;
  d.Add(static_cast<std::uint64_t>(state.now));
  d.Add(state.next_genome_id);
  d.Add(state.sun_index);
  d.Add(state.energy_phase);
  d.Add(state.lag_max);
  d.Add(state.active_count);
  d.Add(static_cast<std::uint64_t>(state.extinction_time));
  d.Add(state.step_order_rng.counter());
  // Robot by robot in id order, whatever row holds each (engine/storage_order.h).
  const StorageOrder& order = robots.order;
  for (RobotId id = 0; id < robots.count; ++id) {
    if (id + 2 < robots.count) PrefetchRobot(state, order.row_of(id + 2));
    if (id + 1 < robots.count) robots.lists[order.row_of(id + 1)].PrefetchWeights();
    DigestRobot(state, id, order.row_of(id), maturity_rule, &d);
  }
  DigestOnePlusOne(state.one_plus_one, order, &d);
  for (FoodId item = 0; item < state.food.size(); ++item) {
    d.Add(state.food.available(item));
    if (!state.food.available(item)) d.Add(static_cast<std::uint64_t>(state.regrow_at[item]));
  }
  DigestRealityGap(state.gap, order, &d);
  return d.value();
}

}  // namespace medea
