// The event vocabulary: everything the engine tells the outside world
// (docs/model.md, "What the log records"; stored as docs/log_format.md describes).
//
// The engine emits these, in event order, to an EventSink (events/event_sink.h). The log writer
// stores them, the reader gives them back, and verify compares a re-run with a log event by
// event, so every field here is part of the determinism contract: equal runs give equal events.
// Structs are plain values; fields hold stable ids (robot, genome, item), never slots.
#pragma once

#include <cstdint>
#include <string_view>
#include <variant>
#include <vector>

#include "common/ids.h"
#include "common/time.h"

namespace medea {

enum class BirthCause : std::uint8_t {
  kInitial = 0,    // random genome at time 0, no parent
  kSelection = 1,  // copied from a received genome and mutated; parent is that genome. In
                   //   (1+1): a challenger, the champion mutated; parent is the champion
  kRestart = 2,    // fresh random genome after too many inactive generations, no parent
  kInjected = 3,   // placed from outside (battle experiment); parent is the source genome
};

// What a (1+1) evaluation ran.
enum class EvaluationRole : std::uint8_t {
  kChallenger = 0,  // a new genome, the champion mutated
  kChampion = 1,    // the champion again (a re-evaluation): its fitness is overwritten
};

enum class SelectionKind : std::uint8_t { kRandom = 0, kKinTournament = 1 };

enum class EnvironmentChangeKind : std::uint8_t {
  kSunMove = 0,        // value: index of the new sun position
  kSetupSwitch = 1,    // value: index of the new setup (e.g. free run -> energy)
  kPressure = 2,       // value: new pressure parameter (e.g. EP_LagMax in steps)
};

// A genome comes into being in a robot.
struct BirthEvent {
  Time time = 0;
  RobotId robot = 0;
  GenomeId genome = kNoGenome;
  GenomeId parent = kNoGenome;  // kNoGenome for kInitial and kRestart
  std::uint32_t depth = 0;      // parent's depth + 1; 0 for a root
  double sigma = 0.0;
  BirthCause cause = BirthCause::kInitial;
  std::vector<double> weights;
  bool operator==(const BirthEvent&) const = default;
};

// The first reception of a genome id by a robot in the robot's current generation. Later
// receptions of the same id in that generation change nothing and are not events.
struct ReceptionEvent {
  Time time = 0;
  RobotId receiver = 0;
  RobotId sender = 0;
  GenomeId genome = kNoGenome;
  double sigma = 0.0;  // the sigma that came with this copy (after the sender's coin)
  bool operator==(const ReceptionEvent&) const = default;
};

// End of a robot's generation with a non-empty genome list. A BirthEvent of cause kSelection
// follows for the new genome.
struct SelectionEvent {
  Time time = 0;
  RobotId robot = 0;
  GenomeId ended_genome = kNoGenome;  // the genome of the generation that ends; none if inactive
  std::uint32_t candidates = 0;       // genome list size
  GenomeId chosen = kNoGenome;        // the parent of the new genome
  SelectionKind method = SelectionKind::kRandom;
  bool operator==(const SelectionEvent&) const = default;
};

// End of a robot's generation with an empty genome list: the robot becomes (or stays) inactive.
struct InactiveEvent {
  Time time = 0;
  RobotId robot = 0;
  GenomeId ended_genome = kNoGenome;      // none if it was already inactive
  std::uint32_t inactive_generations = 0;  // consecutive, this one included
  bool operator==(const InactiveEvent&) const = default;
};

// An inactive robot takes a fresh random genome; a BirthEvent of cause kRestart follows. In
// (1+1)-RESTART-ONLINE: the champion's re-evaluations ran out (inactive_generations is 0).
struct RestartEvent {
  Time time = 0;
  RobotId robot = 0;
  std::uint32_t inactive_generations = 0;
  bool operator==(const RestartEvent&) const = default;
};

// A robot's energy reached zero: its genome is lost.
struct DeathEvent {
  Time time = 0;
  RobotId robot = 0;
  GenomeId genome = kNoGenome;
  bool operator==(const DeathEvent&) const = default;
};

// A dead or exhausted robot is refilled and may listen again.
struct RevivalEvent {
  Time time = 0;
  RobotId robot = 0;
  double energy = 0.0;
  bool operator==(const RevivalEvent&) const = default;
};

struct HarvestEvent {
  Time time = 0;
  RobotId robot = 0;
  FoodId item = 0;
  double amount = 0.0;           // energy taken from the item
  double gained = 0.0;           // energy the robot kept (amount minus what the cap lost)
  double altruism_cost = 0.0;    // max(0, min(E_item, E_max - E_now) - amount)
  Time regrow_at = 0;
  bool operator==(const HarvestEvent&) const = default;
};

struct EnvironmentChangeEvent {
  Time time = 0;
  EnvironmentChangeKind kind = EnvironmentChangeKind::kSunMove;
  double value = 0.0;
  bool operator==(const EnvironmentChangeEvent&) const = default;
};

// A digest of the full state, computed from raw bits (engine/state_digest.h).
struct CheckpointEvent {
  Time time = 0;
  std::uint64_t digest = 0;
  std::uint32_t active_robots = 0;
  bool operator==(const CheckpointEvent&) const = default;
};

// Optional trajectory sample, every k steps when enabled.
struct PoseEvent {
  Time time = 0;
  RobotId robot = 0;
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  bool operator==(const PoseEvent&) const = default;
};

// The end of one lifetime of one robot (emitted at every generation end, before the selection
// or inactivity that follows): what the robot did during the lifetime that ends.
struct LifetimeEvent {
  Time time = 0;
  RobotId robot = 0;
  GenomeId genome = kNoGenome;       // the genome of the lifetime that ends; none if inactive
  std::uint32_t active_steps = 0;    // steps it spent active (moving and broadcasting)
  std::uint32_t cells_visited = 0;   // distinct 4 x 4 px cells its centre visited
  double energy_harvested = 0.0;     // energy gained from food
  double energy_consumed = 0.0;
  bool operator==(const LifetimeEvent&) const = default;
};

// (1+1): the end of one evaluation of one robot, after its LifetimeEvent.
struct EvaluationEvent {
  Time time = 0;
  RobotId robot = 0;
  GenomeId genome = kNoGenome;  // the genome evaluated
  EvaluationRole role = EvaluationRole::kChallenger;
  double fitness = 0.0;         // summed over the evaluation's steps after the recovery
  std::uint32_t reevaluations = 0;  // the champion's re-evaluations so far, this one included
  bool operator==(const EvaluationEvent&) const = default;
};

// (1+1): a challenger beat the champion and takes its place.
struct ChampionEvent {
  Time time = 0;
  RobotId robot = 0;
  GenomeId genome = kNoGenome;    // the new champion
  GenomeId previous = kNoGenome;  // the champion it replaces
  double fitness = 0.0;
  bool operator==(const ChampionEvent&) const = default;
};

// Alternative order is part of the log contract (events/log_format.h maps each to a schema
// union field): append new kinds at the end only.
using Event = std::variant<BirthEvent, ReceptionEvent, SelectionEvent, InactiveEvent,
                           RestartEvent, DeathEvent, RevivalEvent, HarvestEvent,
                           EnvironmentChangeEvent, CheckpointEvent, PoseEvent, LifetimeEvent,
                           EvaluationEvent, ChampionEvent>;

inline constexpr int kEventKindCount = std::variant_size_v<Event>;

// Stable lower-case names, used by `medea dump --kinds` and in messages.
std::string_view EventKindName(const Event& event);
std::string_view EventKindName(int kind_index);
Time EventTime(const Event& event);

}  // namespace medea
