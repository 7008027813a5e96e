// Simulation set-up, the event loop, environment changes, checkpoints and the state digest.
// Steps live in simulation_steps.cpp, generation ends and deaths in simulation_lifetimes.cpp.
#include "engine/simulation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/check.h"
#include "engine/motion.h"
#include "engine/state_codec.h"
#include "geometry/ray_cast.h"
#include "numeric/det_math.h"

namespace medea {
namespace {

constexpr int kPlacementAttempts = 100000;
constexpr double kFoodCell = 32.0;

// Entities of the global environment events: one per schedule, so that two changes due at the
// same time have a defined order.
constexpr std::uint32_t kSunEntity = 0;
constexpr std::uint32_t kSetupEntity = 1;
constexpr std::uint32_t kPressureEntity = 2;

bool IsRobotRank(EventRank rank) {
  return rank == EventRank::kGenerationEnd || rank == EventRank::kRobotStep ||
         rank == EventRank::kBroadcast;
}

}  // namespace

Simulation::Simulation(World world, const RunOptions& options, EventSink* sink)
    : world_(std::move(world)), options_(options), sink_(sink) {
  adaptation_ = MakeAdaptation(world_, this, this);
  observes_steps_ = adaptation_->ObservesSteps();
}

Result<std::unique_ptr<Simulation>> Simulation::Create(World world, const RunOptions& options,
                                                       EventSink* sink) {
  std::unique_ptr<Simulation> sim(new Simulation(std::move(world), options, sink));
  Result<Ok> init = sim->Initialise();
  if (!init) return Error{init.error()};
  return sim;
}

Result<std::unique_ptr<Simulation>> Simulation::Restore(World world, const RunOptions& options,
                                                        EventSink* sink,
                                                        std::span<const std::uint8_t> state) {
  std::unique_ptr<Simulation> sim(new Simulation(std::move(world), options, sink));
  if (Result<Ok> valid = sim->ValidateOptions(); !valid) return Error{valid.error()};
  sim->Allocate();
  // The food's places come from the seed; which items are there, from the state.
  if (Result<Ok> placed = sim->PlaceFood(); !placed) return Error{placed.error()};
  sim->SeedStreams();  // each stream's key; its counter comes from the state
  if (Result<Ok> decoded = DecodeState(state, &sim->state_); !decoded) {
    return Error{"snapshot: " + decoded.error()};
  }
  if (Result<Ok> checked = sim->CheckRestored(); !checked) {
    return Error{"snapshot: " + checked.error()};
  }
  sim->RebuildSpeedCaches();
  return sim;
}

Result<Ok> Simulation::CheckRestored() const {
  const ScenarioSpec& spec = world_.spec();
  const RobotTable& robots = state_.robots;
  if (state_.sun_index >= std::max<std::size_t>(1, spec.sun_positions.size())) {
    return Error{"sun index out of range"};
  }
  for (const ScheduledEvent& e : state_.queue.Pending()) {
    const bool robot = IsRobotRank(e.rank);
    const bool food = e.rank == EventRank::kFoodRegrow;
    const std::uint32_t limit = robot ? robots.count : food ? spec.food_count : kPressureEntity + 1;
    if (e.entity >= limit || e.time < state_.now || e.rank > EventRank::kBroadcast) {
      return Error{"a pending event refers to nothing in this run"};
    }
  }
  for (const GenomeList& list : robots.lists) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (list.entry(i).sender >= robots.count) return Error{"a genome list names no robot"};
    }
  }
  return Ok{};
}

Result<Ok> Simulation::PlaceRobots() {
  const ScenarioSpec& spec = world_.spec();
  const double r = world_.robot_radius();
  // Uniform on free space, rejection-sampled robot by robot, each from its own stream.
  for (RobotId id = 0; id < spec.robot_count; ++id) {
    RandomStream rng(options_.seed, RandomPurpose::kPlacement, id);
    bool placed = false;
    for (int attempt = 0; attempt < kPlacementAttempts && !placed; ++attempt) {
      const Vec2 p{rng.Uniform(r, spec.width - r), rng.Uniform(r, spec.height - r)};
      if (!DiscCollides(world_, caches_.LiveGrid(state_.robots.position), p, id)) {
        state_.robots.position[id] = p;
        caches_.PlaceInGrid(id, p);
        state_.coverage.Visit(id, p);
        placed = true;
      }
    }
    if (!placed) {
      return Error{"cannot place robot " + std::to_string(id) + " on free space after " +
                   std::to_string(kPlacementAttempts) +
                   " attempts: the arena is too crowded (lower robots.count)"};
    }
    state_.robots.SetHeading(id, rng.Uniform(-dm::kPi, dm::kPi));
  }
  return Ok{};
}

Result<Ok> Simulation::PlaceFood() {
  const ScenarioSpec& spec = world_.spec();
  const double fr = spec.food_radius;
  std::vector<Vec2> positions;
  positions.reserve(spec.food_count);
  // Uniform on free space: an item's disc never overlaps an obstacle.
  for (FoodId item = 0; item < spec.food_count; ++item) {
    RandomStream rng(options_.seed, RandomPurpose::kFood, item);
    bool placed = false;
    for (int attempt = 0; attempt < kPlacementAttempts && !placed; ++attempt) {
      const Vec2 p{rng.Uniform(fr, spec.width - fr), rng.Uniform(fr, spec.height - fr)};
      bool free = true;
      for (const Capsule& c : world_.obstacles()) {
        const double limit = c.half_width + fr;
        if (PointSegmentDistanceSquared(p, c.a, c.b) < limit * limit) {
          free = false;
          break;
        }
      }
      if (free) {
        positions.push_back(p);
        placed = true;
      }
    }
    if (!placed) return Error{"cannot place food item " + std::to_string(item) + " on free space"};
  }
  state_.food.Build(spec.width, spec.height, std::max(kFoodCell, MinGridCell(spec.width, spec.height)),
              std::move(positions));
  state_.regrow_at.assign(spec.food_count, 0);
  return Ok{};
}

Result<Ok> Simulation::Initialise() {
  if (Result<Ok> valid = ValidateOptions(); !valid) return valid;
  Allocate();
  if (Result<Ok> placed = PlaceRobots(); !placed) return placed;
  if (Result<Ok> placed = PlaceFood(); !placed) return placed;
  StartEnergy();
  SeedStreams();
  GiveFirstGenomes();
  ScheduleFirstEvents();
  return Ok{};
}

Result<Ok> Simulation::ValidateOptions() const {
  const std::uint32_t n = world_.spec().robot_count;
  const std::size_t weight_count = world_.controller().WeightCount();
  if (options_.initial_genomes.empty()) return Ok{};
  if (options_.initial_genomes.size() != n) {
    return Error{"initial genomes: expected one per robot (" + std::to_string(n) + "), got " +
                 std::to_string(options_.initial_genomes.size())};
  }
  for (const InjectedGenome& g : options_.initial_genomes) {
    if (g.weights.size() != weight_count) {
      return Error{"initial genomes: expected " + std::to_string(weight_count) +
                   " weights each, got " + std::to_string(g.weights.size())};
    }
  }
  return Ok{};
}

void Simulation::Allocate() {
  const ScenarioSpec& spec = world_.spec();
  const ControllerShape& shape = world_.controller();
  const std::uint32_t n = spec.robot_count;
  state_.robots.Resize(n, shape.WeightCount(), shape.outputs, spec.max_list_size);
  state_.coverage.Configure(spec.width, spec.height, n);
  state_.gap.Configure(spec.gap, n);
  caches_.Configure(world_);
  thinking_.reserve(n);
  moved_alone_.assign(n, 0);
  crowded_.reserve(n);
  inputs_.assign(kThinkBlock * shape.inputs, 0.0);
  std::size_t column = 0;
  for (InputGroup group : spec.inputs) {
    if (group == InputGroup::kSun) sun_input_column_ = column;
    column += InputGroupWidth(group);
  }
  first_sums_.assign(kThinkBlock * std::max(shape.hidden, shape.outputs), 0.0);
  second_sums_.assign(kThinkBlock * shape.outputs, 0.0);
  broadcasting_.assign(n, 0);
  heard_at_.assign(n, 0);
  pose_time_.assign(n, -1);
  adaptation_->Prepare();
}

// Energy: a run with a free run first keeps the food away and the energy out of play until the
// setup switch.
void Simulation::StartEnergy() {
  const ScenarioSpec& spec = world_.spec();
  state_.lag_max = spec.lag_max;
  state_.energy_phase = spec.energy_enabled && spec.energy_from_generation == 0;
  state_.robots.energy.assign(spec.robot_count, spec.energy_enabled ? spec.energy_initial : 0.0);
  state_.food.SetAllAvailable(state_.energy_phase);
}

void Simulation::SeedStreams() {
  const std::uint64_t seed = options_.seed;
  RobotTable& robots = state_.robots;
  state_.step_order_rng = RandomStream(seed, RandomPurpose::kStepOrder, 0);
  robots.stream_seed = seed;
  robots.genome_draws.assign(robots.count, 0);
  robots.selection_draws.assign(robots.count, 0);
  robots.mutation_draws.assign(robots.count, 0);
}

// Random genomes, or the injected ones; genome ids in robot id order.
void Simulation::GiveFirstGenomes() {
  state_.next_genome_id = options_.first_genome_id;
  RobotTable& robots = state_.robots;
  for (RobotId id = 0; id < robots.count; ++id) {
    if (options_.initial_genomes.empty()) {
      adaptation_->Start(id);
      continue;
    }
    const InjectedGenome& g = options_.initial_genomes[id];
    robots.SetWeights(id, g.weights);
    robots.sigma[id] = g.sigma;
    robots.depth[id] = g.depth;
    SetActive(id, true);
    EmitBirth(id, 0, g.source, BirthCause::kInjected);
  }
}

void Simulation::ScheduleFirstEvents() {
  const ScenarioSpec& spec = world_.spec();
  RobotTable& robots = state_.robots;
  // Clocks. Synchronous: every robot ends its generations at multiples of the lifetime.
  // Asynchronous: each robot's first generation ends after 1..L of its own steps, as if its
  // clock had been running before time 0; with drift, each robot has its own step period.
  for (RobotId id = 0; id < robots.count; ++id) {
    Time first_end = world_.lifetime_time();
    if (spec.generation_mode == GenerationMode::kAsynchronous) {
      RandomStream clock(options_.seed, RandomPurpose::kClock, id);
      const double u = clock.Uniform(-1.0, 1.0);
      const Time drift = static_cast<Time>(std::floor(kStep * spec.period_drift * u + 0.5));
      robots.period[id] = kStep + drift;
      first_end = static_cast<Time>(1 + clock.Below(spec.lifetime)) * robots.period[id];
    }
    ScheduleRobot(0, EventRank::kRobotStep, id);
    ScheduleRobot(first_end, EventRank::kGenerationEnd, id, robots.epoch[id]);
  }
  Schedule(world_.checkpoint_period(), EventRank::kCheckpoint, 0);
  if (world_.sun_period() > 0) {
    Schedule(world_.sun_period(), EventRank::kEnvironmentChange, kSunEntity);
  }
  if (spec.energy_enabled && spec.energy_from_generation > 0) {
    Schedule(std::int64_t{spec.energy_from_generation} * world_.lifetime_time(),
             EventRank::kEnvironmentChange, kSetupEntity);
  }
  if (spec.pressure_start_step > 0) {
    Schedule(StepsToTime(static_cast<std::int64_t>(spec.pressure_start_step)),
             EventRank::kEnvironmentChange, kPressureEntity);
  }
}

void Simulation::Schedule(Time time, EventRank rank, std::uint32_t entity, std::uint32_t token) {
  MEDEA_CHECK(!IsRobotRank(rank));
  Push(time, rank, entity, state_.global_sequence++, token);
}

void Simulation::ScheduleRobot(Time time, EventRank rank, RobotId id, std::uint32_t token) {
  MEDEA_CHECK(IsRobotRank(rank));
  Push(time, rank, id, state_.robots.sequence[id]++, token);
}

void Simulation::Push(Time time, EventRank rank, std::uint32_t entity, std::uint32_t sequence,
                      std::uint32_t token) {
  state_.queue.Push(ScheduledEvent{time, rank, entity, sequence, token});
}

void Simulation::Run() {
  while (RunUntil(world_.end_time() + 1)) {
  }
}

bool Simulation::RunUntil(Time limit) { return RunBefore(limit, EventRank::kEnvironmentChange); }

bool Simulation::RunBefore(Time limit, EventRank limit_rank) {
  HandleEventsBefore(limit, limit_rank);
  RestoreIdOrder();
  return !state_.done;
}

void Simulation::HandleEventsBefore(Time limit, EventRank limit_rank) {
  const Time end = world_.end_time();
  while (!state_.done && !state_.queue.Empty()) {
    const ScheduledEvent& top = state_.queue.Top();
    // The run ends at end_time after the generations that end there and the last checkpoint:
    // nothing starts at end_time, and a change of the world then would change nothing.
    if (top.time > end || (top.time == end && top.rank >= EventRank::kRobotStep)) {
      EndRun(end);
      break;
    }
    if (top.time > limit || (top.time == limit && top.rank >= limit_rank)) return;
    if (top.time == end && top.rank < EventRank::kGenerationEnd) {
      state_.queue.Pop();
      continue;
    }
    state_.queue.PopBatch(&batch_);
    state_.now = batch_.front().time;
    Dispatch(batch_);
    // A run that stops at extinction ends within this batch, at its time.
    if (state_.done) EmitFinalPoses(state_.now);
  }
  if (!state_.done && state_.queue.Empty()) EndRun(state_.now);
}

void Simulation::EndRun(Time time) {
  state_.done = true;
  EmitFinalPoses(time);
}

void Simulation::EmitPose(RobotId r, Time time) {
  const RobotTable& robots = state_.robots;
  Emit(PoseEvent{time, IdOf(r), robots.position[r].x, robots.position[r].y, robots.heading[r]});
  pose_time_[r] = time;
}

// The run's last moment gets a pose of every robot, so that where the run ended can be read from
// the log itself even when it ends between two samples. A robot sampled at that very time (in
// the step batch of a run that stopped at extinction) already has its pose.
void Simulation::EmitFinalPoses(Time time) {
  if (options_.pose_every == 0) return;
  for (RobotId id = 0; id < state_.robots.count; ++id) {
    const std::uint32_t r = RowOf(id);
    if (pose_time_[r] != time) EmitPose(r, time);
  }
}

void Simulation::Dispatch(const std::vector<ScheduledEvent>& batch) {
  switch (batch.front().rank) {
    case EventRank::kEnvironmentChange: HandleEnvironmentChanges(batch); break;
    case EventRank::kFoodRegrow: HandleFoodRegrowth(batch); break;
    case EventRank::kGenerationEnd: HandleGenerationEnds(batch); break;
    case EventRank::kCheckpoint: HandleCheckpoint(batch.front().time); break;
    case EventRank::kRobotStep: HandleSteps(batch); break;
    case EventRank::kBroadcast: HandleBroadcasts(batch); break;
  }
}

void Simulation::HandleEnvironmentChanges(const std::vector<ScheduledEvent>& batch) {
  const ScenarioSpec& spec = world_.spec();
  for (const ScheduledEvent& e : batch) {
    switch (e.entity) {
      case kSunEntity:
        state_.sun_index = (state_.sun_index + 1) % spec.sun_positions.size();
        Emit(EnvironmentChangeEvent{e.time, EnvironmentChangeKind::kSunMove,
                                    static_cast<double>(state_.sun_index)});
        Schedule(e.time + world_.sun_period(), EventRank::kEnvironmentChange, kSunEntity);
        break;
      case kSetupEntity:
        // End of the free run: the food appears and every robot starts with a full tank.
        state_.energy_phase = true;
        state_.food.SetAllAvailable(true);
        std::fill(state_.robots.energy.begin(), state_.robots.energy.end(), spec.energy_initial);
        Emit(EnvironmentChangeEvent{e.time, EnvironmentChangeKind::kSetupSwitch, 1.0});
        break;
      case kPressureEntity:
        state_.lag_max += spec.pressure_increment;
        Emit(EnvironmentChangeEvent{e.time, EnvironmentChangeKind::kPressure,
                                    static_cast<double>(state_.lag_max)});
        Schedule(e.time + StepsToTime(spec.pressure_every), EventRank::kEnvironmentChange,
                 kPressureEntity);
        break;
      default: MEDEA_CHECK(false);
    }
  }
}

void Simulation::HandleFoodRegrowth(const std::vector<ScheduledEvent>& batch) {
  for (const ScheduledEvent& e : batch) {
    MEDEA_CHECK(!state_.food.available(e.entity));
    state_.food.SetAvailable(e.entity, true);
  }
}

void Simulation::HandleCheckpoint(Time time) {
  Emit(CheckpointEvent{time, StateDigest(), ActiveCount()});
  Schedule(time + world_.checkpoint_period(), EventRank::kCheckpoint, 0);
}

std::vector<std::uint8_t> Simulation::SaveState() const {
  MEDEA_CHECK(state_.robots.order.identity());  // RunBefore restores it
  return EncodeState(state_);
}

void Simulation::RebuildSpeedCaches() {
  caches_.Rebuild(state_.robots.position);
}

std::uint64_t Simulation::StateDigest() const {
  return DigestOf(state_, world_.spec().energy_maturity_steps > 0);
}

}  // namespace medea
