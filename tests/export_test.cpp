// medea export's library without a process: the data dictionary, missing values (in the
// indicators and in both writers), CSV quoting, and a failed export that leaves nothing. The
// real clients (pandas, sqlite3) read the exports in tests/cli/export_cli_tests.sh.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "replay/export_columns.h"
#include "replay/export_csv.h"
#include "replay/export_log.h"
#include "replay/indicators.h"
#include "runs/run_to_directory.h"
#include "test_scenarios.h"

namespace medea {
namespace {

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("medea_export_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::vector<std::string> Lines(const std::string& path) {
  std::istringstream text(testing::ReadFile(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  return lines;
}

TEST_CASE("the data dictionary names each column once, with a meaning, in every table") {
  const std::string markdown = ColumnsMarkdown();
  for (const TableSpec& table : ExportTableSpecs()) {
    INFO(table.name);
    CHECK(markdown.find("## `" + std::string(table.name) + "`") != std::string::npos);
    std::set<std::string_view> names;
    for (std::size_t c = 0; c < ColumnCount(table); ++c) {
      CHECK(names.insert(ColumnAt(table, c).name).second);
      CHECK_FALSE(ColumnAt(table, c).meaning.empty());
    }
    if (table.event_table) CHECK(ColumnAt(table, 0).name == "time");
  }
  CHECK(EventTableSpec(Event{HarvestEvent{}}).name == "harvests");
}

TEST_CASE("a mean over nothing is missing in the indicators and empty in their CSV") {
  std::vector<GenerationRow> rows;
  IndicatorTracker tracker(StepsToTime(10), 100, [&](const GenerationRow& r) { rows.push_back(r); });
  // One lifetime ends inactive: no active robot, no birth, no harvest.
  tracker.Record(LifetimeEvent{StepsToTime(10), 0, kNoGenome, 0, 0, 0.0, 0.0});
  tracker.Record(InactiveEvent{StepsToTime(10), 0, kNoGenome, 1});
  tracker.Finish();
  REQUIRE(rows.size() == 1);
  CHECK(std::isnan(rows[0].mean_list_size));
  CHECK(std::isnan(rows[0].mean_sigma));
  CHECK(std::isnan(rows[0].sigma_median));
  CHECK(std::isnan(rows[0].altruism_cost_mean));
  CHECK(std::isnan(rows[0].area_covered));
  CHECK(rows[0].energy_harvested == 0.0);  // a sum over nothing is 0
  CHECK(IndicatorCsvRow(rows[0]) == "0,10000,0,,,,,,0,0,1,0,0,0,0,0,0,0,,,,0,0,,,,");
}

TEST_CASE("export writes a CSV per table: missing values empty, multi-line text quoted") {
  const std::string dir = TempDir("run");
  RunDirectoryOptions options;
  options.out_dir = dir + "/run";
  REQUIRE(RunToDirectory(testing::SmallTwoSuns(), 3, options).ok());
  ExportOptions exporting;
  exporting.log_path = dir + "/run/run.mlog";
  exporting.csv_dir = dir + "/csv";
  Result<ExportSummary> summary = ExportLog(exporting);
  REQUIRE(summary.ok());
  CHECK(summary->write_error.empty());
  CHECK(summary->status.end == LogEnd::kComplete);
  const auto births = static_cast<std::size_t>(ExportTable::kBirths);
  CHECK(Lines(dir + "/csv/births.csv").size() == summary->rows[births] + 1);
  // An initial genome has no parent: an empty field between depth's neighbours.
  CHECK(Lines(dir + "/csv/births.csv")[1].rfind("0,0,0,0,0,,0,", 0) == 0);
  // The scenario text spans lines, so it is quoted; quotes inside it are doubled.
  const std::string run = testing::ReadFile(dir + "/csv/run.csv");
  CHECK(run.find(",\"name = \"\"") != std::string::npos);
  CHECK(Lines(dir + "/csv/indicators.csv").size() == Lines(dir + "/run/indicators.csv").size());
  CHECK(summary->rows[static_cast<std::size_t>(ExportTable::kColumns)] > 100);
}

TEST_CASE("a failed export leaves no file under a final name") {
  const std::string dir = TempDir("failed");
  RunDirectoryOptions options;
  options.out_dir = dir + "/run";
  REQUIRE(RunToDirectory(testing::SmallTwoSuns(), 3, options).ok());
  std::ofstream(dir + "/a_file") << "x";
  ExportOptions exporting;
  exporting.log_path = dir + "/run/run.mlog";
  exporting.sqlite_path = dir + "/out.sqlite";
  exporting.csv_dir = dir + "/a_file/csv";  // cannot be created: a file is in the way
  Result<ExportSummary> summary = ExportLog(exporting);
  REQUIRE(summary.ok());
  CHECK_FALSE(summary->write_error.empty());
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    CHECK(entry.path().filename().string().find("out.sqlite") == std::string::npos);
  }
}

}  // namespace
}  // namespace medea
