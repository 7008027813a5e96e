// `medea genealogy` in-process, on logs written from hand-drawn genealogies: what it prints, the
// files it writes, relatedness, and its errors.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "cli/genealogy_command.h"
#include "genealogy_fixtures.h"
#include "replay/relatedness.h"
#include "replay_test_util.h"

namespace medea {
namespace {

using testing::ReadFile;
using testing::ReplayTempPath;
using testing::RunHeader;
using testing::SmallTwoSuns;
using testing::TreeEvents;
using testing::WriteEvents;

const char* const kTree = testing::kTwoRootsTree;

constexpr std::size_t kWeights = 67;  // the two_suns controller

struct Fixture {
  ScenarioSpec spec = SmallTwoSuns(2, 3);
  Time lifetime = StepsToTime(spec.lifetime);
  std::string path = ReplayTempPath("genealogy_fixture.mlog");
  Fixture() {
    std::vector<Event> events = TreeEvents(kTree, lifetime, 3, kWeights);
    // Robot 1 (genome 1) hears robot 0 (genome 0) half-way through generation 0.
    events.insert(events.begin() + 2, ReceptionEvent{lifetime / 2, 1, 0, 0, 0.1});
    WriteEvents(path, RunHeader(spec, 7), events);
  }
};

int Run(const GenealogyCommandOptions& options, std::string* out, std::string* err) {
  std::ostringstream o, e;
  const int code = GenealogyCommand(options, o, e);
  *out = o.str();
  *err = e.str();
  return code;
}

TEST_CASE("genealogy prints the summary of a log") {
  Fixture f;
  GenealogyCommandOptions options;
  options.log_path = f.path;
  std::string out, err;
  REQUIRE(Run(options, &out, &err) == 0);
  CHECK(out ==
        "genomes: 6\nroots: 2\nmax depth: 2\nend time: 300000\nfinal population: 2\n"
        "lineages alive at the end: 1\n"
        "mrca of the final population: genome 2 (depth 1, born at time 100000 in robot 0)\n"
        "generations back: 1.00 (depth), 2.00 (time / lifetime)\n");
}

TEST_CASE("genealogy --mrca writes the series and prints the median") {
  Fixture f;
  GenealogyCommandOptions options;
  options.log_path = f.path;
  options.mrca = true;
  options.csv_out = ReplayTempPath("mrca.csv");
  std::string out, err;
  REQUIRE(Run(options, &out, &err) == 0);
  CHECK(out.find("median generations to the MRCA over the last 4 generations: 1.00 (depth), 1.00 "
                 "(time / lifetime); 3 of them with an MRCA") != std::string::npos);
  CHECK(ReadFile(options.csv_out) ==
        "generation,time,living,mrca,mrca_depth,mrca_time,depth_min,depth_max,generations_back,"
        "theoretical_generations_back\n"
        "0,0,2,,,,0,0,,\n"
        "1,100000,2,0,0,0,1,1,1.0000,1.0000\n"
        "2,200000,2,2,1,100000,2,2,1.0000,1.0000\n"
        "3,300000,2,2,1,100000,2,2,1.0000,2.0000\n");
}

constexpr char kMrcaAt150000[] =
    "time 150000 (generation 1.50): 2 living genomes, depth 1 to 1\n"
    "mrca: genome 0 (depth 0, born at time 0 in robot 0)\n"
    "generations back: 1.00 (depth), 1.50 (time / lifetime)\n";
constexpr char kLineageOf5[] =
    "genome,parent,depth,robot,birth_time,generation,end_time,children,sigma\n"
    "5,2,2,1,200000,2,,0,0.1\n"
    "2,0,1,0,100000,1,200000,2,0.1\n"
    "0,,0,0,0,0,100000,2,0.1\n";

TEST_CASE("genealogy --at prints the MRCA at that time alone, without the summary") {
  Fixture f;
  GenealogyCommandOptions options;
  options.log_path = f.path;
  options.at = 150000;
  std::string out, err;
  REQUIRE(Run(options, &out, &err) == 0);
  CHECK(out == kMrcaAt150000);
}

TEST_CASE("genealogy --at-generation G is --at G x lifetime, the --mrca row G") {
  Fixture f;
  GenealogyCommandOptions options;
  options.log_path = f.path;
  options.at_generation = 2;
  std::string out, err;
  REQUIRE(Run(options, &out, &err) == 0);
  CHECK(out.rfind("time 200000 (generation 2.00): 2 living genomes, depth 2 to 2\n"
                  "mrca: genome 2 (depth 1, born at time 100000 in robot 0)\n", 0) == 0);
  options.at_generation = 4;
  CHECK(Run(options, &out, &err) == 2);
  CHECK(err == "medea genealogy: --at-generation 4 is out of range: the log runs from generation "
               "0 to 3 (generation G starts at time G x 100000)\n");
}

TEST_CASE("genealogy --lineage: the CSV alone on stdout, or into --out") {
  Fixture f;
  GenealogyCommandOptions options;
  options.log_path = f.path;
  options.lineage = 5;
  std::string out, err;
  REQUIRE(Run(options, &out, &err) == 0);
  CHECK(out == kLineageOf5);
  options.csv_out = ReplayTempPath("lineage.csv");
  REQUIRE(Run(options, &out, &err) == 0);
  CHECK(ReadFile(options.csv_out) == kLineageOf5);
  CHECK(out.find("genomes: 6\n") == 0);  // the summary, since stdout is free
  CHECK(out.find("wrote " + options.csv_out + " (3 genomes back to the root)\n") != std::string::npos);
}

TEST_CASE("genealogy: one answer per stream") {
  Fixture f;
  GenealogyCommandOptions options;
  options.log_path = f.path;
  options.at = 150000;
  options.lineage = 5;
  std::string out, err;
  CHECK(Run(options, &out, &err) == 2);
  CHECK(err == "medea genealogy: --at prints the MRCA at that time on stdout, where the --lineage CSV "
               "would go too: give --out FILE for the CSV\n");
  options.csv_out = ReplayTempPath("lineage_at.csv");
  REQUIRE(Run(options, &out, &err) == 0);
  CHECK(out.rfind(kMrcaAt150000, 0) == 0);
  CHECK(ReadFile(options.csv_out) == kLineageOf5);
  options.mrca = true;
  CHECK(Run(options, &out, &err) == 2);
  CHECK(err.find("--mrca and --lineage each write a CSV") != std::string::npos);
}

TEST_CASE("genealogy --relatedness: in-range distances from receptions, random pairs per boundary") {
  Fixture f;
  GenealogyCommandOptions options;
  options.log_path = f.path;
  options.relatedness_out = ReplayTempPath("relatedness.csv");
  options.pairs = 10;
  std::string out, err;
  REQUIRE(Run(options, &out, &err) == 0);
  // Weights of genome i are all i: distances are sqrt(67) x the id difference, and every living
  // pair in this tree differs by one.
  const std::string d = fmt::format("{:.6f}", std::sqrt(67.0));
  CHECK(ReadFile(options.relatedness_out) ==
        RelatednessTracker::CsvHeader() + "\n" +
        "0,0,1," + d + ",2,10," + d + "\n" +
        "1,100000,0,,2,10," + d + "\n" +
        "2,200000,0,,2,10," + d + "\n" +
        "3,300000,0,,2,10," + d + "\n");
}

TEST_CASE("genealogy errors: unknown genome, time out of range, not a log") {
  Fixture f;
  std::string out, err;
  GenealogyCommandOptions options;
  options.log_path = f.path;
  options.lineage = 99;
  options.alife_out = ReplayTempPath("not_written.csv");
  std::filesystem::remove(options.alife_out);
  CHECK(Run(options, &out, &err) == 2);
  CHECK(err.find("no genome with id 99 (ids run from 0 to 5)") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(options.alife_out));  // nothing half-done
  options.lineage.reset();
  options.at = 300001;
  CHECK(Run(options, &out, &err) == 2);
  CHECK(err.find("--at 300001 is out of range: the log runs from time 0 to 300000") != std::string::npos);
  options.at.reset();
  options.log_path = ReplayTempPath("missing.mlog");
  CHECK(Run(options, &out, &err) == 2);
  CHECK(err.find("missing.mlog") != std::string::npos);
}

TEST_CASE("genealogy of a real run: the exports are consistent with the summary") {
  ScenarioSpec spec = SmallTwoSuns(12, 6);
  spec.radio_radius = 5000.0;  // everyone hears everyone: the swarm never dies out
  const std::string path = ReplayTempPath("genealogy_run.mlog");
  testing::WriteRunLog(path, spec, 3);
  GenealogyCommandOptions options;
  options.log_path = path;
  options.alife_out = ReplayTempPath("run_alife.csv");
  options.newick_out = ReplayTempPath("run.nwk");
  options.mrca = true;
  options.csv_out = ReplayTempPath("run_mrca.csv");
  std::string out, err;
  REQUIRE(Run(options, &out, &err) == 0);
  CHECK(out.find("genomes: ") == 0);
  const std::string alife = ReadFile(options.alife_out);
  CHECK(alife.rfind("id,ancestor_list,origin_time,destruction_time,robot,depth,sigma\n", 0) == 0);
  const std::string newick = ReadFile(options.newick_out);
  CHECK_FALSE(newick.empty());
  CHECK(newick.back() == '\n');
}

}  // namespace
}  // namespace medea
