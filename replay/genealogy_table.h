// The lineage table of a run (docs/genealogy.md): one row per genome, in columns.
//
// Rows are in birth order, which is id order (the engine assigns ids in event order), so a
// genome's row is found from its id in O(1) when the ids are dense (every log the engine writes:
// 0, 1, 2, ... or first_genome_id, first + 1, ... in a battle); a map is kept otherwise. Ids are
// signed integers with -1 for none, as in tskit.
//
// The table is built in one streaming pass over a log's events (GenealogyTableBuilder is an
// EventSink) and keeps no weights: memory is a few words per genome.
//
// A genome is alive from its birth until its robot's next generation end (a SelectionEvent or
// InactiveEvent naming it as ended_genome) or its DeathEvent. end_time is -1 for the genomes
// still alive when the log ends: the final population.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/result.h"
#include "common/time.h"
#include "events/event.h"
#include "events/event_sink.h"
#include "events/log_format.h"
#include "events/log_reader.h"
#include "scenario/scenario_spec.h"

namespace medea {

using GenomeRow = std::int64_t;  // a row of a GenealogyTable; -1 for none
inline constexpr std::int64_t kNoId = -1;

struct GenealogyTable {
  // Columns, one entry per genome, in birth order.
  std::vector<std::int64_t> id;
  std::vector<std::int64_t> parent;      // the recorded parent id; -1 for none
  std::vector<GenomeRow> parent_row;     // the parent's row; -1 if none or not in this table
  std::vector<Time> birth_time;
  std::vector<std::int32_t> robot;
  std::vector<std::int32_t> depth;       // as logged: parent's depth + 1, 0 for a root
  std::vector<Time> end_time;            // -1: alive when the log ends
  std::vector<std::int32_t> children;    // births whose parent is this genome
  std::vector<double> sigma;
  std::vector<BirthCause> cause;

  // The time of the log's last event: "the end" for the final population.
  Time last_time = 0;

  std::size_t size() const { return id.size(); }
  bool alive_at_end(GenomeRow r) const { return end_time[r] < 0; }
  // Alive at time t: born at or before t, not ended at or before t.
  bool alive_at(GenomeRow r, Time t) const {
    return birth_time[r] <= t && (end_time[r] < 0 || end_time[r] > t);
  }
  // The row of genome `genome_id`, or -1 if the table has no such genome.
  GenomeRow RowOf(std::int64_t genome_id) const;
  // Rows with no parent in the table (roots of the forest).
  std::vector<GenomeRow> Roots() const;
  // Rows alive when the log ends, in id order.
  std::vector<GenomeRow> FinalPopulation() const;

  // Lookup state, maintained by Append.
  std::int64_t first_id = 0;
  bool dense = true;  // id[r] == first_id + r for every row
  std::unordered_map<std::int64_t, GenomeRow> sparse_rows;  // filled only when !dense; lookup only

  // Appends a row (the builder's primitive; tests use it for hand-made tables). Returns its row.
  GenomeRow Append(std::int64_t genome_id, std::int64_t parent_id, Time birth, std::int32_t robot,
                   std::int32_t depth, double sigma, BirthCause cause);
};

// Builds a GenealogyTable from events in log order. Bad input (a genome born twice, ids out of
// order, a depth that is not the parent's + 1) is remembered and reported by Finish.
class GenealogyTableBuilder final : public EventSink {
 public:
  void Record(const Event& event) override;
  // REQUIRES: called once, after the last event.
  Result<GenealogyTable> Finish();

 private:
  void End(GenomeId genome, Time time);
  void Fail(std::string message);
  // (1+1) runs: a challenger ends at its evaluation unless a champion event follows; a champion
  // ends when a challenger replaces it or the robot restarts.
  void RecordOnePlusOne(const Event& event);
  void EndLoser(RobotId robot);

  GenealogyTable table_;
  std::string error_;
  bool one_plus_one_ = false;          // an evaluation event was seen
  std::vector<GenomeId> champion_;     // per robot: its champion (a root, or a winner)
  std::vector<GenomeId> loser_;        // per robot: a challenger evaluated, not (yet) a winner
  std::vector<Time> loser_time_;
};

// A log opened for a genealogy pass, with its header's scenario parsed: analyses need its
// lifetime (and the battle, all of it) before the pass starts.
struct GenealogyLog {
  std::string path;
  std::unique_ptr<LogReader> reader;
  ScenarioSpec spec;  // parsed from reader->header().scenario_text
  Time lifetime = 0;  // spec.lifetime steps, in time units
};
Result<GenealogyLog> OpenGenealogyLog(const std::string& path);

// "PATH is a branch of another log (parent 0x..., from generation G, step S)": how the commands
// that need a run from its start (a branch's genomes were born in its parent) name such a log.
std::string DescribeBranchLog(const std::string& path, const LogHeader& header);

// The table of an opened log, in one pass. `also` (may be null) sees every event too, so that
// other analyses share the pass. A truncated log gives the table of its readable prefix
// (`truncated` is set); a corrupt one is an error.
struct GenealogyLoad {
  GenealogyTable table;
  LogHeader header;
  ScenarioSpec spec;
  Time lifetime = 0;
  bool truncated = false;
};
Result<GenealogyLoad> ReadGenealogy(GenealogyLog* log, EventSink* also = nullptr);
// OpenGenealogyLog then ReadGenealogy.
Result<GenealogyLoad> LoadGenealogy(const std::string& path, EventSink* also = nullptr);

}  // namespace medea
