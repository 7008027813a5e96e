#include "cli/genealogy_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <ostream>
#include <sstream>

#include "replay/genealogy_summary.h"
#include "replay/genealogy_table.h"
#include "replay/mrca.h"
#include "replay/phylogeny_export.h"
#include "replay/relatedness.h"

namespace medea {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A missing value is an empty field, as pandas and R read it.
std::string Field(bool defined, double value) {
  return defined ? fmt::format("{:.4f}", value) : std::string();
}
std::string Field(bool defined, std::int64_t value) {
  return defined ? fmt::format("{}", value) : std::string();
}

std::string MrcaCsv(const GenealogyTable& table, const std::vector<MrcaPoint>& series) {
  std::string csv =
      "generation,time,living,mrca,mrca_depth,mrca_time,depth_min,depth_max,generations_back,"
      "theoretical_generations_back\n";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const MrcaPoint& p = series[k];
    const bool found = p.mrca >= 0;
    fmt::format_to(std::back_inserter(csv), "{},{},{},{},{},{},{},{},{},{}\n", k, p.time, p.living,
                   Field(found, found ? table.id[p.mrca] : 0),
                   Field(found, found ? std::int64_t{table.depth[p.mrca]} : 0),
                   Field(found, found ? table.birth_time[p.mrca] : 0),
                   Field(p.living > 0, std::int64_t{p.depth_min}),
                   Field(p.living > 0, std::int64_t{p.depth_max}),
                   Field(found, p.generations_back), Field(found, p.theoretical_back));
  }
  return csv;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// The study's figure: the median over the last 10 generation boundaries that have an MRCA.
std::string MedianLine(const std::vector<MrcaPoint>& series) {
  std::vector<double> back, theoretical;
  const std::size_t from = series.size() > 10 ? series.size() - 10 : 0;
  for (std::size_t k = from; k < series.size(); ++k) {
    if (series[k].mrca < 0) continue;
    back.push_back(series[k].generations_back);
    theoretical.push_back(series[k].theoretical_back);
  }
  if (back.empty()) {
    return fmt::format("median generations to the MRCA over the last {} generations: NA (no "
                       "common ancestor)\n", series.size() - from);
  }
  return fmt::format(
      "median generations to the MRCA over the last {} generations: {:.2f} (depth), {:.2f} (time "
      "/ lifetime); {} of them with an MRCA\n",
      series.size() - from, Median(back), Median(theoretical), back.size());
}

std::string MrcaText(const GenealogyTable& table, const MrcaPoint& p, Time lifetime) {
  if (p.living == 0) return fmt::format("time {}: nobody alive\n", p.time);
  std::string text = fmt::format("time {} (generation {:.2f}): {} living genomes, depth {} to {}\n",
                                 p.time, static_cast<double>(p.time) / lifetime, p.living,
                                 p.depth_min, p.depth_max);
  if (p.mrca < 0) return text + "mrca: none (no common ancestor)\n";
  text += fmt::format("mrca: genome {} (depth {}, born at time {} in robot {})\n", table.id[p.mrca],
                      table.depth[p.mrca], table.birth_time[p.mrca], table.robot[p.mrca]);
  text += fmt::format("generations back: {:.2f} (depth), {:.2f} (time / lifetime)\n",
                      p.generations_back, p.theoretical_back);
  return text;
}

std::string LineageText(const GenealogyTable& table, GenomeRow row, Time lifetime) {
  std::string text = "genome,parent,depth,robot,birth_time,generation,end_time,children,sigma\n";
  for (GenomeRow r : Lineage(table, row)) {
    fmt::format_to(std::back_inserter(text), "{},{},{},{},{},{},{},{},{}\n", table.id[r],
                   Field(table.parent[r] >= 0, table.parent[r]), table.depth[r], table.robot[r],
                   table.birth_time[r], table.birth_time[r] / lifetime,
                   Field(table.end_time[r] >= 0, table.end_time[r]), table.children[r],
                   table.sigma[r]);
  }
  return text;
}

bool WriteFile(const std::string& path, const std::string& text, std::ostream& err) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  file.close();
  if (!file) {
    err << "medea genealogy: cannot write " << path << "\n";
    return false;
  }
  return true;
}

// Checks --lineage and --at against the table, before anything is written. Returns false, having
// said why, if one is bad; *lineage_row is the row of --lineage's genome, or -1 without it.
bool CheckQueries(const GenealogyCommandOptions& options, const GenealogyTable& table,
                  Time lifetime, GenomeRow* lineage_row, std::ostream& err) {
  *lineage_row = -1;
  if (options.lineage) {
    *lineage_row = table.RowOf(*options.lineage);
    if (*lineage_row < 0) {
      err << "medea genealogy: " << options.log_path << ": no genome with id " << *options.lineage;
      if (table.size() > 0) err << " (ids run from " << table.id.front() << " to " << table.id.back() << ")";
      err << "\n";
      return false;
    }
  }
  if (options.at && (*options.at < 0 || *options.at > table.last_time)) {
    err << "medea genealogy: --at " << *options.at << " is out of range: the log runs from time 0 to "
        << table.last_time << " (time units; a step is 1000, a generation " << lifetime << ")\n";
    return false;
  }
  if (options.at_generation && Time{*options.at_generation} * lifetime > table.last_time) {
    err << "medea genealogy: --at-generation " << *options.at_generation
        << " is out of range: the log runs from generation 0 to " << table.last_time / lifetime
        << " (generation G starts at time G x " << lifetime << ")\n";
    return false;
  }
  return true;
}

// One answer per stream: --mrca and --lineage each write a CSV, --at a text.
bool CheckStreams(const GenealogyCommandOptions& options, std::ostream& err) {
  if (options.mrca && options.lineage) {
    err << "medea genealogy: --mrca and --lineage each write a CSV: ask for one at a time "
           "(--out FILE names its file)\n";
    return false;
  }
  if (options.at && options.at_generation) {
    err << "medea genealogy: give --at T or --at-generation G, not both\n";
    return false;
  }
  const bool csv_on_stdout = (options.mrca || options.lineage) && options.csv_out.empty();
  if (csv_on_stdout && (options.at || options.at_generation)) {
    err << "medea genealogy: --at prints the MRCA at that time on stdout, where the "
        << (options.mrca ? "--mrca" : "--lineage") << " CSV would go too: give --out FILE for the CSV\n";
    return false;
  }
  if (!options.csv_out.empty() && !options.mrca && !options.lineage) {
    err << "medea genealogy: --out is the file of the --mrca or --lineage CSV: ask for one of them\n";
    return false;
  }
  return true;
}

// --mrca: the series as CSV, on stdout or into --out, and the median line. Returns false if the
// file cannot be written.
bool ReportMrca(const GenealogyCommandOptions& options, const GenealogyTable& table,
                Time lifetime, std::ostream& out, std::ostream& err) {
  const Clock::time_point start = Clock::now();
  const std::vector<MrcaPoint> series = MrcaSeries(table, lifetime);
  if (options.timing) {
    fmt::print(err, "mrca series: {} boundaries over {} genomes in {:.3f} s\n", series.size(),
               table.size(), SecondsSince(start));
  }
  const std::string csv = MrcaCsv(table, series);
  if (options.csv_out.empty()) {
    out << csv;
    err << MedianLine(series);
    return true;
  }
  if (!WriteFile(options.csv_out, csv, err)) return false;
  out << MedianLine(series);
  out << "wrote " << options.csv_out << "\n";
  return true;
}

// --lineage: the ancestors' CSV, on stdout or into --out.
bool ReportLineage(const GenealogyCommandOptions& options, const GenealogyTable& table,
                   GenomeRow row, Time lifetime, std::ostream& out, std::ostream& err) {
  const std::string csv = LineageText(table, row, lifetime);
  if (options.csv_out.empty()) {
    out << csv;
    return true;
  }
  if (!WriteFile(options.csv_out, csv, err)) return false;
  out << "wrote " << options.csv_out << " (" << std::count(csv.begin(), csv.end(), '\n') - 1
      << " genomes back to the root)\n";
  return true;
}

// --alife, --newick and --relatedness. Returns false if a file cannot be written.
bool WriteExports(const GenealogyCommandOptions& options, const GenealogyTable& table,
                  RelatednessTracker* relatedness, std::ostream& out, std::ostream& err) {
  if (!options.alife_out.empty()) {
    std::ostringstream csv;
    WriteAlifeCsv(table, options.extant, csv);
    if (!WriteFile(options.alife_out, csv.str(), err)) return false;
    out << "wrote " << options.alife_out << "\n";
  }
  if (!options.newick_out.empty()) {
    if (!WriteFile(options.newick_out, ExtantNewick(table), err)) return false;
    out << "wrote " << options.newick_out << "\n";
  }
  if (relatedness != nullptr) {
    std::string csv = RelatednessTracker::CsvHeader() + "\n";
    for (const RelatednessRow& row : relatedness->Finish()) csv += RelatednessTracker::CsvRow(row) + "\n";
    if (!WriteFile(options.relatedness_out, csv, err)) return false;
    out << "wrote " << options.relatedness_out << "\n";
  }
  return true;
}

}  // namespace

int GenealogyCommand(const GenealogyCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (!CheckStreams(options, err)) return 2;
  const Clock::time_point start = Clock::now();
  Result<GenealogyLog> log = OpenGenealogyLog(options.log_path);
  if (!log) {
    err << "medea genealogy: " << log.error() << "\n";
    return 2;
  }
  const Time lifetime = log->lifetime;
  if (lifetime <= 0) {
    err << "medea genealogy: " << options.log_path << ": the scenario's lifetime is 0\n";
    return 2;
  }
  // Relatedness needs weights, which the table does not keep: it shares the table's one pass.
  std::unique_ptr<RelatednessTracker> relatedness;
  if (!options.relatedness_out.empty()) {
    relatedness = std::make_unique<RelatednessTracker>(
        lifetime, options.seed.value_or(log->reader->header().seed), options.pairs);
  }
  Result<GenealogyLoad> load = ReadGenealogy(&log.value(), relatedness.get());
  if (!load) {
    err << "medea genealogy: " << load.error() << "\n";
    return 2;
  }
  const GenealogyTable& table = load->table;
  if (load->truncated) {
    err << "medea genealogy: note: " << options.log_path
        << " is truncated; the genealogy covers its readable prefix\n";
  }
  if (options.timing) {
    fmt::print(err, "read {} genomes in {:.3f} s\n", table.size(), SecondsSince(start));
  }
  GenomeRow lineage_row = -1;
  if (!CheckQueries(options, table, lifetime, &lineage_row, err)) return 2;

  const std::optional<Time> at =
      options.at_generation ? std::optional<Time>(Time{*options.at_generation} * lifetime) : options.at;
  const bool answer_on_stdout = at || ((options.mrca || options.lineage) && options.csv_out.empty());
  if (!answer_on_stdout) out << SummaryText(table, Summarise(table, lifetime));
  if (options.mrca && !ReportMrca(options, table, lifetime, out, err)) return 1;
  if (at) {
    MrcaFinder finder;
    const std::vector<GenomeRow> living = LivingAt(table, *at);
    out << MrcaText(table, MrcaOf(table, living, *at, lifetime, &finder), lifetime);
  }
  if (lineage_row >= 0 && !ReportLineage(options, table, lineage_row, lifetime, out, err)) return 1;
  return WriteExports(options, table, relatedness.get(), out, err) ? 0 : 1;
}

}  // namespace medea
