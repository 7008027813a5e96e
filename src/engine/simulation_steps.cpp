// One control step of the robots due at a time (sense, think, move, harvest, consume), then
// their broadcasts.
#include <algorithm>
#include <cstring>

#include "common/check.h"
#include "engine/food_rules.h"
#include "engine/motion.h"
#include "engine/reality_gap.h"
#include "engine/sensors.h"
#include "engine/simulation.h"
#include "numeric/det_math.h"

namespace medea {
namespace {

constexpr int kTranslationOutput = 0;
constexpr int kRotationOutput = 1;
constexpr int kHarvestOutput = 2;

}  // namespace

void Simulation::ComputeInputs(RobotId r, double* inputs) {
  const ScenarioSpec& spec = world_.spec();
  double* in = inputs;
  for (InputGroup group : spec.inputs) {
    switch (group) {
      case InputGroup::kProximity:
        if (const double* sensed = caches_.ProximityReading(r)) {
          // Sensed during this robot's last broadcast, from this same snapshot. memcpy, not
          // std::copy_n: a fixed-size non-overlapping copy is inlined (copy_n became a call to
          // memmove, which showed in profiles: docs/performance.md, "Small copies").
          std::memcpy(in, sensed, kProximityRays * sizeof(double));
        } else {
          SenseRobot(r, in, 0.0, nullptr);
        }
        if (spec.gap.binary_proximity_below > 0.0) {
          BinaryProximity(spec.gap.binary_proximity_below, spec.sensor_range, in);
        }
        break;
      case InputGroup::kSun:  // filled for all robots at once by HandleSteps
        break;
      case InputGroup::kFood: {
        // Nearest available item within sensor range; none: bearing 0, distance 1.
        const FoodId item =
            state_.energy_phase ? state_.food.NearestAvailable(state_.robots.position[r], spec.sensor_range) : kNoFood;
        if (item == kNoFood) {
          in[0] = 0.0;
          in[1] = 1.0;
        } else {
          const Vec2 d = state_.food.position(item) - state_.robots.position[r];
          in[0] = dm::WrapAngle(dm::Atan2(d.y, d.x) - state_.robots.heading[r]) / dm::kPi;
          in[1] = std::min(1.0, Length(d) / spec.sensor_range);
        }
        break;
      }
      case InputGroup::kEnergy:
        in[0] = state_.energy_phase ? state_.robots.energy[r] / spec.energy_max : 1.0;
        break;
    }
    in += InputGroupWidth(group);
  }
}

void Simulation::HandleSteps(const std::vector<ScheduledEvent>& batch) {
  const Time time = batch.front().time;
  const ControllerShape& shape = world_.controller();
  // 1. Sense and think, every robot from the same snapshot of the world, and each part over all
  // of them at once: the inputs of every thinking robot (their landmark bearings as array code),
  // every robot's first-layer sums, one activation call over them all (see FirstLayerSums), the
  // second layer likewise; then every robot turns (see TurnRobots).
  caches_.RefreshSnapshot(state_.robots.position);
  thinking_.clear();
  for (const ScheduledEvent& e : batch) {
    if (state_.robots.active[e.entity]) thinking_.push_back(e.entity);
  }
  const std::size_t thinkers = thinking_.size();
  const std::uint32_t n_in = shape.inputs;
  for (std::size_t i = 0; i < thinkers; ++i) ComputeInputs(thinking_[i], inputs_.data() + i * n_in);
  if (sun_input_column_ != kNoColumn) {
    const Vec2 sun = world_.spec().sun_positions[state_.sun_index];
    double* sun_inputs = inputs_.data() + sun_input_column_;
    if (state_.gap.stale_sun()) {
      UpdateSunReadings(world_, options_.seed, state_.robots, batch, sun, &state_.gap, &sun_scratch_);
      CopySunReadings(state_.gap, thinking_.data(), thinkers, sun_inputs, n_in);
    } else {
      SenseLandmark(world_, state_.robots, thinking_.data(), thinkers, sun, sun_inputs, n_in,
                    &landmark_scratch_);
    }
  }
  const std::uint32_t first_width = shape.hidden > 0 ? shape.hidden : shape.outputs;
  for (std::size_t i = 0; i < thinkers; ++i) {
    FirstLayerSums(shape, state_.robots.Weights(thinking_[i]).data(), inputs_.data() + i * n_in,
                   first_sums_.data() + i * first_width);
  }
  Activate(first_sums_.data(), thinkers * first_width);
  const double* outputs = first_sums_.data();
  if (shape.hidden > 0) {
    for (std::size_t i = 0; i < thinkers; ++i) {
      SecondLayerSums(shape, state_.robots.Weights(thinking_[i]).data(),
                      first_sums_.data() + i * shape.hidden,
                      second_sums_.data() + i * shape.outputs);
    }
    Activate(second_sums_.data(), thinkers * shape.outputs);
    outputs = second_sums_.data();
  }
  for (std::size_t i = 0; i < thinkers; ++i) {
    std::memcpy(state_.robots.outputs.data() + std::size_t{thinking_[i]} * shape.outputs,
                outputs + i * shape.outputs, shape.outputs * sizeof(double));
  }
  if (observes_steps_) {
    for (std::size_t i = 0; i < thinkers; ++i) {
      adaptation_->ObserveStep(thinking_[i], inputs_.data() + i * n_in, outputs + i * shape.outputs);
    }
  }
  TurnRobots(world_, state_.robots, thinking_.data(), thinkers, outputs + kRotationOutput,
             shape.outputs, &turn_scratch_);
  // 2. Move, harvest and consume one by one, in an order shuffled for this step (Fisher-Yates,
  // our own stream): the first robot to reach an item gets it.
  order_.clear();
  for (const ScheduledEvent& e : batch) order_.push_back(e.entity);
  for (std::size_t i = order_.size(); i > 1; --i) {
    const std::size_t j = state_.step_order_rng.Below(i);
    std::swap(order_[i - 1], order_[j]);
  }
  for (const RobotId r : order_) {
    if (!state_.robots.active[r]) continue;
    const double* out = state_.robots.outputs.data() + std::size_t{r} * shape.outputs;
    NearbyRobots nearby;
    TranslateRobot(world_, state_.robots, caches_.grid(), r, out[kTranslationOutput],
                   caches_.UsableNearby(r, &nearby));
    caches_.RobotMoved();
    state_.coverage.Visit(r, state_.robots.position[r]);
    ++state_.robots.active_steps[r];
    if (state_.energy_phase) {
      Harvest(r, time);
      ConsumeEnergy(r, time);
    }
  }
  // 3. Poses, next steps and this step's broadcasts.
  const bool radio = world_.spec().radio_radius > 0;
  for (const ScheduledEvent& e : batch) {
    const RobotId r = e.entity;
    if (options_.pose_every != 0 && state_.robots.steps[r] % options_.pose_every == 0) {
      EmitPose(r, time);
    }
    ++state_.robots.steps[r];
    Schedule(time + state_.robots.period[r], EventRank::kRobotStep, r);
    broadcasting_[r] = radio && state_.robots.active[r] && state_.robots.silent_steps[r] == 0;
    if (state_.gap.dropouts()) {
      caches_.RefreshSnapshot(state_.robots.position);  // once: nobody moves in this loop
      const bool offline =
          StepRadio(world_, options_.seed, caches_.snapshot(), state_.robots, r, &state_.gap);
      broadcasting_[r] = broadcasting_[r] && !offline;
    }
    // A revived robot's silent steps count down only while it is active (energy.maturity_steps).
    if (state_.robots.active[r] && state_.robots.silent_steps[r] > 0) --state_.robots.silent_steps[r];
    if (broadcasting_[r]) Schedule(time, EventRank::kBroadcast, r);
  }
  step_order_.swap(order_);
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
    Emit(HarvestEvent{time, r, item, got.amount, got.gained, got.altruism_cost, state_.regrow_at[item]});
  }
}

void Simulation::ConsumeEnergy(RobotId r, Time time) {
  const double used = std::min(state_.robots.energy[r], world_.spec().energy_per_step);
  state_.robots.energy[r] -= used;
  state_.robots.consumed[r] += used;
  if (state_.robots.energy[r] <= 0.0 && world_.spec().energy_per_step > 0.0) Die(r, time);
}

void Simulation::HandleBroadcasts(const std::vector<ScheduledEvent>& batch) {
  const Time time = batch.front().time;
  // Senders go in the order they moved in at this time, so that no robot id is privileged when
  // a capped list fills up (first-met-first-served). The batch holds exactly the robots of the
  // last step batch that were flagged as broadcasting: nothing runs between the two.
  MEDEA_CHECK(batch.size() <= step_order_.size());
  caches_.RefreshSnapshot(state_.robots.position);
  const NeighbourSnapshot& snapshot = caches_.snapshot();
  const double radius = world_.spec().radio_radius;
  const double radius2 = radius * radius;
  const double* xs = snapshot.xs();
  const double* ys = snapshot.ys();
  const RobotId* ids = snapshot.ids();
  for (RobotId sender : step_order_) {
    if (!broadcasting_[sender]) continue;
    broadcasting_[sender] = 0;
    const Vec2 p = state_.robots.position[sender];
    const GenomeId genome = state_.robots.genome[sender];
    // Most receivers already hold this genome: skip them here, before the sort (Receive would
    // return at once for them, changing nothing).
    const std::vector<GenomeList>& lists = state_.robots.lists;
    // The receivers that may still store this genome, then each in robot id order: the order
    // the log records them in must not depend on how the snapshot's grid happens to sort robots.
    // (It changes no state: a robot receives at most once per broadcast, and its coin is drawn
    // from (time, receiver).)
    receivers_.clear();
    if (caches_.fuse_sensing_with_radio()) {
      // The sender's next proximity reading comes from this same snapshot unless a robot moves
      // first, so one query serves both; ComputeInputs checks the snapshot version.
      SenseRobot(sender, caches_.ProximitySlot(sender), radius, &receivers_);
    } else {
      snapshot.ForEachRunAround(p, radius, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t i = begin; i < end; ++i) {
          const double dx = xs[i] - p.x;
          const double dy = ys[i] - p.y;
          if (dx * dx + dy * dy <= radius2 && ids[i] != sender) receivers_.push_back(ids[i]);
        }
      });
    }
    std::size_t kept = 0;
    for (const RobotId receiver : receivers_) {
      receivers_[kept] = receiver;
      kept += !lists[receiver].Contains(genome);
    }
    receivers_.resize(kept);
    if (kept > 1) std::sort(receivers_.begin(), receivers_.end());
    for (const RobotId receiver : receivers_) Receive(receiver, sender, time);
  }
}

void Simulation::SenseRobot(RobotId r, double* out, double radio_radius,
                            std::vector<RobotId>* within) {
  const NeighbourSnapshot& snapshot = caches_.snapshot();
  if (!caches_.has_nearby_lists()) {
    SenseProximity(world_, state_.robots, snapshot, r, out, radio_radius, within);
    return;
  }
  NearbyRobots nearby = caches_.NearbySlot(r);
  SenseProximity(world_, state_.robots, snapshot, r, out, radio_radius, within, &nearby);
  caches_.NearbyFilled(r, nearby.count);
}

void Simulation::Receive(RobotId receiver, RobotId sender, Time time) {
  if (state_.robots.deaf[receiver] || state_.gap.Offline(receiver)) return;
  GenomeList& list = state_.robots.lists[receiver];
  const GenomeId id = state_.robots.genome[sender];
  if (list.Full() || list.Contains(id)) return;
  // The sender's coin for this transmission, drawn statelessly from (time, receiver) so that the
  // grid's visiting order cannot change which receiver gets which sigma.
  const ScenarioSpec& spec = world_.spec();
  const std::uint64_t bits =
      RandomBits(options_.seed, RandomPurpose::kSigmaCoin, sender, SigmaCoinKey(time, receiver));
  double sigma = state_.robots.sigma[sender] * ((bits >> 63) ? 1.0 + spec.alpha : 1.0 - spec.alpha);
  sigma = std::clamp(sigma, spec.sigma_min, spec.sigma_max);
  const GenomeSlot weights = state_.robots.ShareGenome(sender);  // copied once per genome
  list.Offer(GenomeCopy{id, sender, sigma, state_.robots.depth[sender]}, weights);
  Emit(ReceptionEvent{time, receiver, sender, id, sigma});
}

}  // namespace medea
