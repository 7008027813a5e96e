// `medea collect DIR`: the runs of a sweep merged into two tidy tables (docs/sweeps.md).
//
//   table.csv    one row per run and generation: run_id and point_id (the run's and its point's
//                numbers in points.csv), the sweep's parameters, seed, then every column of the
//                run's indicators.csv, as the run wrote it;
//   summary.csv  one row per run: run_id, point_id, parameters, seed, outcome (survived or extinct),
//                extinction_generation, robots_with_genome_at_end, the median over the last 10
//                generations of each indicator (under the indicator's own name), and the
//                generations back to the MRCA of the final population (mrca_generations, and
//                mrca_theoretical_generations = time back / lifetime), from run.mlog, and
//                the consensus class at the end of the run (consensus, sweep/summary_consensus.h).
//
// Rows are in (point, seed) order whatever order the runs finished in, so the tables of a sweep
// run locally, resumed, or on a cluster are byte-identical. Runs that are not complete
// (SweepRunIncomplete: a process that did not exit 0, a log without its trailer or of another
// seed or scenario) are left out and named on stderr. A complete run whose indicators.csv lacks
// a generation's row (against its outcome.csv's end time) stops collect with exit 1.
//
// Both tables are written under temporary names (PATH.partial) and renamed into place only when
// every run is merged: a collect that fails leaves the tables an earlier one wrote, or none.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

namespace medea {

inline constexpr int kSummaryLastGenerations = 10;

struct CollectOptions {
  std::string dir;           // the sweep's output directory
  std::string table_path;    // default DIR/table.csv
  std::string summary_path;  // default DIR/summary.csv
  bool mrca = true;          // read each run.mlog for the MRCA columns
  bool consensus = true;     // re-run each run.mlog for the consensus column
  // Given the two tables complete under their temporary names, before they are renamed into
  // place (collect --sqlite reads them here): a non-zero exit code stops collect, which then
  // leaves the tables it found, so that what it writes is all new or all old.
  std::function<int(const std::string& table, const std::string& summary)> before_publish;
};

// Returns 0 on success (even with incomplete runs left out), 1 if a file cannot be read or
// written, a run's table is damaged, or no run is complete, 2 if DIR is not a sweep directory.
int CollectCommand(const CollectOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
