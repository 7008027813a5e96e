#include "replay/indicators.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace medea {
namespace {

// A missing value (NaN) is an empty field, as pandas and R read it.
std::string Field(double value) { return std::isnan(value) ? std::string() : fmt::format("{}", value); }

}  // namespace

double Quantile(std::vector<double>& values, double q) {
  if (values.empty()) return kMissing;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto lower = static_cast<std::size_t>(std::floor(position));
  const std::size_t upper = std::min(lower + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(lower);
  return values[lower] + fraction * (values[upper] - values[lower]);
}

IndicatorTracker::IndicatorTracker(Time generation_time, std::uint64_t coverage_cells,
                                   RowCallback on_row)
    : generation_time_(generation_time),
      coverage_cells_(static_cast<double>(coverage_cells)),
      on_row_(std::move(on_row)) {}

IndicatorTracker::Accumulator& IndicatorTracker::At(std::int64_t generation) {
  // An event for a generation already emitted cannot happen in time order; clamp defensively.
  if (generation < next_row_) generation = next_row_;
  const auto index = static_cast<std::size_t>(generation - next_row_);
  if (open_.size() <= index) open_.resize(index + 1);
  return open_[index];
}

GenerationRow IndicatorTracker::MakeRow(std::int64_t generation, Accumulator& acc) const {
  GenerationRow row;
  row.generation = static_cast<std::uint32_t>(generation);
  row.end_time = (generation + 1) * generation_time_;
  row.active_robots = acc.active;
  row.mean_list_size = acc.active == 0 ? kMissing : static_cast<double>(acc.list_sum) / acc.active;
  row.births = static_cast<std::uint32_t>(acc.sigmas.size());
  double sigma_sum = 0.0;
  for (double s : acc.sigmas) sigma_sum += s;
  row.mean_sigma = acc.sigmas.empty() ? kMissing : sigma_sum / static_cast<double>(acc.sigmas.size());
  row.sigma_q1 = Quantile(acc.sigmas, 0.25);
  row.sigma_median = Quantile(acc.sigmas, 0.5);
  row.sigma_q3 = Quantile(acc.sigmas, 0.75);
  row.restarts = acc.restarts;
  row.inactive = acc.inactive;
  row.deaths = acc.deaths;
  row.revivals = acc.revivals;
  row.receptions = acc.receptions;
  row.harvests = acc.costs.size();
  row.energy_harvested = acc.harvested;
  row.energy_consumed = acc.consumed;
  row.energy_balance = acc.harvested - acc.consumed;
  double cost_sum = 0.0;
  for (double c : acc.costs) cost_sum += c;
  row.altruism_cost_mean =
      acc.costs.empty() ? kMissing : cost_sum / static_cast<double>(acc.costs.size());
  row.altruism_cost_median = Quantile(acc.costs, 0.5);
  row.area_covered =
      acc.covered_lifetimes == 0 ? kMissing : acc.covered_sum / acc.covered_lifetimes;
  row.energy_from_harvests = acc.harvest_gains;
  row.energy_from_revivals = acc.revival_gains;
  row.champion_fitness_mean = kMissing;
  row.champion_fitness_best = kMissing;
  row.challenger_fitness_mean =
      acc.challengers == 0 ? kMissing : acc.challenger_sum / acc.challengers;
  row.distinct_champions = acc.evaluations == 0 ? kMissing : static_cast<double>(champions_so_far_);
  double sum = 0.0;
  std::uint32_t robots = 0;
  for (double f : acc.champion_fitness) {
    if (std::isnan(f)) continue;
    sum += f;
    row.champion_fitness_best = robots == 0 ? f : std::max(row.champion_fitness_best, f);
    ++robots;
  }
  if (robots > 0) row.champion_fitness_mean = sum / robots;
  return row;
}

void IndicatorTracker::FlushThrough(std::int64_t generation) {
  while (next_row_ <= generation) {
    Accumulator acc;
    if (!open_.empty()) {
      acc = std::move(open_.front());
      open_.erase(open_.begin());
    }
    champions_so_far_ += acc.new_champions;
    const GenerationRow row = MakeRow(next_row_, acc);
    ++next_row_;
    if (on_row_) on_row_(row);
  }
}

void IndicatorTracker::Record(const Event& event) {
  const Time t = EventTime(event);
  // Every row whose window closed before t is complete.
  if (t > 0) FlushThrough(EndWindow(t) - 1);
  std::visit(
      [&](const auto& e) {
        using E = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<E, SelectionEvent>) {
          if (e.ended_genome != kNoGenome) {
            Accumulator& acc = At(EndWindow(t));
            ++acc.active;
            acc.list_sum += e.candidates;
          }
        } else if constexpr (std::is_same_v<E, InactiveEvent>) {
          Accumulator& acc = At(EndWindow(t));
          ++acc.inactive;
          if (e.ended_genome != kNoGenome) ++acc.active;
        } else if constexpr (std::is_same_v<E, LifetimeEvent>) {
          Accumulator& acc = At(EndWindow(t));
          ++acc.lifetimes;
          acc.harvested += e.energy_harvested;
          acc.consumed += e.energy_consumed;
          if (e.genome != kNoGenome) {
            ++acc.covered_lifetimes;
            acc.covered_sum += e.cells_visited / coverage_cells_;
          }
        } else if constexpr (std::is_same_v<E, BirthEvent>) {
          Accumulator& acc = At(StartWindow(t));
          acc.sigmas.push_back(e.sigma);
          // A root genome is a robot's first champion in a (1+1) run (counted only there).
          if (e.parent == kNoGenome) ++acc.new_champions;
        } else if constexpr (std::is_same_v<E, RestartEvent>) {
          ++At(StartWindow(t)).restarts;
          if (e.robot < champion_fitness_.size()) champion_fitness_[e.robot] = 0.0;
        } else if constexpr (std::is_same_v<E, EvaluationEvent>) {
          RecordEvaluation(e);
        } else if constexpr (std::is_same_v<E, ChampionEvent>) {
          RecordChampion(e);
        } else if constexpr (std::is_same_v<E, ReceptionEvent>) {
          ++At(StartWindow(t)).receptions;
        } else if constexpr (std::is_same_v<E, HarvestEvent>) {
          Accumulator& acc = At(StartWindow(t));
          acc.costs.push_back(e.altruism_cost);
          acc.harvest_gains += e.gained;
        } else if constexpr (std::is_same_v<E, DeathEvent>) {
          ++At(StartWindow(t)).deaths;
        } else if constexpr (std::is_same_v<E, RevivalEvent>) {
          Accumulator& acc = At(StartWindow(t));
          ++acc.revivals;
          acc.revival_gains += e.energy;  // a robot that died holds nothing of its own
        } else if constexpr (std::is_same_v<E, CheckpointEvent>) {
          if (t % generation_time_ == 0) FlushThrough(t / generation_time_ - 1);
        }
      },
      event);
}

void IndicatorTracker::RecordEvaluation(const EvaluationEvent& e) {
  Accumulator& acc = At(EndWindow(e.time));
  ++acc.evaluations;
  ++acc.active;  // a (1+1) robot is always active, and has no selection or inactivity events
  if (champion_fitness_.size() <= e.robot) champion_fitness_.resize(e.robot + std::size_t{1}, 0.0);
  if (acc.champion_fitness.size() <= e.robot) {
    acc.champion_fitness.resize(e.robot + std::size_t{1}, kMissing);
  }
  if (e.role == EvaluationRole::kChampion) {
    champion_fitness_[e.robot] = e.fitness;  // a re-evaluation overwrites
  } else {
    ++acc.challengers;
    acc.challenger_sum += e.fitness;
  }
  acc.champion_fitness[e.robot] = champion_fitness_[e.robot];
}

// Follows the challenger's EvaluationEvent at the same time.
void IndicatorTracker::RecordChampion(const ChampionEvent& e) {
  Accumulator& acc = At(EndWindow(e.time));
  ++acc.new_champions;
  if (champion_fitness_.size() <= e.robot) champion_fitness_.resize(e.robot + std::size_t{1}, 0.0);
  if (acc.champion_fitness.size() <= e.robot) {
    acc.champion_fitness.resize(e.robot + std::size_t{1}, kMissing);
  }
  champion_fitness_[e.robot] = e.fitness;
  acc.champion_fitness[e.robot] = e.fitness;
}

void IndicatorTracker::Finish() {
  // The last window with a lifetime end is the last complete generation; births at the very
  // end belong to a generation that never ran and make no row.
  std::int64_t last = next_row_ - 1;
  for (std::size_t i = 0; i < open_.size(); ++i) {
    if (open_[i].lifetimes > 0) last = next_row_ + static_cast<std::int64_t>(i);
  }
  FlushThrough(last);
  open_.clear();
}

std::string IndicatorCsvHeader() {
  return "generation,end_time,active_robots,mean_list_size,mean_sigma,sigma_q1,sigma_median,"
         "sigma_q3,births,restarts,inactive,deaths,revivals,receptions,harvests,energy_harvested,"
         "energy_consumed,energy_balance,altruism_cost_mean,altruism_cost_median,area_covered,"
         "energy_from_harvests,energy_from_revivals,champion_fitness_mean,champion_fitness_best,"
         "challenger_fitness_mean,distinct_champions";
}

std::string IndicatorCsvRow(const GenerationRow& row) {
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                     row.generation, row.end_time, row.active_robots, Field(row.mean_list_size),
                     Field(row.mean_sigma), Field(row.sigma_q1), Field(row.sigma_median),
                     Field(row.sigma_q3), row.births, row.restarts, row.inactive, row.deaths,
                     row.revivals, row.receptions, row.harvests, row.energy_harvested,
                     row.energy_consumed, row.energy_balance, Field(row.altruism_cost_mean),
                     Field(row.altruism_cost_median), Field(row.area_covered),
                     row.energy_from_harvests, row.energy_from_revivals,
                     Field(row.champion_fitness_mean), Field(row.champion_fitness_best),
                     Field(row.challenger_fitness_mean), Field(row.distinct_champions));
}

}  // namespace medea
