// Simulation set-up, the event loop, environment changes, checkpoints and the state digest.
// Steps live in simulation_steps.cpp, generation ends and deaths in simulation_lifetimes.cpp.
#include "engine/simulation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/check.h"
#include "engine/motion.h"
#include "engine/state_digest.h"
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

void RobotTable::Resize(std::uint32_t robot_count, std::uint32_t weights_per_robot,
                        std::uint32_t outputs_per_robot, std::uint32_t max_list_size) {
  count = robot_count;
  weight_count = weights_per_robot;
  output_count = outputs_per_robot;
  position.assign(count, Vec2{});
  heading.assign(count, 0.0);
  heading_cos.assign(count, 1.0);
  heading_sin.assign(count, 0.0);
  active.assign(count, 0);
  genome.assign(count, kNoGenome);
  sigma.assign(count, 0.0);
  depth.assign(count, 0);
  weights.assign(std::size_t{count} * weight_count, 0.0);
  has_previous.assign(count, 0);
  previous_weights.assign(std::size_t{count} * weight_count, 0.0);
  inactive_generations.assign(count, 0);
  lists.assign(count, GenomeList{});
  for (GenomeList& list : lists) list.Configure(weight_count, max_list_size);
  energy.assign(count, 0.0);
  deaf.assign(count, 0);
  needs_revival.assign(count, 0);
  silent_steps.assign(count, 0);
  active_steps.assign(count, 0);
  harvested.assign(count, 0.0);
  consumed.assign(count, 0.0);
  period.assign(count, kStep);
  steps.assign(count, 0);
  sequence.assign(count, 0);
  epoch.assign(count, 0);
  outputs.assign(std::size_t{count} * output_count, 0.0);
  genome_rng.assign(count, RandomStream{});
  selection_rng.assign(count, RandomStream{});
  mutation_rng.assign(count, RandomStream{});
}

void RobotTable::SetHeading(RobotId r, double h) {
  heading[r] = h;
  dm::SinCos(h, &heading_sin[r], &heading_cos[r]);
}

Simulation::Simulation(World world, const RunOptions& options, EventSink* sink)
    : world_(std::move(world)), options_(options), sink_(sink) {}

Result<std::unique_ptr<Simulation>> Simulation::Create(World world, const RunOptions& options,
                                                       EventSink* sink) {
  std::unique_ptr<Simulation> sim(new Simulation(std::move(world), options, sink));
  Result<Ok> init = sim->Initialise();
  if (!init) return Error{init.error()};
  return sim;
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
      if (!DiscCollides(world_, grid_, p, id)) {
        robots_.position[id] = p;
        grid_.Insert(id, p);
        placed = true;
      }
    }
    if (!placed) {
      return Error{"cannot place robot " + std::to_string(id) + " on free space after " +
                   std::to_string(kPlacementAttempts) +
                   " attempts: the arena is too crowded (lower robots.count)"};
    }
    robots_.SetHeading(id, rng.Uniform(-dm::kPi, dm::kPi));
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
  food_.Build(spec.width, spec.height, std::max(kFoodCell, MinGridCell(spec.width, spec.height)),
              std::move(positions));
  regrow_at_.assign(spec.food_count, 0);
  return Ok{};
}

Result<Ok> Simulation::Initialise() {
  const ScenarioSpec& spec = world_.spec();
  const std::uint64_t seed = options_.seed;
  const ControllerShape& shape = world_.controller();
  const std::uint32_t n = spec.robot_count;
  if (!options_.initial_genomes.empty()) {
    if (options_.initial_genomes.size() != n) {
      return Error{"initial genomes: expected one per robot (" + std::to_string(n) + "), got " +
                   std::to_string(options_.initial_genomes.size())};
    }
    for (const InjectedGenome& g : options_.initial_genomes) {
      if (g.weights.size() != shape.WeightCount()) {
        return Error{"initial genomes: expected " + std::to_string(shape.WeightCount()) +
                     " weights each, got " + std::to_string(g.weights.size())};
      }
    }
  }
  next_genome_id_ = options_.first_genome_id;

  robots_.Resize(n, shape.WeightCount(), shape.outputs, spec.max_list_size);
  thinking_.reserve(n);
  inputs_.assign(std::size_t{n} * shape.inputs, 0.0);
  std::size_t column = 0;
  for (InputGroup group : spec.inputs) {
    if (group == InputGroup::kSun) sun_input_column_ = column;
    column += InputGroupWidth(group);
  }
  first_sums_.assign(std::size_t{n} * std::max(shape.hidden, shape.outputs), 0.0);
  second_sums_.assign(std::size_t{n} * shape.outputs, 0.0);
  broadcasting_.assign(n, 0);
  if (n <= kMaxHeardMatrixRobots) heard_.assign(std::size_t{n} * n, kNoGenome);
  step_order_rng_ = RandomStream(seed, RandomPurpose::kStepOrder, 0);

  const double r = world_.robot_radius();
  // The live grid answers only contact queries (reach: a diameter) during moves: cells of two
  // diameters hold few robots even in a packed cluster, and a query visits at most 2 x 2 cells.
  const double min_cell = MinGridCell(spec.width, spec.height);
  grid_.Reset(spec.width, spec.height, std::max(4 * r, min_cell), n);
  // Snapshot cells of one sensor reach: a sensing query (the square of half-side reach) covers
  // 2 or 3 rows of 2 or 3 cells. Each row costs a few operations and the vector filter is cheap
  // per candidate, so larger cells cost little and smaller ones add rows to every query
  // (docs/performance.md, "Snapshot cell size").
  const double reach = spec.sensor_range + 2 * r;
  snapshot_.Configure(spec.width, spec.height, std::max({reach, 2 * r, min_cell}), n);
  coverage_.Configure(spec.width, spec.height, n);
  fuse_sensing_with_radio_ =
      spec.radio_radius <= spec.sensor_range + 2 * r &&
      std::find(spec.inputs.begin(), spec.inputs.end(), InputGroup::kProximity) != spec.inputs.end();
  proximity_cache_.assign(std::size_t{n} * kProximityRays, 1.0);
  proximity_version_.assign(n, ~std::uint64_t{0});  // never a snapshot's version
  const double nearby_radius = 2 * r + 2 * spec.v_max;
  nearby_radius_ = nearby_radius <= reach ? nearby_radius : 0.0;
  nearby_ids_.assign(nearby_radius_ > 0 ? std::size_t{n} * NearbyRobots::kRoom : 0, 0);
  nearby_count_.assign(n, 0);
  nearby_version_.assign(n, ~std::uint64_t{0});

  if (Result<Ok> placed = PlaceRobots(); !placed) return placed;
  if (Result<Ok> placed = PlaceFood(); !placed) return placed;
  for (RobotId id = 0; id < n; ++id) coverage_.Visit(id, robots_.position[id]);

  // Energy: a run with a free run first keeps the food away and the energy out of play until
  // the setup switch.
  lag_max_ = spec.lag_max;
  energy_phase_ = spec.energy_enabled && spec.energy_from_generation == 0;
  robots_.energy.assign(n, spec.energy_enabled ? spec.energy_initial : 0.0);
  food_.SetAllAvailable(energy_phase_);

  for (RobotId id = 0; id < n; ++id) {
    robots_.genome_rng[id] = RandomStream(seed, RandomPurpose::kInitialGenome, id);
    robots_.selection_rng[id] = RandomStream(seed, RandomPurpose::kSelection, id);
    robots_.mutation_rng[id] = RandomStream(seed, RandomPurpose::kMutation, id);
  }

  // Clocks. Synchronous: every robot ends its generations at multiples of the lifetime.
  // Asynchronous: each robot's first generation ends after 1..L of its own steps, as if its
  // clock had been running before time 0; with drift, each robot has its own step period.
  for (RobotId id = 0; id < n; ++id) {
    Time first_end = world_.lifetime_time();
    if (spec.generation_mode == GenerationMode::kAsynchronous) {
      RandomStream clock(seed, RandomPurpose::kClock, id);
      const double u = clock.Uniform(-1.0, 1.0);
      const Time drift = static_cast<Time>(std::floor(kStep * spec.period_drift * u + 0.5));
      robots_.period[id] = kStep + drift;
      first_end = static_cast<Time>(1 + clock.Below(spec.lifetime)) * robots_.period[id];
    }
    if (options_.initial_genomes.empty()) {
      GiveRandomGenome(id, 0, BirthCause::kInitial);
    } else {
      const InjectedGenome& g = options_.initial_genomes[id];
      std::copy(g.weights.begin(), g.weights.end(), robots_.Weights(id).begin());
      robots_.sigma[id] = g.sigma;
      robots_.depth[id] = g.depth;
      SetActive(id, true);
      EmitBirth(id, 0, g.source, BirthCause::kInjected);
    }
    Schedule(0, EventRank::kRobotStep, id);
    Schedule(first_end, EventRank::kGenerationEnd, id, robots_.epoch[id]);
  }
  Schedule(world_.checkpoint_period(), EventRank::kCheckpoint, 0);
  if (world_.sun_period() > 0) Schedule(world_.sun_period(), EventRank::kEnvironmentChange, kSunEntity);
  if (spec.energy_enabled && spec.energy_from_generation > 0) {
    Schedule(std::int64_t{spec.energy_from_generation} * world_.lifetime_time(),
             EventRank::kEnvironmentChange, kSetupEntity);
  }
  if (spec.pressure_start_step > 0) {
    Schedule(StepsToTime(static_cast<std::int64_t>(spec.pressure_start_step)),
             EventRank::kEnvironmentChange, kPressureEntity);
  }
  return Ok{};
}

std::uint32_t Simulation::NextSequence(EventRank rank, std::uint32_t entity) {
  if (IsRobotRank(rank)) return robots_.sequence[entity]++;
  return global_sequence_++;
}

void Simulation::Schedule(Time time, EventRank rank, std::uint32_t entity, std::uint32_t token) {
  queue_.Push(ScheduledEvent{time, rank, entity, NextSequence(rank, entity), token});
}

void Simulation::Run() {
  while (RunUntil(world_.end_time() + 1)) {
  }
}

bool Simulation::RunUntil(Time limit) {
  const Time end = world_.end_time();
  while (!done_ && !queue_.Empty()) {
    const ScheduledEvent& top = queue_.Top();
    // The run ends at end_time after the generations that end there and the last checkpoint:
    // nothing starts at end_time, and a change of the world then would change nothing.
    if (top.time > end || (top.time == end && top.rank >= EventRank::kRobotStep)) {
      done_ = true;
      break;
    }
    if (top.time >= limit) return true;
    if (top.time == end && top.rank < EventRank::kGenerationEnd) {
      queue_.Pop();
      continue;
    }
    queue_.PopBatch(&batch_);
    now_ = batch_.front().time;
    Dispatch(batch_);
  }
  if (queue_.Empty()) done_ = true;
  return !done_;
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
        sun_index_ = (sun_index_ + 1) % spec.sun_positions.size();
        Emit(EnvironmentChangeEvent{e.time, EnvironmentChangeKind::kSunMove,
                                    static_cast<double>(sun_index_)});
        Schedule(e.time + world_.sun_period(), EventRank::kEnvironmentChange, kSunEntity);
        break;
      case kSetupEntity:
        // End of the free run: the food appears and every robot starts with a full tank.
        energy_phase_ = true;
        food_.SetAllAvailable(true);
        std::fill(robots_.energy.begin(), robots_.energy.end(), spec.energy_initial);
        Emit(EnvironmentChangeEvent{e.time, EnvironmentChangeKind::kSetupSwitch, 1.0});
        break;
      case kPressureEntity:
        lag_max_ += spec.pressure_increment;
        Emit(EnvironmentChangeEvent{e.time, EnvironmentChangeKind::kPressure,
                                    static_cast<double>(lag_max_)});
        Schedule(e.time + StepsToTime(spec.pressure_every), EventRank::kEnvironmentChange,
                 kPressureEntity);
        break;
      default: MEDEA_CHECK(false);
    }
  }
}

void Simulation::HandleFoodRegrowth(const std::vector<ScheduledEvent>& batch) {
  for (const ScheduledEvent& e : batch) {
    MEDEA_CHECK(!food_.available(e.entity));
    food_.SetAvailable(e.entity, true);
  }
}

void Simulation::HandleCheckpoint(Time time) {
  Emit(CheckpointEvent{time, StateDigest(), ActiveCount()});
  Schedule(time + world_.checkpoint_period(), EventRank::kCheckpoint, 0);
}

std::uint64_t Simulation::StateDigest() const {
  Digest64 d;
  d.Add(static_cast<std::uint64_t>(now_));
  d.Add(next_genome_id_);
  d.Add(sun_index_);
  d.Add(energy_phase_);
  d.Add(lag_max_);
  d.Add(active_count_);
  d.Add(static_cast<std::uint64_t>(extinction_time_));
  d.Add(step_order_rng_.counter());
  for (RobotId r = 0; r < robots_.count; ++r) {
    d.AddDouble(robots_.position[r].x);
    d.AddDouble(robots_.position[r].y);
    d.AddDouble(robots_.heading[r]);
    d.Add(robots_.active[r]);
    d.Add(robots_.genome[r]);
    d.AddDouble(robots_.sigma[r]);
    d.Add(robots_.depth[r]);
    d.AddDoubles(robots_.Weights(r));
    d.Add(robots_.has_previous[r]);
    d.AddDoubles({robots_.previous_weights.data() + std::size_t{r} * robots_.weight_count,
                  robots_.weight_count});
    d.Add(robots_.inactive_generations[r]);
    d.AddDouble(robots_.energy[r]);
    d.Add(robots_.deaf[r]);
    d.Add(robots_.needs_revival[r]);
    // Only when the rule is on, so that the digests of runs without it stay what they were.
    if (world_.spec().energy_maturity_steps > 0) d.Add(robots_.silent_steps[r]);
    d.Add(robots_.active_steps[r]);
    d.AddDouble(robots_.harvested[r]);
    d.AddDouble(robots_.consumed[r]);
    d.Add(coverage_.visited(r));
    for (std::uint64_t word : coverage_.bits(r)) d.Add(word);
    d.Add(static_cast<std::uint64_t>(robots_.period[r]));
    d.Add(robots_.steps[r]);
    d.Add(robots_.epoch[r]);
    d.Add(robots_.genome_rng[r].counter());
    d.Add(robots_.selection_rng[r].counter());
    d.Add(robots_.mutation_rng[r].counter());
    const GenomeList& list = robots_.lists[r];
    d.Add(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      d.Add(list.entry(i).id);
      d.Add(list.entry(i).sender);
      d.AddDouble(list.entry(i).sigma);
      d.Add(list.entry(i).depth);
      d.AddDoubles(list.weights(i));
    }
  }
  for (FoodId item = 0; item < food_.size(); ++item) {
    d.Add(food_.available(item));
    if (!food_.available(item)) d.Add(static_cast<std::uint64_t>(regrow_at_[item]));
  }
  return d.value();
}

}  // namespace medea
