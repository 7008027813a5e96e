// Indicators per generation (README.md, "indicators.csv"), computed from the event stream alone, so
// that the same code serves a live run (as an EventSink) and a log read back later.
//
// Generation k of a run with lifetime L (in time units, G = L * kStep) collects:
//  - lifetime ends (lifetime, selection, inactive) at times in (kG, (k+1)G]: the lifetimes that
//    ended then, which in asynchronous mode may have started in the previous window;
//  - births, receptions, harvests, deaths and revivals at times in [kG, (k+1)G), and the energy
//    those harvests and revivals gave (the energy budget of the window, by the time it came in).
// In a (1+1) run a generation is a window of evaluations (one per robot): evaluation and champion
// events at times in (kG, (k+1)G] give its champion and challenger fitness; restarts count where
// they start, as births do. The (1+1) columns are missing in a mEDEA run (no evaluation).
// A row is complete at the checkpoint at (k+1)G or at the first event after it.
//
// A mean or quantile over nothing (no active robot, no birth, no harvest) is missing: NaN here,
// an empty field in indicators.csv, NULL in `medea export`'s database; never 0, which would
// drag every average of a run that died out down with it.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "events/event_sink.h"

namespace medea {

inline constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

struct GenerationRow {
  std::uint32_t generation = 0;
  Time end_time = 0;
  std::uint32_t active_robots = 0;    // lifetimes that ended carrying a genome (at a generation end)
  double mean_list_size = 0.0;        // imported genomes per active robot (missing: none)
  double mean_sigma = 0.0;            // over the genomes born in this window (missing: none)
  double sigma_q1 = 0.0;              // quartiles of the same (linear interpolation)
  double sigma_median = 0.0;
  double sigma_q3 = 0.0;
  std::uint32_t births = 0;
  std::uint32_t restarts = 0;
  std::uint32_t inactive = 0;         // lifetimes that ended with an empty list
  std::uint32_t deaths = 0;
  std::uint32_t revivals = 0;
  std::uint64_t receptions = 0;
  std::uint64_t harvests = 0;
  double energy_harvested = 0.0;      // gained from food by the lifetimes that ended
  double energy_consumed = 0.0;
  double energy_balance = 0.0;        // harvested - consumed
  double altruism_cost_mean = 0.0;    // over this window's harvests (missing if none)
  double altruism_cost_median = 0.0;
  double area_covered = 0.0;          // mean over active lifetimes of visited cells / all cells
                                      // (missing without active lifetimes)
  double energy_from_harvests = 0.0;  // gained by this window's harvests
  double energy_from_revivals = 0.0;  // given by this window's revivals (their revival level)
  // (1+1) only (missing without evaluations in the window):
  double champion_fitness_mean = 0.0;  // over robots: its champion's fitness after its evaluation
  double champion_fitness_best = 0.0;  // the largest of the same
  double challenger_fitness_mean = 0.0;  // over the window's challenger evaluations
  double distinct_champions = 0.0;  // genomes that were champion so far: initial, winners, restarts
};

class IndicatorTracker final : public EventSink {
 public:
  using RowCallback = std::function<void(const GenerationRow&)>;

  // REQUIRES: generation_time > 0, coverage_cells > 0 (CoverageCellCount of the arena).
  IndicatorTracker(Time generation_time, std::uint64_t coverage_cells, RowCallback on_row);

  void Record(const Event& event) override;
  // Emits the rows still open (call once after the last event).
  void Finish();

 private:
  struct Accumulator {
    std::uint32_t active = 0;
    std::uint64_t list_sum = 0;
    std::vector<double> sigmas;
    std::uint32_t restarts = 0;
    std::uint32_t inactive = 0;
    std::uint32_t deaths = 0;
    std::uint32_t revivals = 0;
    std::uint64_t receptions = 0;
    std::uint32_t lifetimes = 0;
    double harvested = 0.0;
    double consumed = 0.0;
    std::vector<double> costs;
    double harvest_gains = 0.0;
    double revival_gains = 0.0;
    std::uint32_t covered_lifetimes = 0;
    double covered_sum = 0.0;
    std::uint32_t evaluations = 0;
    std::vector<double> champion_fitness;  // per robot, NaN: no evaluation in the window
    std::uint32_t challengers = 0;
    double challenger_sum = 0.0;
    std::uint32_t new_champions = 0;  // initial and restart births (first champions), winners
  };
  void RecordEvaluation(const EvaluationEvent& e);
  void RecordChampion(const ChampionEvent& e);

  Accumulator& At(std::int64_t generation);
  void FlushThrough(std::int64_t generation);  // emits rows up to and including `generation`
  GenerationRow MakeRow(std::int64_t generation, Accumulator& acc) const;
  std::int64_t EndWindow(Time t) const { return t <= 0 ? 0 : (t - 1) / generation_time_; }
  std::int64_t StartWindow(Time t) const { return t / generation_time_; }

  Time generation_time_;
  double coverage_cells_;
  RowCallback on_row_;
  std::int64_t next_row_ = 0;          // first generation not emitted yet
  std::vector<double> champion_fitness_;  // (1+1): each robot's champion's fitness now
  std::uint64_t champions_so_far_ = 0;    // (1+1): new_champions of the rows emitted
  std::vector<Accumulator> open_;      // open_[i] is generation next_row_ + i
};

std::string IndicatorCsvHeader();
std::string IndicatorCsvRow(const GenerationRow& row);

// Quantile q in [0, 1] of values by linear interpolation between order statistics (R type 7,
// numpy's default); missing (NaN) for an empty set. Sorts `values`.
double Quantile(std::vector<double>& values, double q);

}  // namespace medea
