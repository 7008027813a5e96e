// Simulation: one run from a compiled World and a seed (docs/model.md): the world, the robots'
// steps and the events, with the adaptation algorithm the scenario names (engine/adaptation.h).
//
// Why a run is deterministic:
//  - every decision is driven by the event queue's total order (engine/event_queue.h);
//  - every random draw comes from a counter-based stream keyed by (seed, purpose, entity)
//    (numeric/random_stream.h), so no draw depends on how many draws another part made;
//  - the trajectory path uses only our own transcendental functions (numeric/det_math.h) and
//    plain arithmetic compiled with -ffp-contract=off;
//  - within a step every robot senses and thinks from the same snapshot (order-free), then the
//    robots move one by one in an order shuffled from the run's kStepOrder stream, and broadcast
//    in that same order, each to its receivers in robot id order;
//  - nothing iterates an unordered container, and sinks only observe;
//  - where each robot's state sits in memory (its row: engine/storage_order.h) decides nothing:
//    every order the model sees is one of robot ids.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/result.h"
#include "engine/adaptation.h"
#include "engine/model_state.h"
#include "engine/motion.h"
#include "engine/reality_gap.h"
#include "engine/sensors.h"
#include "engine/speed_caches.h"
#include "engine/world.h"
#include "events/event_sink.h"

namespace medea {

inline constexpr const char* kEngineVersion = MEDEA_ENGINE_VERSION;

// A genome placed into a robot from outside the run (the battle experiment: replay/battle.h).
struct InjectedGenome {
  GenomeId source = kNoGenome;  // the genome it copies (recorded as the birth's parent)
  std::uint32_t depth = 0;      // depth given to the copy (usually the source's depth + 1)
  double sigma = 0.0;
  std::vector<double> weights;  // REQUIRES: the controller's weight count
};

struct RunOptions {
  std::uint64_t seed = 1;
  // Emit every robot's pose every k of its steps, and at the run's last moment; 0: never.
  std::uint32_t pose_every = 0;
  // When not empty: one genome per robot (robot i gets initial_genomes[i]) instead of random
  // initial genomes; births of cause kInjected.
  std::vector<InjectedGenome> initial_genomes;
  // false: selected genomes are copied without Gaussian noise (the battle's "mutation off").
  bool mutate = true;
  // Genome ids start here (so that copies in a battle do not collide with the source log's ids).
  GenomeId first_genome_id = 0;
  // The broadcasts and the moves ask the memory for robots ahead only in a batch of at least
  // this many: a smaller swarm's state stays in the caches, where asking ahead only costs
  // instructions. A speed setting, which changes no decision (tests run it both ways).
  std::size_t ask_ahead_from = 4096;
  // In a swarm of at least sort_rows_from robots, the robots' rows in memory follow where they
  // are in the arena (engine/storage_order.h): sorted again each time the swarm has taken
  // sort_rows_every steps per robot (0: never), so that neighbours' state shares cache lines
  // and pages. A speed setting, which changes no decision (tests run it every step).
  std::uint32_t sort_rows_every = 32;
  std::uint32_t sort_rows_from = 4096;
  // Tests: each sort draws a random order instead of the arena's.
  bool shuffle_rows = false;
};

class Simulation final : private AdaptationHost {
 public:
  // REQUIRES: sink outlives the simulation (it may be null: events are then dropped).
  static Result<std::unique_ptr<Simulation>> Create(World world, const RunOptions& options,
                                                    EventSink* sink);
  // A simulation that goes on from a state saved by SaveState, in a run of the same world and
  // options: from there it emits the very events the saved run emitted. Emits nothing itself.
  static Result<std::unique_ptr<Simulation>> Restore(World world, const RunOptions& options,
                                                     EventSink* sink,
                                                     std::span<const std::uint8_t> state);

  // Runs to the end of the scenario (world.end_time()), or to extinction when the scenario
  // stops there.
  void Run();
  // Handles every event before time `limit` (and never past the end). Returns !Done().
  bool RunUntil(Time limit);
  // Handles every event up to and including the checkpoint at time t, and none of the robot
  // steps at t: the moment a snapshot is taken. Returns !Done().
  bool RunThroughCheckpoint(Time t) { return RunBefore(t, EventRank::kRobotStep); }
  bool Done() const { return state_.done; }
  Time now() const { return state_.now; }

  const World& world() const { return world_; }
  // For measurements (bench/bench_memory.cpp): the whole state and the caches.
  const ModelState& model_state() const { return state_; }
  const SpeedCaches& speed_caches() const { return caches_; }
  const RobotTable& robots() const { return state_.robots; }
  const FoodField& food() const { return state_.food; }
  const CoverageMap& coverage() const { return state_.coverage; }
  std::uint32_t ActiveCount() const { return state_.active_count; }
  std::size_t sun_index() const { return state_.sun_index; }
  bool energy_phase() const { return state_.energy_phase; }
  std::uint32_t lag_max() const { return state_.lag_max; }
  // The reality gap's state (engine/reality_gap.h): dropouts and the sun readings robots see.
  const RealityGapState& reality_gap() const { return state_.gap; }
  // The time no robot was active and none could become active again; -1 while the swarm lives.
  Time extinction_time() const { return state_.extinction_time; }
  // Digest of the full state (engine/state_digest.h), as logged at every checkpoint.
  std::uint64_t StateDigest() const;
  // The model state as bytes (engine/state_codec.h), for Restore. Between two times.
  std::vector<std::uint8_t> SaveState() const;
  // Drops the speed caches and derives them again from the model state, as a restored run
  // does. Between two times it changes nothing that follows: no event, no digest.
  void RebuildSpeedCaches();

 private:
  friend class MedeaAdaptation;  // mEDEA's rules are the lifetimes' code below

  Simulation(World world, const RunOptions& options, EventSink* sink);
  // AdaptationHost: what the adaptation algorithm may reach.
  ModelState& model() override { return state_; }
  const World& compiled_world() const override { return world_; }
  std::uint64_t seed() const override { return options_.seed; }
  // Handles every event before (time, rank) in the queue's order, and leaves every robot at the
  // row of its id. Returns !Done().
  bool RunBefore(Time time, EventRank rank);
  void HandleEventsBefore(Time time, EventRank rank);
  // Marks the run done at `time`, its last moment (simulation.cpp).
  void EndRun(Time time);
  void EmitPose(RobotId r, Time time);
  void EmitFinalPoses(Time time);
  // Checks what a decoded state refers to: robots, food items, suns and senders that exist.
  Result<Ok> CheckRestored() const;

  // Set-up, in this order (simulation.cpp).
  Result<Ok> Initialise();
  Result<Ok> ValidateOptions() const;
  void Allocate();
  Result<Ok> PlaceRobots();  // and each robot's first visited cell
  Result<Ok> PlaceFood();
  void StartEnergy();
  void SeedStreams();
  void GiveFirstGenomes();
  void ScheduleFirstEvents();

  void Emit(const Event& event) override {
    if (sink_ != nullptr) sink_->Record(event);
  }
  // A global event or a food item's (a robot's: ScheduleRobot).
  void Schedule(Time time, EventRank rank, std::uint32_t entity, std::uint32_t token = 0);
  // An event of robot id.
  void ScheduleRobot(Time time, EventRank rank, RobotId id, std::uint32_t token = 0);
  void Push(Time time, EventRank rank, std::uint32_t entity, std::uint32_t sequence,
            std::uint32_t token);
  RobotId IdOf(std::uint32_t r) const { return state_.robots.IdOf(r); }
  std::uint32_t RowOf(RobotId id) const { return state_.robots.order.row_of(id); }

  // Rows (simulation_rows.cpp): the robots' order in memory, never seen by the model.
  // Sorts the rows when the swarm has taken enough steps since the last sort (RunOptions).
  void MaybeSortRows(std::size_t stepping);
  std::vector<std::uint32_t> RowsInArenaOrder() const;
  std::vector<std::uint32_t> RowsShuffled();
  // Row s gets the robot at row from[s], in every per-robot column; the speed caches, which name
  // robots by row, are rebuilt.
  void ReorderRows(std::span<const std::uint32_t> from);
  void RestoreIdOrder();
  // The rows of the robots in a batch of their events: in row order when it holds every robot,
  // in the batch's (id) order otherwise.
  void RowsOf(const std::vector<ScheduledEvent>& batch, std::vector<std::uint32_t>* rows) const;

  // Dispatch (simulation.cpp).
  void Dispatch(const std::vector<ScheduledEvent>& batch);
  void HandleEnvironmentChanges(const std::vector<ScheduledEvent>& batch);
  void HandleFoodRegrowth(const std::vector<ScheduledEvent>& batch);
  void HandleCheckpoint(Time time);

  // Steps: sensing, moving, harvesting, broadcasting (simulation_steps.cpp).
  void HandleSteps(const std::vector<ScheduledEvent>& batch);
  // Part 1 of a step for n of its thinking robots (at most kThinkBlock).
  void ThinkAndTurn(const RobotId* ids, std::size_t n);
  void HandleBroadcasts(const std::vector<ScheduledEvent>& batch);
  // senders_ becomes the rows of the batch's senders (all flagged in broadcasting_), in row
  // order when the batch is large.
  void SenderRows(const std::vector<ScheduledEvent>& batch);
  // Appends the robots within sender's radio range (and senses sender's next proximity reading
  // on the way when the two queries fuse).
  void AppendHeard(RobotId sender, std::vector<RobotId>* out);
  // Drops from sender's receivers in heard_ those whose lists its genome cannot change.
  void DropSettled(RobotId sender);
  // The radius of AppendHeard's snapshot query.
  double HeardQueryRadius() const;
  // Ask the memory for what AppendHeard (the sender's own lines, or the snapshot rows around it)
  // and DropSettled will read and write for sender, without changing anything.
  void PrefetchSender(RobotId sender) const;
  void PrefetchHeard(RobotId sender) const;
  void PrefetchJudged(RobotId sender) const;
  void ComputeInputs(RobotId r, double* inputs);
  // SenseProximity for r, with r's nearby list when lists are on.
  void SenseRobot(RobotId r, double* out, double radio_radius, std::vector<RobotId>* within);
  // Moves (simulation_moves.cpp): order_ becomes the batch's robots in the step's shuffled
  // order; the robots move, harvest and consume.
  void ShuffleStepOrder(const std::vector<ScheduledEvent>& batch);
  void MoveRobots(Time time);
  // Moves the thinking robots with nobody nearby, in row order, and flags them in moved_alone_.
  void MoveAloneRobots();
  void MoveInOrder(const std::vector<RobotId>& order, Time time);
  // Asks the memory for what r's move reads, without changing anything.
  void PrefetchMove(RobotId r) const;
  // Marks the cells the robots stand in, in the order given.
  void VisitCells(const std::vector<RobotId>& robots);
  void Harvest(RobotId r, Time time);
  void ConsumeEnergy(RobotId r, Time time);
  void Receive(RobotId receiver, RobotId sender, Time time);

  // Lifetimes: generation ends, selection, death, revival (simulation_lifetimes.cpp).
  void HandleGenerationEnds(const std::vector<ScheduledEvent>& batch);
  void EndGeneration(RobotId r, Time time);
  void EndLifetime(RobotId r, Time time) override;
  std::size_t Select(RobotId r, SelectionKind* method);
  void GiveRandomGenome(RobotId r, Time time, BirthCause cause);
  void EmitBirth(RobotId r, Time time, GenomeId parent, BirthCause cause) override;
  void SetActive(RobotId r, bool active) override;
  void Die(RobotId r, Time time);
  void Revive(RobotId r, Time time);  // refills a robot that died, which becomes silent a while
  void ClearList(RobotId r);
  void CheckExtinction(Time time);

  World world_;
  RunOptions options_;
  EventSink* sink_;

  ModelState state_;
  SpeedCaches caches_;
  std::unique_ptr<Adaptation> adaptation_;  // the algorithm the scenario names
  bool observes_steps_ = false;              // adaptation_->ObservesSteps()

  // Scratch, reused to keep the hot path free of allocation. Between two times it holds
  // nothing the next time reads.
  std::vector<ScheduledEvent> batch_;
  std::uint64_t steps_since_sort_ = ~std::uint64_t{0} / 2;  // robot-steps; the first step sorts
  std::uint64_t sorts_ = 0;
  std::vector<std::uint32_t> stepping_;  // the step batch's rows (RowsOf)
  std::vector<std::uint32_t> senders_;   // the broadcast batch's rows (SenderRows)
  std::vector<RobotId> order_;
  std::vector<RobotId> step_order_;        // the last step batch, in the order robots moved
  std::vector<std::uint8_t> broadcasting_;  // robot has a pending Broadcast at the current time
  std::vector<Time> pose_time_;             // time of each robot's last pose; only the current
                                            // time's entries are ever read
  // Scratch of HandleBroadcasts: per sender, a count and its receivers; where each sender's are.
  std::vector<RobotId> heard_;
  std::vector<std::uint32_t> heard_at_;
  // Scratch of HandleSteps: the robots that think in this step, in batch order, and the inputs
  // and layers' sums (then activations) of a block of them, robot after robot.
  static constexpr std::size_t kThinkBlock = 64;
  std::vector<RobotId> thinking_;
  // Scratch of MoveRobots: the robots that moved alone, and the others in the shuffled order.
  std::vector<std::uint8_t> moved_alone_;
  std::vector<RobotId> crowded_;
  std::vector<double> inputs_;
  std::vector<double> first_sums_;
  std::vector<double> second_sums_;
  LandmarkScratch landmark_scratch_;
  SunScratch sun_scratch_;
  TurnScratch turn_scratch_;
  std::vector<std::uint32_t> tournament_;
  std::vector<FoodId> contacts_;
  // The sun's bearing in each row of inputs_ (the distance follows), or kNoColumn.
  static constexpr std::size_t kNoColumn = ~std::size_t{0};
  std::size_t sun_input_column_ = kNoColumn;
};

}  // namespace medea
