#include "replay/track.h"

#include <fmt/format.h>

#include <algorithm>

#include "engine/simulation.h"
#include "engine/world.h"
#include "events/event_sink.h"
#include "replay/weight_names.h"

namespace medea {
namespace {

// Indices of the requested weights in the genome, or an error listing the valid names.
Result<std::vector<std::size_t>> ResolveWeights(const std::vector<std::string>& requested,
                                                const World& world) {
  const std::vector<std::string> names = WeightNames(world.spec().inputs, world.controller());
  std::vector<std::size_t> indices;
  for (const std::string& name : requested) {
    const auto found = std::find(names.begin(), names.end(), name);
    if (found == names.end()) {
      std::string valid;
      for (const std::string& n : names) valid += (valid.empty() ? "" : ", ") + n;
      return Error{fmt::format("--weights {}: no such weight; this controller's weights are {}",
                               name, valid)};
    }
    indices.push_back(static_cast<std::size_t>(found - names.begin()));
  }
  return indices;
}

// Births and restarts as the re-run matches them, each in its robot's own generation; those at
// the run's end time begin no generation of the run and are left out.
class TrackEvents final : public EventSink {
 public:
  TrackEvents(const TrackRequest& request, TrackReport* report)
      : request_(request), report_(report) {}

  // The genome positions of the requested weights, and the run's end time.
  void Prepare(std::vector<std::size_t> indices, Time end) {
    indices_ = std::move(indices);
    end_ = end;
  }

  void Record(const Event& event) override {
    if (const auto* lifetime = std::get_if<LifetimeEvent>(&event)) {
      ++GenerationsEnded(lifetime->robot);
    } else if (const auto* birth = std::get_if<BirthEvent>(&event)) {
      if (request_.weights.empty() || birth->time >= end_) return;
      WeightRow row{birth->robot, GenerationsEnded(birth->robot), birth->genome, {}};
      for (std::size_t i : indices_) row.values.push_back(birth->weights.at(i));
      report_->weights.push_back(std::move(row));
    } else if (const auto* restart = std::get_if<RestartEvent>(&event)) {
      if (!request_.restarts || restart->time >= end_) return;
      report_->restarts.push_back(
          {restart->robot, restart->time, GenerationsEnded(restart->robot)});
    }
  }

 private:
  std::uint32_t& GenerationsEnded(RobotId robot) {
    if (robot >= generations_ended_.size()) generations_ended_.resize(robot + 1, 0);
    return generations_ended_[robot];
  }

  const TrackRequest& request_;
  TrackReport* report_;
  std::vector<std::size_t> indices_;
  Time end_ = 0;
  std::vector<std::uint32_t> generations_ended_;  // by robot
};

// The moments to sample: just after each step that has a row (replay/track.h).
std::vector<Time> Moments(const TrackRequest& request, std::uint64_t steps) {
  std::vector<Time> moments;
  if (!request.active && !request.sun_distance) return moments;
  for (std::uint64_t s = 0; s < steps; ++s) {
    if (request.active || s % request.every == 0) {
      moments.push_back(StepsToTime(static_cast<std::int64_t>(s) + 1));
    }
  }
  return moments;
}

void Sample(const TrackRequest& request, Time t, const Simulation& sim, TrackReport* report) {
  if (sim.Done() && t > sim.now()) return;  // stopped at extinction: the step never ran
  const std::uint64_t step = static_cast<std::uint64_t>(t / kStep) - 1;
  const RobotTable& robots = sim.robots();
  if (request.active) {
    std::uint32_t active = 0;
    for (RobotId r = 0; r < robots.count; ++r) active += robots.active[r] ? 1 : 0;
    const auto generation = static_cast<std::uint32_t>(step / sim.world().spec().lifetime);
    report->active.push_back({step, generation, active});
  }
  if (request.sun_distance && step % request.every == 0) {
    const Vec2 sun = sim.world().spec().sun_positions[sim.sun_index()];
    for (RobotId r = 0; r < robots.count; ++r) {
      report->sun_distance.push_back(
          {r, step, Length(robots.position[r] - sun), robots.active[r] != 0});
    }
  }
}

}  // namespace

Result<TrackReport> RunTrack(const std::string& log_path, const TrackRequest& request) {
  if (request.every == 0) return Error{"--every: expected at least 1 step"};
  TrackReport report;
  report.weight_names = request.weights;
  TrackEvents events(request, &report);
  const MomentChooser choose = [&](const World& world,
                                  const LogHeader&) -> Result<std::vector<Time>> {
    const ScenarioSpec& spec = world.spec();
    report.seconds_per_step = spec.seconds_per_step;
    if (request.sun_distance && spec.sun_positions.empty()) {
      return Error{"--sun-distance: the scenario has no sun"};
    }
    Result<std::vector<std::size_t>> indices = ResolveWeights(request.weights, world);
    if (!indices) return Error{indices.error()};
    events.Prepare(std::move(indices.value()), world.end_time());
    return Moments(request, static_cast<std::uint64_t>(world.end_time() / kStep));
  };
  const SampleCallback sample = [&](Time t, const Simulation& sim) {
    Sample(request, t, sim, &report);
  };
  Result<SamplerOutcome> outcome = RerunAndSample(log_path, choose, sample, &events);
  if (!outcome) return Error{outcome.error()};
  report.rerun = std::move(outcome.value());
  return report;
}

}  // namespace medea
