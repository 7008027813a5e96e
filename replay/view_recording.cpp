#include "replay/view_recording.h"

#include <type_traits>

namespace medea {

ViewState RobotViewState(const RobotTable& robots, RobotId r) {
  if (robots.active[r]) return ViewState::kActive;
  if (robots.deaf[r]) return ViewState::kDeaf;
  if (robots.needs_revival[r]) return ViewState::kDead;
  return ViewState::kListening;
}

namespace {

template <typename T>
void ThinColumn(std::vector<T>* column, std::size_t robots, const std::vector<std::size_t>& kept) {
  if (column->empty()) return;
  std::vector<T> thinned;
  thinned.reserve(kept.size() * robots);
  for (std::size_t frame : kept) {
    const auto first = column->begin() + static_cast<std::ptrdiff_t>(frame * robots);
    thinned.insert(thinned.end(), first, first + static_cast<std::ptrdiff_t>(robots));
  }
  *column = std::move(thinned);
}

}  // namespace

void ViewFrames::Thin(std::uint32_t factor) {
  if (factor <= 1 || count() <= 1) return;
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i + 1 < count(); i += factor) kept.push_back(i);
  kept.push_back(count() - 1);
  std::vector<Time> kept_times;
  for (std::size_t i : kept) kept_times.push_back(times[i]);
  times = std::move(kept_times);
  ThinColumn(&x, robots, kept);
  ThinColumn(&y, robots, kept);
  ThinColumn(&heading, robots, kept);
  ThinColumn(&state, robots, kept);
  ThinColumn(&genome, robots, kept);
  ThinColumn(&energy, robots, kept);
}

void ViewFrames::Reserve(std::size_t frames, std::uint32_t robot_count, bool with_energy) {
  const std::size_t n = frames * robot_count;
  times.reserve(frames);
  x.reserve(n);
  y.reserve(n);
  heading.reserve(n);
  state.reserve(n);
  genome.reserve(n);
  if (with_energy) energy.reserve(n);
}

void ViewEventRecorder::Record(const Event& event) {
  if (also_ != nullptr) also_->Record(event);
  if (const auto* birth = std::get_if<BirthEvent>(&event)) {
    rows_[birth->genome] = static_cast<std::int32_t>(births.size());
    births.push_back({birth->genome, birth->parent, birth->time, birth->robot, birth->depth,
                      birth->sigma, birth->cause});
    for (double w : birth->weights) weights.push_back(static_cast<float>(w));
  } else if (const auto* harvest = std::get_if<HarvestEvent>(&event)) {
    food_absences.push_back({harvest->item, harvest->time, harvest->regrow_at});
  } else if (const auto* change = std::get_if<EnvironmentChangeEvent>(&event)) {
    if (change->kind == EnvironmentChangeKind::kSunMove) {
      sun_changes.emplace_back(change->time, static_cast<std::uint32_t>(change->value));
    } else if (change->kind == EnvironmentChangeKind::kSetupSwitch && setup_switch_time < 0) {
      setup_switch_time = change->time;
    }
  }
}

std::int32_t ViewEventRecorder::RowOf(GenomeId genome) const {
  const auto it = rows_.find(genome);
  return it == rows_.end() ? -1 : it->second;
}

void SampleFrame(const Simulation& sim, const ViewEventRecorder& events, Time time,
                 ViewFrames* frames) {
  const RobotTable& robots = sim.robots();
  const bool energy = sim.world().spec().energy_enabled;
  frames->robots = robots.count;
  frames->times.push_back(time);
  for (RobotId r = 0; r < robots.count; ++r) {
    frames->x.push_back(static_cast<float>(robots.position[r].x));
    frames->y.push_back(static_cast<float>(robots.position[r].y));
    frames->heading.push_back(static_cast<float>(robots.heading[r]));
    frames->state.push_back(static_cast<std::uint8_t>(RobotViewState(robots, r)));
    frames->genome.push_back(robots.active[r] ? events.RowOf(robots.genome[r]) : -1);
    if (energy) frames->energy.push_back(static_cast<float>(robots.energy[r]));
  }
}

}  // namespace medea
