// What `medea view` and `medea frame` record of a re-run: each robot's pose and state at chosen
// moments (frames), and the events a page needs besides (births with their weights, food taken
// and regrowing, sun moves).
//
// Frames are sampled from the simulation between events (replay/rerun.h); the events come from
// the re-run's matched stream, so both describe the logged run.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "engine/simulation.h"
#include "events/event.h"
#include "events/event_sink.h"

namespace medea {

// Robot states as the page shows them.
enum class ViewState : std::uint8_t {
  kActive = 0,     // carries a genome: moves, broadcasts
  kListening = 1,  // no genome: still, receiving
  kDeaf = 2,       // dead: still, not receiving
  kDead = 3,       // lost its genome when its energy ran out: still, listening, awaiting revival
};
ViewState RobotViewState(const RobotTable& robots, RobotId r);

// One frame-major table: element i * robots + r is robot r at frame i.
struct ViewFrames {
  std::uint32_t robots = 0;
  std::vector<Time> times;
  std::vector<float> x;
  std::vector<float> y;
  std::vector<float> heading;   // radians, as the engine keeps it
  std::vector<std::uint8_t> state;
  std::vector<std::int32_t> genome;  // births row, -1 for none
  std::vector<float> energy;    // empty when the scenario has no energy

  std::size_t count() const { return times.size(); }
  std::size_t At(std::size_t frame, RobotId r) const { return frame * robots + r; }
  // Keeps every `factor`-th frame, and the last one.
  void Thin(std::uint32_t factor);
  // Room for `frames` frames of `robot_count` robots, so that sampling never reallocates.
  void Reserve(std::size_t frames, std::uint32_t robot_count, bool with_energy);
};

struct ViewBirth {
  GenomeId id = kNoGenome;
  GenomeId parent = kNoGenome;
  Time time = 0;
  RobotId robot = 0;
  std::uint32_t depth = 0;
  double sigma = 0.0;
  BirthCause cause = BirthCause::kInitial;
};

struct FoodAbsence {
  FoodId item = 0;
  Time from = 0;
  Time to = 0;
};

// Collects the events a page needs. Births are kept in order with their weights as floats.
class ViewEventRecorder final : public EventSink {
 public:
  explicit ViewEventRecorder(EventSink* also) : also_(also) {}
  void Record(const Event& event) override;

  // The births row of a genome, or -1.
  std::int32_t RowOf(GenomeId genome) const;

  std::vector<ViewBirth> births;
  std::vector<float> weights;  // births x weight count
  std::vector<FoodAbsence> food_absences;
  std::vector<std::pair<Time, std::uint32_t>> sun_changes;  // (time, position index)
  Time setup_switch_time = -1;  // the first setup switch (the end of a free run), or -1

 private:
  EventSink* also_;
  std::unordered_map<GenomeId, std::int32_t> rows_;  // lookup only: never iterated
};

// Appends the simulation's current state as a frame at time `time`.
void SampleFrame(const Simulation& sim, const ViewEventRecorder& events, Time time,
                 ViewFrames* frames);

}  // namespace medea
