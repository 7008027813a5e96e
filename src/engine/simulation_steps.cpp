// One control step of the robots due at a time: sense, think and turn; then the moves
// (simulation_moves.cpp); then poses, next steps and broadcasts.
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <span>

#include "common/check.h"
#include "engine/motion.h"
#include "engine/prefetch_line.h"
#include "engine/reality_gap.h"
#include "engine/sensors.h"
#include "engine/simulation.h"
#include "numeric/det_math.h"

namespace medea {
namespace {

constexpr int kRotationOutput = 1;

// Asks the memory for every cache line of a robot's weights. A large swarm's weights are not in
// the cache, and they are most of what a step reads of a robot: asked for while the block's
// inputs are computed, they arrive before its layer sums read them. They are read once a step,
// so they are asked for as lines used once (see PrefetchLineUsedOnce).
void PrefetchWeights(std::span<const double> weights) {
  PrefetchBytesUsedOnce(weights.data(), weights.size_bytes());
}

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

void Simulation::ThinkAndTurn(const RobotId* ids, std::size_t n) {
  const ControllerShape& shape = world_.controller();
  // Each part over the n robots at once: their inputs (the landmark bearings as array code),
  // their first-layer sums, one activation call over them all (see FirstLayerSums), the second
  // layer likewise; then they turn (see TurnRobots). A robot's result depends on its own state
  // and the snapshot alone, and the array functions work element by element, so the blocks'
  // size changes no bit: it only keeps a block's rows in the cache from one part to the next.
  const std::uint32_t n_in = shape.inputs;
  for (std::size_t i = 0; i < n; ++i) {
    ComputeInputs(ids[i], inputs_.data() + i * n_in);
    PrefetchWeights(state_.robots.Weights(ids[i]));
  }
  if (sun_input_column_ != kNoColumn) {
    double* sun_inputs = inputs_.data() + sun_input_column_;
    if (state_.gap.stale_sun()) {
      CopySunReadings(state_.gap, ids, n, sun_inputs, n_in);
    } else {
      const Vec2 sun = world_.spec().sun_positions[state_.sun_index];
      SenseLandmark(world_, state_.robots, ids, n, sun, sun_inputs, n_in, &landmark_scratch_);
    }
  }
  const std::uint32_t first_width = shape.hidden > 0 ? shape.hidden : shape.outputs;
  for (std::size_t i = 0; i < n; ++i) {
    FirstLayerSums(shape, state_.robots.Weights(ids[i]).data(), inputs_.data() + i * n_in,
                   first_sums_.data() + i * first_width);
  }
  Activate(first_sums_.data(), n * first_width);
  const double* outputs = first_sums_.data();
  if (shape.hidden > 0) {
    for (std::size_t i = 0; i < n; ++i) {
      SecondLayerSums(shape, state_.robots.Weights(ids[i]).data(),
                      first_sums_.data() + i * shape.hidden,
                      second_sums_.data() + i * shape.outputs);
    }
    Activate(second_sums_.data(), n * shape.outputs);
    outputs = second_sums_.data();
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::memcpy(state_.robots.outputs.data() + std::size_t{ids[i]} * shape.outputs,
                outputs + i * shape.outputs, shape.outputs * sizeof(double));
  }
  if (observes_steps_) {
    for (std::size_t i = 0; i < n; ++i) {
      adaptation_->ObserveStep(ids[i], inputs_.data() + i * n_in, outputs + i * shape.outputs);
    }
  }
  TurnRobots(world_, state_.robots, ids, n, outputs + kRotationOutput, shape.outputs,
             &turn_scratch_);
}

void Simulation::HandleSteps(const std::vector<ScheduledEvent>& batch) {
  const Time time = batch.front().time;
  MaybeSortRows(batch.size());  // between two times: nothing of an earlier time is pending
  RowsOf(batch, &stepping_);
  // 1. Sense, think and turn, every robot from the same snapshot of the world (see ThinkAndTurn).
  caches_.RefreshSnapshot(state_.robots.position);
  thinking_.clear();
  for (const std::uint32_t r : stepping_) {
    if (state_.robots.active[r]) thinking_.push_back(r);
  }
  if (sun_input_column_ != kNoColumn && state_.gap.stale_sun()) {
    const Vec2 sun = world_.spec().sun_positions[state_.sun_index];
    UpdateSunReadings(world_, options_.seed, state_.robots, stepping_, sun, &state_.gap,
                      &sun_scratch_);
  }
  for (std::size_t begin = 0; begin < thinking_.size(); begin += kThinkBlock) {
    ThinkAndTurn(thinking_.data() + begin, std::min(kThinkBlock, thinking_.size() - begin));
  }
  // 2. Move, harvest and consume (simulation_moves.cpp).
  ShuffleStepOrder(batch);
  MoveRobots(time);
  // 3. Poses (in robot id order, the batch's), then the step counts and who broadcasts (in row
  // order), then the next steps and this step's broadcasts, pushed in robot id order: the queue
  // takes events pushed in key order at the least cost (engine/event_queue.h).
  if (options_.pose_every != 0) {
    for (const ScheduledEvent& e : batch) {
      const std::uint32_t r = RowOf(e.entity);
      if (state_.robots.steps[r] % options_.pose_every == 0) EmitPose(r, time);
    }
  }
  const bool radio = world_.spec().radio_radius > 0;
  RobotTable& robots = state_.robots;
  for (const std::uint32_t r : stepping_) {
    ++robots.steps[r];
    broadcasting_[r] = radio && robots.active[r] && robots.silent_steps[r] == 0;
    if (state_.gap.dropouts()) {
      caches_.RefreshSnapshot(robots.position);  // once: nobody moves in this loop
      const bool offline =
          StepRadio(world_, options_.seed, caches_.snapshot(), robots, r, &state_.gap);
      broadcasting_[r] = broadcasting_[r] && !offline;
    }
    // A revived robot's silent steps count down only while it is active (energy.maturity_steps).
    if (robots.active[r] && robots.silent_steps[r] > 0) --robots.silent_steps[r];
  }
  for (const ScheduledEvent& e : batch) {
    ScheduleRobot(time + robots.period[e.entity], EventRank::kRobotStep, e.entity);
    if (broadcasting_[RowOf(e.entity)]) ScheduleRobot(time, EventRank::kBroadcast, e.entity);
  }
  step_order_.swap(order_);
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

}  // namespace medea
