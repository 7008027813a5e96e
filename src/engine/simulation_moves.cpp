// Part 2 of a step: the moves, in an order shuffled for the step, and what follows each move
// (harvest and consumption, the coverage).
#include <algorithm>
#include <utility>

#include "engine/food_rules.h"
#include "engine/motion.h"
#include "engine/prefetch_line.h"
#include "engine/simulation.h"

namespace medea {
namespace {

constexpr int kTranslationOutput = 0;
constexpr int kHarvestOutput = 2;
// The moves in the shuffled order read their robots' columns from wherever they are: they are
// asked for this many robots ahead, so that the reads overlap; then, half as far ahead, once
// its nearby list has arrived, the positions of the robots in it.
constexpr std::size_t kMoveAhead = 16;

// Robot r's translation output, of the step it thought in.
double Translation(const RobotTable& robots, RobotId r) {
  return robots.outputs[std::size_t{r} * robots.output_count + kTranslationOutput];
}

}  // namespace

void Simulation::ShuffleStepOrder(const std::vector<ScheduledEvent>& batch) {
  // Fisher-Yates over the batch in robot id order, with the step order's own stream: the first
  // robot to reach an item gets it. order_ holds rows, shuffled as their ids would be.
  order_.clear();
  for (const ScheduledEvent& e : batch) order_.push_back(RowOf(e.entity));
  for (std::size_t i = order_.size(); i > 1; --i) {
    const std::size_t j = state_.step_order_rng.Below(i);
    std::swap(order_[i - 1], order_[j]);
  }
}

void Simulation::MoveRobots(Time time) {
  if (state_.energy_phase) {
    MoveInOrder(order_, time);
    return;
  }
  // Without energy, the moves are all a step does between the two snapshots, and a robot with
  // nobody nearby moves the same whenever it goes (see MoveAloneRobots): those go first, in row
  // order, which reads their columns front to back; the others then go in the shuffled order.
  // Nobody dies in the middle of a step, so nothing in the moves reads the coverage, and the
  // cells are marked after them, in row order (VisitCells).
  MoveAloneRobots();
  crowded_.clear();
  for (const RobotId r : order_) {
    if (!moved_alone_[r]) crowded_.push_back(r);
  }
  for (const RobotId r : thinking_) moved_alone_[r] = 0;
  MoveInOrder(crowded_, time);
  VisitCells(thinking_);
}

void Simulation::MoveAloneRobots() {
  // A robot whose nearby list is usable and empty has no robot within 2 radii + 2 v_max in this
  // step's snapshot, so no move of this step can bring another within its reach, nor it within
  // another's: its move reads no robot's position, and none reads its own (the lists are
  // symmetric, being filled by one distance test from one snapshot, and a robot without a list
  // tests the grid, where this robot is beyond contact distance before its move and after).
  // Its move therefore gives the same result whichever robots have moved before it.
  for (const RobotId r : thinking_) {
    NearbyRobots storage;
    const NearbyRobots* nearby = caches_.UsableNearby(r, &storage);
    if (nearby == nullptr || nearby->count != 0) continue;
    moved_alone_[r] = 1;
    const double translation = Translation(state_.robots, r);
    caches_.RobotMoved(r, TranslateRobot(world_, state_.robots, nullptr, r, translation, nearby));
    ++state_.robots.active_steps[r];
  }
}

void Simulation::MoveInOrder(const std::vector<RobotId>& order, Time time) {
  const bool ask_ahead = order.size() >= options_.ask_ahead_from;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (ask_ahead && k + kMoveAhead < order.size()) PrefetchMove(order[k + kMoveAhead]);
    if (ask_ahead && k + kMoveAhead / 2 < order.size()) {
      caches_.PrefetchNearbyPositions(order[k + kMoveAhead / 2], state_.robots.position);
    }
    const RobotId r = order[k];
    if (!state_.robots.active[r]) continue;
    const double translation = Translation(state_.robots, r);
    NearbyRobots storage;
    const NearbyRobots* nearby = caches_.UsableNearby(r, &storage);
    const SpatialGrid* grid = nearby ? nullptr : &caches_.LiveGrid(state_.robots.position);
    caches_.RobotMoved(r, TranslateRobot(world_, state_.robots, grid, r, translation, nearby));
    ++state_.robots.active_steps[r];
    if (state_.energy_phase) {
      state_.coverage.Visit(r, state_.robots.position[r]);
      Harvest(r, time);
      ConsumeEnergy(r, time);
    }
  }
}

void Simulation::PrefetchMove(RobotId r) const {
  const RobotTable& robots = state_.robots;
  PrefetchLine(&robots.active[r]);
  PrefetchLine(&robots.position[r]);
  PrefetchLine(&robots.heading_cos[r]);
  PrefetchLine(&robots.heading_sin[r]);
  PrefetchLine(&robots.outputs[std::size_t{r} * robots.output_count]);
  PrefetchLine(&robots.active_steps[r]);
  caches_.PrefetchNearby(r);
}

void Simulation::VisitCells(const std::vector<RobotId>& robots) {
  // Each robot's set is somewhere of its own in memory: ask for the slot a few robots ahead, so
  // that the reads overlap instead of waiting one after the other.
  constexpr std::size_t kAhead = 32;
  const std::vector<Vec2>& position = state_.robots.position;
  const std::size_t n = robots.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) state_.coverage.Prefetch(robots[i + kAhead], position[robots[i + kAhead]]);
    state_.coverage.Visit(robots[i], position[robots[i]]);
  }
}

void Simulation::Harvest(RobotId r, Time time) {
  const ScenarioSpec& spec = world_.spec();
  contacts_.clear();
  state_.food.AvailableWithin(state_.robots.position[r], spec.food_radius, &contacts_);
  for (const FoodId item : contacts_) {
    const double h =
        world_.controller().outputs > kHarvestOutput
            ? 0.5 * (state_.robots.outputs[std::size_t{r} * world_.controller().outputs + kHarvestOutput] + 1.0)
            : 1.0;
    const HarvestOutcome got = ComputeHarvest(spec, state_.robots.energy[r], h);
    if (!(got.amount > 0.0)) continue;  // nothing taken: the item stays
    state_.robots.energy[r] += got.gained;
    state_.robots.harvested[r] += got.gained;
    state_.food.SetAvailable(item, false);
    state_.regrow_at[item] = time + RegrowDelay(spec, got.amount, state_.active_count, state_.lag_max);
    Schedule(state_.regrow_at[item], EventRank::kFoodRegrow, item);
    Emit(HarvestEvent{time, IdOf(r), item, got.amount, got.gained, got.altruism_cost, state_.regrow_at[item]});
  }
}

void Simulation::ConsumeEnergy(RobotId r, Time time) {
  const double used = std::min(state_.robots.energy[r], world_.spec().energy_per_step);
  state_.robots.energy[r] -= used;
  state_.robots.consumed[r] += used;
  if (state_.robots.energy[r] <= 0.0 && world_.spec().energy_per_step > 0.0) Die(r, time);
}

}  // namespace medea
