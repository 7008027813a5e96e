// The post-mortem battle experiment (docs/genealogy.md): which of a run's genomes were really
// better? From a finished log, take one random genome from each of several source generations,
// fill the scenario's robots with copies of them (robot i gets source i mod S, so copies differ
// by at most one when S does not divide the robot count), turn mutation off and run the log's own
// scenario for `length` generations. A source's survival score is the number of robots carrying
// a descendant of it at the end (the final population's parent links traced back to the injected
// copies; a restart's fresh genome descends from nobody).
//
// Reproducible: battle b draws its genomes and then its engine seed from the stream
// (seed, RandomPurpose::kBattle, b), so each battle is a pure function of (log, seed, b), and
// RunBattles gives identical results on any number of threads (each battle is independent and
// its result lands in its own slot).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/result.h"
#include "engine/simulation.h"
#include "replay/genealogy_table.h"
#include "scenario/scenario_spec.h"

namespace medea {

struct BattleOptions {
  std::vector<std::uint32_t> generations;  // source generations; empty: 10 evenly spaced
  std::uint32_t battles = 10;
  std::uint64_t seed = 1;
  unsigned jobs = 1;
  std::uint32_t length = 100;  // generations each battle runs
};

inline constexpr std::uint32_t kDefaultBattleSources = 10;

struct BattleSource {
  std::uint32_t generation = 0;
  std::vector<GenomeRow> candidates;  // genomes born in [g L, (g + 1) L)
  std::uint32_t copies = 0;
};

// Everything the battles need, read from the log once (two passes: the table, then the weights of
// the picked genomes only).
struct BattlePlan {
  ScenarioSpec spec;  // the log's scenario, run.generations = length
  GenealogyTable table;
  std::vector<BattleSource> sources;
  std::vector<std::vector<GenomeRow>> picks;   // [battle][source]: the genome's row
  std::vector<std::uint64_t> engine_seeds;     // [battle]
  std::vector<InjectedGenome> genomes;         // [row] for picked rows (weights empty otherwise)
  GenomeId first_genome_id = 0;                // beyond every id of the log
};

struct BattleOutcome {
  std::vector<std::uint32_t> scores;  // [source]
  std::uint32_t carriers = 0;         // robots carrying a genome at the end
};

struct BattleSummaryRow {
  std::size_t source = 0;
  std::uint32_t generation = 0;
  std::uint32_t copies = 0;
  std::size_t battles = 0;
  double mean = 0, sd = 0;  // sd: sample standard deviation (0 for one battle)
  std::uint32_t min = 0, max = 0;
};

struct BattleReport {
  std::vector<BattleOutcome> battles;
  std::vector<BattleSummaryRow> summary;  // [source]
  double seconds = 0;
};

// Reads the log, checks the options (generations within the run and with births, at least as
// many robots as sources) and draws every battle's genomes and seed.
Result<BattlePlan> PlanBattles(const std::string& log_path, const BattleOptions& options);

// One battle: the engine run and its scores. `world` is the plan's compiled scenario.
Result<BattleOutcome> RunBattle(const BattlePlan& plan, const World& world, std::size_t battle);

// Every battle of the plan on `jobs` threads. `on_done` (may be empty) is called after each
// battle with the number finished so far, from one thread at a time.
Result<BattleReport> RunBattles(const BattlePlan& plan, unsigned jobs,
                                const std::function<void(std::size_t)>& on_done = {});

std::vector<BattleSummaryRow> SummariseBattles(const BattlePlan& plan,
                                               const std::vector<BattleOutcome>& battles);

// CSV: source,generation,copies,battles,mean,sd,min,max.
std::string BattleSummaryCsv(const std::vector<BattleSummaryRow>& rows);
// CSV, one row per battle and source: battle,seed,source,generation,genome,score.
std::string BattleDetailCsv(const BattlePlan& plan, const std::vector<BattleOutcome>& battles);

}  // namespace medea
