#include "sweep/sweep_collect.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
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

std::optional<std::int64_t> IntegerField(const std::string& text) {
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

// A run's indicators.csv must hold a row for each generation the run went through, in order:
// row k is generation k and ends at (k + 1) L, and the rows reach the run's end (outcome.csv's
// end_time, rounded up to a generation's end). A table cut short, or with a row lost, would be
// merged as a shorter run without a word.
Result<Ok> CheckRows(const RunTables& run, const std::string& csv) {
  const std::optional<std::int64_t> end_time = IntegerField(run.outcome[4]);
  if (!end_time || *end_time <= 0) return Error{csv + ": its outcome.csv has no end_time"};
  std::int64_t lifetime = 0;
  for (std::size_t k = 0; k < run.lines.size(); ++k) {
    const std::vector<std::string> fields = SplitCsvLine(run.lines[k]);
    const std::optional<std::int64_t> generation = fields.size() > 1 ? IntegerField(fields[0]) : std::nullopt;
    const std::optional<std::int64_t> row_end = fields.size() > 1 ? IntegerField(fields[1]) : std::nullopt;
    if (k == 0 && row_end) lifetime = *row_end;
    const auto index = static_cast<std::int64_t>(k);
    if (!generation || !row_end || *generation != index || lifetime <= 0 ||
        *row_end != (index + 1) * lifetime) {
      return Error{fmt::format("{}:{}: expected the row of generation {}, ending at {}", csv, k + 2,
                               k, (index + 1) * lifetime)};
    }
  }
  const std::int64_t expected = lifetime > 0 ? (*end_time + lifetime - 1) / lifetime : 1;
  if (static_cast<std::int64_t>(run.lines.size()) != expected) {
    return Error{fmt::format("{}: {} rows, but the run ended at time {} (outcome.csv), after {} "
                             "generations: the table is damaged; run it again",
                             csv, run.lines.size(), *end_time, expected)};
  }
  return Ok{};
}

// The two tables being written, and what goes before each row: the sweep's parameters and seed.
class Collector {
 public:
  Collector(const CollectOptions& options, const PointsTable& points, std::ostream& err)
      : options_(options), err_(err), root_(options.dir) {
    table_path_ = options.table_path.empty() ? (root_ / "table.csv").string() : options.table_path;
    summary_path_ =
        options.summary_path.empty() ? (root_ / "summary.csv").string() : options.summary_path;
    prefix_header_ = "run_id,point_id,";
    for (const std::string& p : points.parameters) prefix_header_ += CsvField(p) + ",";
    prefix_header_ += "seed";
  }

  // Removes the temporary tables of a collect that stopped before Publish.
  ~Collector();

  bool Open();
  // Adds one run's rows to both tables; false (after saying why on err) if the run cannot be
  // merged and collect must stop.
  bool Add(const PointsRow& row);
  bool Close();
  // Renames the closed tables into place.
  bool Publish();
  const std::string& table_path() const { return table_path_; }
  const std::string& summary_path() const { return summary_path_; }
  std::string table_temporary() const { return table_path_ + ".partial"; }
  std::string summary_temporary() const { return summary_path_ + ".partial"; }

 private:
  bool WriteHeaders(const RunTables& run, const std::filesystem::path& dir);
  void WriteSummaryRow(const std::string& prefix, const RunTables& run);
  bool WriteMrca(const std::filesystem::path& dir);
  // The final consensus class (sweep/summary_consensus.h), from a re-run of the log.
  bool WriteConsensus(const std::filesystem::path& dir);

  const CollectOptions& options_;
  std::ostream& err_;
  const std::filesystem::path root_;
  std::string table_path_;
  std::string summary_path_;
  std::string prefix_header_;
  std::string indicator_header_;  // the first run's; every run must have the same
  std::vector<std::string> columns_;
  std::ofstream table_;
  std::ofstream summary_;
  bool published_ = false;
};

Collector::~Collector() {
  if (published_) return;
  table_.close();
  summary_.close();
  std::error_code ignored;
  std::filesystem::remove(table_temporary(), ignored);
  std::filesystem::remove(summary_temporary(), ignored);
}

bool Collector::Open() {
  table_.open(table_temporary(), std::ios::binary);
  summary_.open(summary_temporary(), std::ios::binary);
  if (table_ && summary_) return true;
  err_ << "medea collect: cannot write " << (!table_ ? table_path_ : summary_path_) << "\n";
  return false;
}

bool Collector::Close() {
  table_.close();
  summary_.close();
  if (table_ && summary_) return true;
  err_ << "medea collect: error writing " << (!table_ ? table_path_ : summary_path_) << "\n";
  return false;
}

bool Collector::Publish() {
  const auto place = [this](const std::string& temporary, const std::string& path) {
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) err_ << "medea collect: cannot write " << path << ": " << error.message() << "\n";
    return !error;
  };
  published_ = place(table_temporary(), table_path_) && place(summary_temporary(), summary_path_);
  return published_;
}

// The first run's header starts both tables; a later run with another header cannot be merged.
bool Collector::WriteHeaders(const RunTables& run, const std::filesystem::path& dir) {
  if (!indicator_header_.empty()) {
    if (run.header == indicator_header_) return true;
    err_ << "medea collect: " << (dir / kRunIndicatorsName).string()
         << ": its header differs from the other runs' (runs of different medea versions?)\n";
    return false;
  }
  indicator_header_ = run.header;
  columns_ = SplitCsvLine(run.header);
  table_ << prefix_header_ << "," << indicator_header_ << "\n";
  summary_ << prefix_header_ << ",outcome,extinction_generation,robots_with_genome_at_end";
  for (std::size_t c = 2; c < columns_.size(); ++c) summary_ << "," << columns_[c];
  if (options_.mrca) summary_ << ",mrca_generations,mrca_theoretical_generations";
  if (options_.consensus) summary_ << "," << kSummaryConsensusColumn;
  summary_ << "\n";
  return true;
}

// The outcome, then the median of each indicator over the run's last generations.
void Collector::WriteSummaryRow(const std::string& prefix, const RunTables& run) {
  summary_ << prefix << "," << run.outcome[0] << "," << run.outcome[2] << "," << run.outcome[3];
  const std::size_t first = run.lines.size() > kSummaryLastGenerations
                                ? run.lines.size() - kSummaryLastGenerations : 0;
  std::vector<std::vector<double>> last(columns_.size());
  for (std::size_t i = first; i < run.lines.size(); ++i) {
    const std::vector<std::string> fields = SplitCsvLine(run.lines[i]);
    for (std::size_t c = 2; c < columns_.size() && c < fields.size(); ++c) {
      if (!fields[c].empty()) last[c].push_back(std::strtod(fields[c].c_str(), nullptr));
    }
  }
  for (std::size_t c = 2; c < columns_.size(); ++c) {
    summary_ << "," << (last[c].empty() ? std::string() : Number(Quantile(last[c], 0.5)));
  }
}

bool Collector::WriteConsensus(const std::filesystem::path& dir) {
  Result<std::string> consensus = SummariseFinalSwarm(dir.string());
  if (!consensus) {
    err_ << "medea collect: " << consensus.error() << "\n";
    return false;
  }
  summary_ << "," << *consensus;
  return true;
}

bool Collector::WriteMrca(const std::filesystem::path& dir) {
  Result<GenealogyLoad> load = LoadGenealogy((dir / kRunLogName).string());
  if (!load) {
    err_ << "medea collect: " << load.error() << "\n";
    return false;
  }
  const GenealogySummary g = Summarise(load->table, load->lifetime);
  if (g.final_mrca.mrca >= 0) {
    summary_ << "," << Number(g.final_mrca.generations_back) << ","
             << Number(g.final_mrca.theoretical_back);
  } else {
    summary_ << ",,";
  }
  return true;
}

bool Collector::Add(const PointsRow& row) {
  const std::filesystem::path dir = root_ / row.dir;
  Result<RunTables> run = ReadRun(dir);
  if (!run) {
    err_ << "medea collect: " << run.error() << "\n";
    return false;
  }
  if (Result<Ok> rows = CheckRows(*run, (dir / kRunIndicatorsName).string()); !rows) {
    err_ << "medea collect: " << rows.error() << "\n";
    return false;
  }
  if (!WriteHeaders(*run, dir)) return false;
  std::string prefix = fmt::format("{},{},", row.run, row.point);
  for (const std::string& v : row.values) prefix += CsvField(v) + ",";
  prefix += fmt::format("{}", row.seed);
  for (const std::string& line : run->lines) table_ << prefix << "," << line << "\n";
  WriteSummaryRow(prefix, *run);
  if (options_.mrca && !WriteMrca(dir)) return false;
  if (options_.consensus && !WriteConsensus(dir)) return false;
  summary_ << "\n";
  return true;
}

void ReportIncomplete(const std::vector<std::string>& incomplete, std::size_t runs,
                      const std::string& dir, std::ostream& err) {
  if (incomplete.empty()) return;
  std::string names;
  for (std::size_t i = 0; i < incomplete.size() && i < kNamedIncomplete; ++i) names += "\n  " + incomplete[i];
  if (incomplete.size() > kNamedIncomplete) names += fmt::format("\n  ... and {} more", incomplete.size() - kNamedIncomplete);
  fmt::print(err, "medea collect: {} of {} runs are not complete and were left out (medea sweep "
                  "status {}):{}\n", incomplete.size(), runs, dir, names);
}

}  // namespace

int CollectCommand(const CollectOptions& options, std::ostream& out, std::ostream& err) {
  Result<PointsTable> points = ReadPointsTable(options.dir);
  if (!points) {
    err << "medea collect: " << points.error() << "\n";
    return 2;
  }
  std::vector<PointsRow> rows = points->rows;
  std::stable_sort(rows.begin(), rows.end(), [](const PointsRow& a, const PointsRow& b) {
    return a.point != b.point ? a.point < b.point : a.seed < b.seed;
  });
  Collector collector(options, *points, err);
  if (!collector.Open()) return 1;
  std::vector<std::string> incomplete;
  std::uint64_t collected = 0;
  for (const PointsRow& row : rows) {
    if (!SweepRunIncomplete((std::filesystem::path(options.dir) / row.dir).string(), row.seed).empty()) {
      incomplete.push_back(row.dir);
      continue;
    }
    if (!collector.Add(row)) return 1;
    ++collected;
  }
  if (!collector.Close()) return 1;
  ReportIncomplete(incomplete, rows.size(), options.dir, err);
  if (collected == 0) {
    err << "medea collect: no complete run in " << options.dir << "\n";
    return 1;
  }
  if (options.before_publish) {
    const int code =
        options.before_publish(collector.table_temporary(), collector.summary_temporary());
    if (code != 0) return code;
  }
  if (!collector.Publish()) return 1;
  fmt::print(out, "collected {} runs: {} and {}\n", collected, collector.table_path(),
             collector.summary_path());
  return 0;
}

}  // namespace medea
