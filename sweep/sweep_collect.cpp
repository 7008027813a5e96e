#include "sweep/sweep_collect.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>

#include "replay/genealogy_summary.h"
#include "replay/genealogy_table.h"
#include "replay/indicators.h"
#include "replay/mrca.h"
#include "runs/run_directory.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_layout.h"
#include "sweep/sweep_status.h"
#include "sweep/summary_consensus.h"

namespace medea {
namespace {

constexpr std::size_t kNamedIncomplete = 5;

struct RunTables {
  std::string header;              // indicators.csv's header line
  std::vector<std::string> lines;  // its rows as written
  std::vector<std::string> outcome;  // outcome.csv's row, split
};

Result<RunTables> ReadRun(const std::filesystem::path& dir) {
  RunTables run;
  const std::string csv = (dir / kRunIndicatorsName).string();
  std::ifstream in(csv, std::ios::binary);
  if (!in) return Error{"cannot read " + csv};
  std::getline(in, run.header);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) run.lines.push_back(line);
  }
  const std::string outcome = (dir / kRunOutcomeName).string();
  std::ifstream oin(outcome, std::ios::binary);
  std::string oheader;
  std::string orow;
  if (!std::getline(oin, oheader) || !std::getline(oin, orow)) return Error{"cannot read " + outcome};
  run.outcome = SplitCsvLine(orow);
  if (oheader != kOutcomeCsvHeader || run.outcome.size() != 5) {
    return Error{outcome + ": expected " + kOutcomeCsvHeader};
  }
  return run;
}

std::string Number(double value) { return fmt::format("{}", value); }

}  // namespace

int CollectCommand(const CollectOptions& options, std::ostream& out, std::ostream& err) {
  Result<PointsTable> points = ReadPointsTable(options.dir);
  if (!points) {
    err << "medea collect: " << points.error() << "\n";
    return 2;
  }
  const std::filesystem::path root(options.dir);
  const std::string table_path = options.table_path.empty() ? (root / "table.csv").string() : options.table_path;
  const std::string summary_path =
      options.summary_path.empty() ? (root / "summary.csv").string() : options.summary_path;

  std::vector<PointsRow> rows = points->rows;
  std::stable_sort(rows.begin(), rows.end(), [](const PointsRow& a, const PointsRow& b) {
    return a.point != b.point ? a.point < b.point : a.seed < b.seed;
  });

  std::ofstream table(table_path, std::ios::binary);
  std::ofstream summary(summary_path, std::ios::binary);
  if (!table || !summary) {
    err << "medea collect: cannot write " << (!table ? table_path : summary_path) << "\n";
    return 1;
  }
  std::string prefix_header;
  for (const std::string& p : points->parameters) prefix_header += CsvField(p) + ",";
  prefix_header += "seed";

  std::string indicator_header;
  std::vector<std::string> incomplete;
  std::uint64_t collected = 0;
  for (const PointsRow& row : rows) {
    const std::filesystem::path dir = root / row.dir;
    if (!RunIsComplete(dir.string())) {
      incomplete.push_back(row.dir);
      continue;
    }
    Result<RunTables> run = ReadRun(dir);
    if (!run) {
      err << "medea collect: " << run.error() << "\n";
      return 1;
    }
    const std::vector<std::string> columns = SplitCsvLine(run->header);
    if (indicator_header.empty()) {
      indicator_header = run->header;
      table << prefix_header << "," << indicator_header << "\n";
      summary << prefix_header << ",outcome,extinction_generation,robots_with_genome_at_end";
      for (std::size_t c = 2; c < columns.size(); ++c) summary << "," << columns[c];
      if (options.mrca) summary << ",mrca_generations,mrca_theoretical_generations";
      if (options.consensus) summary << "," << kSummaryConsensusColumn;
      summary << "\n";
    } else if (run->header != indicator_header) {
      err << "medea collect: " << (dir / kRunIndicatorsName).string()
          << ": its header differs from the other runs' (runs of different medea versions?)\n";
      return 1;
    }
    std::string prefix;
    for (const std::string& v : row.values) prefix += CsvField(v) + ",";
    prefix += fmt::format("{}", row.seed);
    for (const std::string& line : run->lines) table << prefix << "," << line << "\n";

    // The summary row.
    summary << prefix << "," << run->outcome[0] << "," << run->outcome[2] << "," << run->outcome[3];
    const std::size_t first = run->lines.size() > kSummaryLastGenerations
                                  ? run->lines.size() - kSummaryLastGenerations : 0;
    std::vector<std::vector<double>> last(columns.size());
    for (std::size_t i = first; i < run->lines.size(); ++i) {
      const std::vector<std::string> fields = SplitCsvLine(run->lines[i]);
      for (std::size_t c = 2; c < columns.size() && c < fields.size(); ++c) {
        last[c].push_back(std::strtod(fields[c].c_str(), nullptr));
      }
    }
    for (std::size_t c = 2; c < columns.size(); ++c) {
      summary << "," << (last[c].empty() ? std::string() : Number(Quantile(last[c], 0.5)));
    }
    if (options.mrca) {
      Result<GenealogyLoad> load = LoadGenealogy((dir / kRunLogName).string());
      if (!load) {
        err << "medea collect: " << load.error() << "\n";
        return 1;
      }
      const GenealogySummary g = Summarise(load->table, load->lifetime);
      if (g.final_mrca.mrca >= 0) {
        summary << "," << Number(g.final_mrca.generations_back) << "," << Number(g.final_mrca.theoretical_back);
      } else {
        summary << ",,";
      }
    }
    if (options.consensus) {
      Result<std::string> consensus = SummariseFinalSwarm(dir.string());
      if (!consensus) {
        err << "medea collect: " << consensus.error() << "\n";
        return 1;
      }
      summary << "," << *consensus;
    }
    summary << "\n";
    ++collected;
  }
  table.close();
  summary.close();
  if (!table || !summary) {
    err << "medea collect: error writing " << (!table ? table_path : summary_path) << "\n";
    return 1;
  }
  if (!incomplete.empty()) {
    std::string names;
    for (std::size_t i = 0; i < incomplete.size() && i < kNamedIncomplete; ++i) names += "\n  " + incomplete[i];
    if (incomplete.size() > kNamedIncomplete) names += fmt::format("\n  ... and {} more", incomplete.size() - kNamedIncomplete);
    fmt::print(err, "medea collect: {} of {} runs are not complete and were left out (medea sweep "
                    "status {}):{}\n", incomplete.size(), rows.size(), options.dir, names);
  }
  if (collected == 0) {
    err << "medea collect: no complete run in " << options.dir << "\n";
    return 1;
  }
  fmt::print(out, "collected {} runs: {} and {}\n", collected, table_path, summary_path);
  return 0;
}

}  // namespace medea
