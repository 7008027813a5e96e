// One control step of the robots due at a time (sense, think, move, harvest, consume), then
// their broadcasts.
#include <algorithm>
#include <cstring>

#include "common/check.h"
#include "engine/food_rules.h"
#include "engine/motion.h"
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
        if (proximity_version_[r] == snapshot_version_) {
          // Sensed during this robot's last broadcast, from this same snapshot. memcpy, not
          // std::copy_n: a fixed-size non-overlapping copy is inlined (copy_n became a call to
          // memmove, which showed in profiles: docs/performance.md, "Small copies").
          std::memcpy(in, proximity_cache_.data() + std::size_t{r} * kProximityRays,
                      kProximityRays * sizeof(double));
        } else {
          SenseRobot(r, in, 0.0, nullptr);
        }
        break;
      case InputGroup::kSun:  // filled for all robots at once by HandleSteps
        break;
      case InputGroup::kFood: {
        // Nearest available item within sensor range; none: bearing 0, distance 1.
        const FoodId item =
            energy_phase_ ? food_.NearestAvailable(robots_.position[r], spec.sensor_range) : kNoFood;
        if (item == kNoFood) {
          in[0] = 0.0;
          in[1] = 1.0;
        } else {
          const Vec2 d = food_.position(item) - robots_.position[r];
          in[0] = dm::WrapAngle(dm::Atan2(d.y, d.x) - robots_.heading[r]) / dm::kPi;
          in[1] = std::min(1.0, Length(d) / spec.sensor_range);
        }
        break;
      }
      case InputGroup::kEnergy:
        in[0] = energy_phase_ ? robots_.energy[r] / spec.energy_max : 1.0;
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
  RefreshSnapshot();
  thinking_.clear();
  for (const ScheduledEvent& e : batch) {
    if (robots_.active[e.entity]) thinking_.push_back(e.entity);
  }
  const std::size_t thinkers = thinking_.size();
  const std::uint32_t n_in = shape.inputs;
  for (std::size_t i = 0; i < thinkers; ++i) ComputeInputs(thinking_[i], inputs_.data() + i * n_in);
  if (sun_input_column_ != kNoColumn) {
    SenseLandmark(world_, robots_, thinking_.data(), thinkers,
                  world_.spec().sun_positions[sun_index_], inputs_.data() + sun_input_column_, n_in,
                  &landmark_scratch_);
  }
  const std::uint32_t first_width = shape.hidden > 0 ? shape.hidden : shape.outputs;
  for (std::size_t i = 0; i < thinkers; ++i) {
    FirstLayerSums(shape, robots_.Weights(thinking_[i]).data(), inputs_.data() + i * n_in,
                   first_sums_.data() + i * first_width);
  }
  Activate(first_sums_.data(), thinkers * first_width);
  const double* outputs = first_sums_.data();
  if (shape.hidden > 0) {
    for (std::size_t i = 0; i < thinkers; ++i) {
      SecondLayerSums(shape, robots_.Weights(thinking_[i]).data(),
                      first_sums_.data() + i * shape.hidden,
                      second_sums_.data() + i * shape.outputs);
    }
    Activate(second_sums_.data(), thinkers * shape.outputs);
    outputs = second_sums_.data();
  }
  for (std::size_t i = 0; i < thinkers; ++i) {
    std::memcpy(robots_.outputs.data() + std::size_t{thinking_[i]} * shape.outputs,
                outputs + i * shape.outputs, shape.outputs * sizeof(double));
  }
  TurnRobots(world_, robots_, thinking_.data(), thinkers, outputs + kRotationOutput,
             shape.outputs, &turn_scratch_);
  // 2. Move, harvest and consume one by one, in an order shuffled for this step (Fisher-Yates,
  // our own stream): the first robot to reach an item gets it.
  order_.clear();
  for (const ScheduledEvent& e : batch) order_.push_back(e.entity);
  for (std::size_t i = order_.size(); i > 1; --i) {
    const std::size_t j = step_order_rng_.Below(i);
    std::swap(order_[i - 1], order_[j]);
  }
  for (const RobotId r : order_) {
    if (!robots_.active[r]) continue;
    const double* out = robots_.outputs.data() + std::size_t{r} * shape.outputs;
    NearbyRobots nearby;
    TranslateRobot(world_, robots_, grid_, r, out[kTranslationOutput], UsableNearby(r, &nearby));
    snapshot_stale_ = true;
    coverage_.Visit(r, robots_.position[r]);
    ++robots_.active_steps[r];
    if (energy_phase_) {
      Harvest(r, time);
      ConsumeEnergy(r, time);
    }
  }
  // 3. Poses, next steps and this step's broadcasts.
  const bool radio = world_.spec().radio_radius > 0;
  for (const ScheduledEvent& e : batch) {
    const RobotId r = e.entity;
    if (options_.pose_every != 0 && robots_.steps[r] % options_.pose_every == 0) {
      Emit(PoseEvent{time, r, robots_.position[r].x, robots_.position[r].y, robots_.heading[r]});
    }
    ++robots_.steps[r];
    Schedule(time + robots_.period[r], EventRank::kRobotStep, r);
    broadcasting_[r] = radio && robots_.active[r] && robots_.silent_steps[r] == 0;
    // A revived robot's silent steps count down only while it is active (energy.maturity_steps).
    if (robots_.active[r] && robots_.silent_steps[r] > 0) --robots_.silent_steps[r];
    if (broadcasting_[r]) Schedule(time, EventRank::kBroadcast, r);
  }
  step_order_.swap(order_);
}

void Simulation::Harvest(RobotId r, Time time) {
  const ScenarioSpec& spec = world_.spec();
  contacts_.clear();
  food_.AvailableWithin(robots_.position[r], spec.food_radius, &contacts_);
  for (const FoodId item : contacts_) {
    const double h =
        world_.controller().outputs > kHarvestOutput
            ? 0.5 * (robots_.outputs[std::size_t{r} * world_.controller().outputs + kHarvestOutput] + 1.0)
            : 1.0;
    const HarvestOutcome got = ComputeHarvest(spec, robots_.energy[r], h);
    if (!(got.amount > 0.0)) continue;  // nothing taken: the item stays
    robots_.energy[r] += got.gained;
    robots_.harvested[r] += got.gained;
    food_.SetAvailable(item, false);
    regrow_at_[item] = time + RegrowDelay(spec, got.amount, active_count_, lag_max_);
    Schedule(regrow_at_[item], EventRank::kFoodRegrow, item);
    Emit(HarvestEvent{time, r, item, got.amount, got.gained, got.altruism_cost, regrow_at_[item]});
  }
}

void Simulation::ConsumeEnergy(RobotId r, Time time) {
  const double used = std::min(robots_.energy[r], world_.spec().energy_per_step);
  robots_.energy[r] -= used;
  robots_.consumed[r] += used;
  if (robots_.energy[r] <= 0.0 && world_.spec().energy_per_step > 0.0) Die(r, time);
}

void Simulation::HandleBroadcasts(const std::vector<ScheduledEvent>& batch) {
  const Time time = batch.front().time;
  // Senders go in the order they moved in at this time, so that no robot id is privileged when
  // a capped list fills up (first-met-first-served). The batch holds exactly the robots of the
  // last step batch that were flagged as broadcasting: nothing runs between the two.
  MEDEA_CHECK(batch.size() <= step_order_.size());
  RefreshSnapshot();
  const double radius = world_.spec().radio_radius;
  const double radius2 = radius * radius;
  const double* xs = snapshot_.xs();
  const double* ys = snapshot_.ys();
  const RobotId* ids = snapshot_.ids();
  const std::size_t n = robots_.count;
  for (RobotId sender : step_order_) {
    if (!broadcasting_[sender]) continue;
    broadcasting_[sender] = 0;
    const Vec2 p = robots_.position[sender];
    const GenomeId genome = robots_.genome[sender];
    // Most receivers already hold this genome: skip them here, before the call (Receive would
    // return at once for them, changing nothing).
    const GenomeId* heard = heard_.empty() ? nullptr : heard_.data() + std::size_t{sender} * n;
    // The receivers that may still store this genome, then each in robot id order: the order
    // the log records them in must not depend on how the snapshot's grid happens to sort robots.
    // (It changes no state: a robot receives at most once per broadcast, and its coin is drawn
    // from (time, receiver).)
    receivers_.clear();
    if (fuse_sensing_with_radio_) {
      // The sender's next proximity reading comes from this same snapshot unless a robot moves
      // first, so one query serves both; ComputeInputs checks the snapshot version.
      SenseRobot(sender, proximity_cache_.data() + std::size_t{sender} * kProximityRays, radius,
                 &receivers_);
      proximity_version_[sender] = snapshot_version_;
    } else {
      snapshot_.ForEachRunAround(p, radius, [&](std::uint32_t begin, std::uint32_t end) {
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
      kept += heard == nullptr || heard[receiver] != genome;
    }
    receivers_.resize(kept);
    if (kept > 1) std::sort(receivers_.begin(), receivers_.end());
    for (const RobotId receiver : receivers_) Receive(receiver, sender, time);
  }
}

void Simulation::SenseRobot(RobotId r, double* out, double radio_radius,
                            std::vector<RobotId>* within) {
  if (nearby_radius_ == 0) {
    SenseProximity(world_, robots_, snapshot_, r, out, radio_radius, within);
    return;
  }
  NearbyRobots nearby;
  nearby.radius = nearby_radius_;
  nearby.ids = nearby_ids_.data() + std::size_t{r} * NearbyRobots::kRoom;
  SenseProximity(world_, robots_, snapshot_, r, out, radio_radius, within, &nearby);
  nearby_count_[r] = nearby.count;
  nearby_version_[r] = snapshot_version_;
}

const NearbyRobots* Simulation::UsableNearby(RobotId r, NearbyRobots* storage) {
  // The list holds the robots near r in the snapshot of this step's start: r has not moved
  // since (each robot moves once a step) and no other robot has moved more than v_max.
  if (nearby_radius_ == 0 || nearby_version_[r] != snapshot_version_ ||
      nearby_count_[r] > NearbyRobots::kCapacity) {
    return nullptr;
  }
  storage->radius = nearby_radius_;
  storage->ids = nearby_ids_.data() + std::size_t{r} * NearbyRobots::kRoom;
  storage->count = nearby_count_[r];
  return storage;
}

void Simulation::RefreshSnapshot() {
  if (!snapshot_stale_) return;
  snapshot_.Rebuild(robots_.position);
  snapshot_stale_ = false;
  ++snapshot_version_;
}

void Simulation::Receive(RobotId receiver, RobotId sender, Time time) {
  if (robots_.deaf[receiver]) return;
  GenomeList& list = robots_.lists[receiver];
  const GenomeId id = robots_.genome[sender];
  if (list.Full()) return;
  // A genome id lives in one robot only, so "already in the list" is "the last genome stored
  // from this sender in this generation is this one": an O(1) check instead of a list scan.
  if (heard_.empty()) {
    if (list.Contains(id)) return;
  } else {
    GenomeId& heard = heard_[std::size_t{sender} * robots_.count + receiver];
    if (heard == id) return;
    heard = id;
  }
  // The sender's coin for this transmission, drawn statelessly from (time, receiver) so that the
  // grid's visiting order cannot change which receiver gets which sigma.
  const ScenarioSpec& spec = world_.spec();
  const std::uint64_t bits =
      RandomBits(options_.seed, RandomPurpose::kSigmaCoin, sender, SigmaCoinKey(time, receiver));
  double sigma = robots_.sigma[sender] * ((bits >> 63) ? 1.0 + spec.alpha : 1.0 - spec.alpha);
  sigma = std::clamp(sigma, spec.sigma_min, spec.sigma_max);
  list.Offer(GenomeCopy{id, sender, sigma, robots_.depth[sender]}, robots_.Weights(sender));
  Emit(ReceptionEvent{time, receiver, sender, id, sigma});
}

}  // namespace medea
