#include "cli/genomes_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>
#include <ostream>

#include "cli/file_output.h"
#include "replay/genome_space_run.h"
#include "replay/verify.h"
#include "sweep/child_process.h"

namespace medea {
namespace {

std::string DefaultBase(const std::string& log_path) {
  return (std::filesystem::path(log_path).parent_path() / "genomes").string();
}

// Left: every living genome on the first two components, coloured by generation; right: the
// mean distance to the centroid per generation. Reads the CSV files written beside it.
std::string FigureScript(const std::string& name) {
  return fmt::format(
      "# Written by medea genomes --pca; edit and run: gnuplot {0}.gp (in this folder)\n"
      "set datafile separator ','\n"
      "set grid\nset key off\n"
      "do for [format in 'png svg'] {{\n"
      "  if (format eq 'png') {{ set terminal pngcairo size 1200,500 noenhanced font 'sans,10' }}"
      " else {{ set terminal svg size 1200,500 noenhanced font 'sans,10' }}\n"
      "  set output '{0}.'.format\n"
      "  set multiplot layout 1,2\n"
      "  set title 'living genomes on the principal components of the run'\n"
      "  set xlabel 'pc1'\n  set ylabel 'pc2'\n  set cblabel 'generation'\n"
      "  set palette rgbformulae 33,13,10\n"
      "  plot '{0}_pca.csv' skip 1 using 4:5:1 with points pt 7 ps 0.3 lc palette\n"
      "  set title 'mean distance to the population centroid'\n"
      "  set xlabel 'generation'\n  set ylabel 'distance (weight space)'\n"
      "  unset colorbox\n"
      "  plot '{0}_centroid.csv' skip 1 using 1:3 with lines lw 2\n"
      "  unset multiplot\n"
      "  set colorbox\n"
      "  set output\n"
      "}}\n",
      name);
}

bool DrawFigure(const GenomesCommandOptions& options, const std::filesystem::path& base,
                std::ostream& err) {
  const std::string dir = base.parent_path().string();
  const std::string name = base.filename().string();
  if (!ProgramOnPath(options.gnuplot)) {
    fmt::print(err, "medea genomes: {} not found on PATH: install gnuplot (Debian: apt-get install "
               "gnuplot-nox), then run: cd {} && gnuplot {}.gp\n", options.gnuplot, dir, name);
    return false;
  }
  const ChildResult r = RunChild({options.gnuplot, name + ".gp"}, dir, false);
  if (!r.started || r.exit_code != 0) {
    fmt::print(err, "medea genomes: gnuplot {}.gp failed (exit {})\n", base.string(), r.exit_code);
    return false;
  }
  return true;
}

}  // namespace

int GenomesCommand(const GenomesCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.pca) {
    fmt::print(err, "medea genomes: expected --pca (the genome-space analysis)\n");
    return 2;
  }
  GenomeSpaceOptions analysis;
  analysis.log_path = options.log_path;
  analysis.clusters_at = options.clusters_at;
  analysis.k = options.k;
  Result<GenomeSpaceReport> report = AnalyseGenomeSpace(analysis);
  if (!report) {
    fmt::print(err, "medea genomes: {}\n", report.error());
    return 2;
  }
  const SamplerOutcome& rerun = report->rerun;
  if (rerun.divergence) {
    fmt::print(err, "medea genomes: {}: DIVERGES from the re-run (seed {}) after {} identical "
               "events\n", options.log_path, rerun.header.seed, rerun.events_matched);
    err << FormatDivergence(*rerun.divergence, "log", "re-run");
    return 1;
  }
  if (rerun.log_status.end == LogEnd::kTruncated) {
    fmt::print(err, "medea genomes: {}: note: the log is truncated at offset {} ({}); {} "
               "generations analysed\n", options.log_path, rerun.log_status.offset,
               rerun.log_status.message, report->centroid.size());
  }
  const std::filesystem::path base = std::filesystem::absolute(
      options.out_base.empty() ? DefaultBase(options.log_path) : options.out_base);
  std::error_code ignored;
  std::filesystem::create_directories(base.parent_path(), ignored);
  const std::string b = base.string();
  const std::pair<std::string, std::string> files[] = {
      {b + "_pca.csv", PcaCsv(*report)},
      {b + "_variance.csv", VarianceCsv(*report)},
      {b + "_centroid.csv", CentroidCsv(*report)},
      {b + "_clusters.csv", ClustersCsv(*report)},
      {b + ".gp", FigureScript(base.filename().string())},
  };
  for (const auto& [path, text] : files) {
    if (!WriteFileWhole(path, text, "genomes", err)) return 1;
  }
  out << GenomeSpaceSummary(*report);
  if (!DrawFigure(options, base, err)) return 1;
  fmt::print(out, "wrote {0}_pca.csv, {0}_variance.csv, {0}_centroid.csv, {0}_clusters.csv, "
             "{0}.png and {0}.svg (script {0}.gp)\n", b);
  return 0;
}

}  // namespace medea
