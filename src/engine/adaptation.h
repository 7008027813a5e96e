// Adaptation: the algorithm by which every robot changes its genome (docs/model.md, "Adaptation
// algorithms"), behind one per-robot interface: mEDEA (engine/medea_adaptation.h) and the (1+1)
// algorithms (engine/one_plus_one.h). The simulation calls it at a robot's first genome, after
// each step's thinking (when it asks) and at the end of each of the robot's periods (a generation,
// an evaluation); sensing, motion, the event queue and the log writer know nothing of it.
//
// Why it stays deterministic: every call comes from an event in the queue's total order, in the
// order the simulation handles robots (generation ends in robot id order, steps in batch order);
// an algorithm draws only from its own per-robot streams (seed, purpose, robot id) and keeps all
// its state in ModelState, which the digest and the snapshot cover.
//
// A robot is passed as its row in the per-robot columns (engine/storage_order.h), which need not
// be its id: what the log or a stream sees takes robots.IdOf(r).
#pragma once

#include <cstdint>
#include <memory>

#include "common/ids.h"
#include "common/time.h"
#include "engine/model_state.h"
#include "engine/world.h"
#include "events/event.h"

namespace medea {

// What an algorithm may do to the run besides changing ModelState itself.
class AdaptationHost {
 public:
  virtual ModelState& model() = 0;
  virtual const World& compiled_world() const = 0;
  virtual std::uint64_t seed() const = 0;
  virtual void Emit(const Event& event) = 0;
  // Gives robot r's genome (its weights, sigma and depth in the RobotTable, set by the caller)
  // the next genome id, and logs its birth.
  virtual void EmitBirth(RobotId r, Time time, GenomeId parent, BirthCause cause) = 0;
  // Logs what the robot did in the period that ends, and starts counting a new one.
  virtual void EndLifetime(RobotId r, Time time) = 0;
  virtual void SetActive(RobotId r, bool active) = 0;

 protected:
  ~AdaptationHost() = default;
};

class Adaptation {
 public:
  virtual ~Adaptation() = default;
  // Sizes the algorithm's state in ModelState and keys its random streams; a restored run
  // decodes the streams' counters afterwards.
  virtual void Prepare() {}
  // Time 0: robot r's first genome.
  virtual void Start(RobotId r) = 0;
  // True if ObserveStep is to be called (the step loop skips the calls otherwise).
  virtual bool ObservesSteps() const { return false; }
  // An active robot has sensed and thought, before it moves: its inputs and its outputs (after
  // tanh) of this step.
  virtual void ObserveStep(RobotId /*r*/, const double* /*inputs*/, const double* /*outputs*/) {}
  // The end of robot r's period, at `time`.
  virtual void EndPeriod(RobotId r, Time time) = 0;
};

class Simulation;

// The algorithm the world's scenario names. REQUIRES: sim and host outlive it.
std::unique_ptr<Adaptation> MakeAdaptation(const World& world, Simulation* sim,
                                           AdaptationHost* host);

}  // namespace medea
