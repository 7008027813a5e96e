// Sweep files, point expansion, run directory layout, the SLURM script, and collect's tables on
// a small fixture (runs made in-process with RunToDirectory).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "runs/run_to_directory.h"
#include "runs/scenario_files.h"
#include "sweep/summary_consensus.h"
#include "sweep/sweep_collect.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_layout.h"
#include "sweep/sweep_slurm.h"

namespace medea {
namespace {

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("medea_sweep_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kGrid = R"(scenario = "../scenarios/two_suns.toml"
out = "../out/grid"
generations = 5
[seeds]
count = 2
first = 7
[[axis]]
key = "robots.count"
range = { from = 10, to = 20, step = 5 }
[[axis]]
key = "medea.radio_radius"
values = [16.0, 64.0]
)";

std::string ErrorOf(const std::string& text) {
  Result<SweepSpec> spec = ParseSweep(text, "/x/s.toml");
  REQUIRE_FALSE(spec.ok());
  return spec.error();
}

}  // namespace

TEST_CASE("a sweep file gives its axes, seeds, generations and paths relative to itself") {
  Result<SweepSpec> spec = ParseSweep(kGrid, "/data/sweeps/grid.toml");
  REQUIRE(spec.ok());
  CHECK(spec->scenario_path == "/data/scenarios/two_suns.toml");
  CHECK(spec->out_dir == "/data/out/grid");
  REQUIRE(spec->generations.has_value());
  CHECK(*spec->generations == 5);
  CHECK(spec->seeds == std::vector<std::uint64_t>{7, 8});
  REQUIRE(spec->axes.size() == 2);
  CHECK(spec->axes[0].key == "robots.count");
  REQUIRE(spec->axes[0].values.size() == 3);
  CHECK(spec->axes[0].values[2].toml == "20");
  CHECK(spec->axes[1].values[0].toml == "16.0");
}

TEST_CASE("ranges: integers stay integers, float steps reach their end, strings are quoted for --set") {
  Result<SweepSpec> spec = ParseSweep(R"(scenario = "s.toml"
out = "o"
seeds = { list = [3, 1] }
[[axis]]
key = "food.lag_max"
range = { from = 25, to = 400, step = 25 }
[[axis]]
key = "energy.fixed_cost"
range = { from = 0.0, to = 0.3, step = 0.1 }
[[axis]]
key = "medea.selection"
values = ["random", "kin_tournament"]
)", "s.toml");
  REQUIRE(spec.ok());
  CHECK(spec->seeds == std::vector<std::uint64_t>{3, 1});
  CHECK(spec->axes[0].values.size() == 16);
  CHECK(spec->axes[0].values.back().plain == "400");
  REQUIRE(spec->axes[1].values.size() == 4);
  CHECK(spec->axes[2].values[1].toml == "\"kin_tournament\"");
  CHECK(spec->axes[2].values[1].plain == "kin_tournament");
  CHECK(PointCount(*spec) == 16 * 4 * 2);
}

TEST_CASE("sweep file errors name the file, the line and the key") {
  CHECK(ErrorOf("scenario = \"s\"\nout = \"o\"\n[seeds]\ncount = 0\n") ==
        "/x/s.toml:4: seeds.count: expected an integer from 1 to 1000000, got 0");
  CHECK(ErrorOf("scenario = 3\nout = \"o\"\n") == "/x/s.toml:1: scenario: expected a path (a string), got 3");
  CHECK(ErrorOf("out = \"o\"\n") == "/x/s.toml: scenario: expected the base scenario's path, got nothing");
  CHECK(ErrorOf("scenario = \"s\"\nout = \"o\"\nseed = 1\n") ==
        "/x/s.toml:3: seed: unknown key; expected one of axis, generations, out, scenario, seeds");
  CHECK(ErrorOf("scenario = \"s\"\nout = \"o\"\n[seeds]\ncount = 1\n[[axis]]\nkey = \"a.b\"\n"
                "range = { from = 1, to = 5, step = 0 }\n") ==
        "/x/s.toml:7: a.b.step: expected a number > 0, got 0");
  CHECK(ErrorOf("scenario = \"s\"\nout = \"o\"\n[seeds]\ncount = 1\n[[axis]]\nkey = \"a b\"\nvalues = [1]\n") ==
        "/x/s.toml:6: axis[0].key: expected a dotted scenario key such as \"robots.count\", got \"a b\"");
  CHECK(ErrorOf("scenario = \"s\"\nout = \"o\"\n[seeds]\ncount = 1\n[[axis]]\nkey = \"a.b\"\nvalues = [1, 1]\n") ==
        "/x/s.toml:7: a.b: expected distinct values (1 repeats), got [1, 1]");
  CHECK(ErrorOf("scenario = \"s\"\nout = \"o\"\n[seeds]\ncount = 1\n[[axis]]\nkey = \"a.b\"\n") ==
        "/x/s.toml:5: a.b: expected one of values = [...] or range = { from, to, step }, got neither");
  CHECK(ErrorOf("scenario = \"s\"\nout = \"o\"\n[seeds]\nlist = [1, -2]\n") ==
        "/x/s.toml:4: seeds.list: expected an integer >= 0, got -2");
  CHECK(ErrorOf("scenario = \"s\"\nout = [\n").rfind("/x/s.toml:2:", 0) == 0);
}

TEST_CASE("points are the product of the axes, first axis outermost; runs are point-major") {
  Result<SweepSpec> spec = ParseSweep(kGrid, "/data/sweeps/grid.toml");
  REQUIRE(spec.ok());
  const std::vector<SweepRun> runs = ExpandRuns(*spec);
  REQUIRE(runs.size() == 3 * 2 * 2);
  for (std::size_t i = 0; i < runs.size(); ++i) CHECK(runs[i].index == i);
  CHECK(runs[0].point == 0);
  CHECK(runs[1].point == 0);
  CHECK(runs[1].seed == 8);
  CHECK(runs[2].point == 1);
  CHECK(runs[2].value_index == std::vector<std::size_t>{0, 1});
  CHECK(runs[11].value_index == std::vector<std::size_t>{2, 1});
  CHECK(PointLabel(*spec, runs[11]) == "robots.count=20,medea.radio_radius=64.0");
}

TEST_CASE("run directories: runs/<point>-<key=value,...>/seed-<n>, points padded to one width") {
  Result<SweepSpec> spec = ParseSweep(kGrid, "/data/sweeps/grid.toml");
  REQUIRE(spec.ok());
  const std::vector<SweepRun> runs = ExpandRuns(*spec);
  CHECK(runs[0].dir == "runs/0-robots.count=10,medea.radio_radius=16.0/seed-7");
  CHECK(runs[11].dir == "runs/5-robots.count=20,medea.radio_radius=64.0/seed-8");
  spec->axes[0].values.resize(6, spec->axes[0].values[0]);  // 12 points: two digits
  CHECK(RunDirName(*spec, 3, {0, 1}, 1) == "runs/03-robots.count=10,medea.radio_radius=64.0/seed-1");
  SweepSpec strings;
  strings.axes.push_back({"world.map", {{"\"maps/a b.toml\"", "maps/a b.toml"}}});
  strings.seeds = {1};
  CHECK(RunDirName(strings, 0, {0}, 1) == "runs/0-world.map=maps_a_b.toml/seed-1");
}

TEST_CASE("a run's medea run arguments carry its seed, its values and the generations") {
  Result<SweepSpec> spec = ParseSweep(kGrid, "/data/sweeps/grid.toml");
  REQUIRE(spec.ok());
  const std::vector<SweepRun> runs = ExpandRuns(*spec);
  CHECK(RunArguments(*spec, runs[3], "/o/r") ==
        std::vector<std::string>{"run", "/data/scenarios/two_suns.toml", "--seed", "8", "--out", "/o/r",
                                 "--quiet", "--set", "robots.count=10", "--set",
                                 "medea.radio_radius=64.0", "--generations", "5"});
}

TEST_CASE("points.csv lists every run; CSV fields with commas are quoted and split back") {
  Result<SweepSpec> spec = ParseSweep(kGrid, "/data/sweeps/grid.toml");
  REQUIRE(spec.ok());
  const std::string csv = PointsCsv(*spec, ExpandRuns(*spec));
  std::istringstream lines(csv);
  std::string header;
  std::string first;
  std::getline(lines, header);
  std::getline(lines, first);
  CHECK(header == "run,point,robots.count,medea.radio_radius,seed,dir");
  CHECK(first == "0,0,10,16.0,7,\"runs/0-robots.count=10,medea.radio_radius=16.0/seed-7\"");
  CHECK(SplitCsvLine(first) == std::vector<std::string>{"0", "0", "10", "16.0", "7",
                                                         "runs/0-robots.count=10,medea.radio_radius=16.0/seed-7"});
  CHECK(SplitCsvLine(CsvField("a\"b,c") + ",d") == std::vector<std::string>{"a\"b,c", "d"});
}

TEST_CASE("the SLURM script runs one slice per array task") {
  Result<SweepSpec> spec = ParseSweep(kGrid, "/data/sweeps/grid.toml");
  REQUIRE(spec.ok());
  SlurmOptions options;
  options.program = "/opt/medea/bin/medea";
  options.tasks = 5;
  options.partition = "short";
  options.time = "01:00:00";
  options.setup = {"module load gcc/12"};
  const std::string script = SlurmScript(*spec, options, 12);
  CHECK(script.find("#SBATCH --array=0-4\n") != std::string::npos);
  CHECK(script.find("#SBATCH --partition=short\n") != std::string::npos);
  CHECK(script.find("#SBATCH --time=01:00:00\n") != std::string::npos);
  CHECK(script.find("module load gcc/12\n") != std::string::npos);
  CHECK(script.find("exec /opt/medea/bin/medea sweep /data/sweeps/grid.toml --out /data/out/grid "
                    "--task \"$SLURM_ARRAY_TASK_ID\" --tasks 5 --jobs 1\n") != std::string::npos);
  options.tasks = 0;
  CHECK(SlurmTaskCount(options, 12) == 12);
  CHECK(SlurmTaskCount(options, 5000) == kDefaultMaxTasks);
  CHECK(ShellQuote("it's") == "'it'\\''s'");
}

TEST_CASE("collect merges complete runs in (point, seed) order and leaves incomplete ones out") {
  const std::string root = TempDir("collect");
  const std::string sweep_path = root + "/s.toml";
  std::ofstream(sweep_path) << "scenario = \"" MEDEA_SOURCE_DIR "/scenarios/two_suns.toml\"\n"
                               "out = \"out\"\ngenerations = 3\n[seeds]\nlist = [2, 1]\n"
                               "[[axis]]\nkey = \"robots.count\"\nvalues = [20, 30]\n";
  Result<SweepSpec> spec = LoadSweepFile(sweep_path);
  REQUIRE(spec.ok());
  const std::vector<SweepRun> runs = ExpandRuns(*spec);
  REQUIRE(PrepareSweepDir(*spec, runs).ok());
  for (const SweepRun& run : runs) {
    Result<ScenarioSpec> scenario = LoadScenarioFile(spec->scenario_path, RunOverrides(*spec, run));
    REQUIRE(scenario.ok());
    RunDirectoryOptions options;
    options.out_dir = spec->out_dir + "/" + run.dir;
    REQUIRE(RunToDirectory(*scenario, run.seed, options).ok());
    std::ofstream(options.out_dir + "/" + kRunExitName) << "exit 0\n";  // as the runner writes
  }
  for (const SweepRun& run : runs) CHECK(RunIsComplete(spec->out_dir + "/" + run.dir));
  // The last run loses its log's tail: incomplete.
  const std::string cut = spec->out_dir + "/" + runs[3].dir + "/run.mlog";
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) - 10);
  CHECK_FALSE(RunIsComplete(spec->out_dir + "/" + runs[3].dir));

  CollectOptions options;
  options.dir = spec->out_dir;
  std::ostringstream out;
  std::ostringstream err;
  REQUIRE(CollectCommand(options, out, err) == 0);
  CHECK(err.str().find("1 of 4 runs are not complete") != std::string::npos);
  std::istringstream table(ReadAll(spec->out_dir + "/table.csv"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(table, line);) lines.push_back(line);
  REQUIRE(lines.size() == 1 + 3 * 3);
  CHECK(lines[0].rfind("run_id,point_id,robots.count,seed,generation,end_time,active_robots,", 0) == 0);
  // Seeds sorted within a point although the file lists 2 before 1 (runs 0 and 1 of point 0).
  CHECK(lines[1].rfind("1,0,20,1,0,", 0) == 0);
  CHECK(lines[4].rfind("0,0,20,2,0,", 0) == 0);
  CHECK(lines[7].rfind("2,1,30,2,0,", 0) == 0);  // 30 with seed 1 (run 3) is the cut one
  std::istringstream summary(ReadAll(spec->out_dir + "/summary.csv"));
  std::vector<std::string> rows;
  for (std::string line; std::getline(summary, line);) rows.push_back(line);
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].rfind("run_id,point_id,robots.count,seed,outcome,extinction_generation,"
                      "robots_with_genome_at_end,active_robots,", 0) == 0);
  CHECK(rows[0].find(",mrca_generations,mrca_theoretical_generations") != std::string::npos);
  CHECK(rows[1].rfind("1,0,20,1,survived,,", 0) == 0);
  CHECK(SplitCsvLine(rows[1]).size() == SplitCsvLine(rows[0]).size());
  // The last column: the consensus class at the end of each run, from a re-run of its log.
  CHECK(SplitCsvLine(rows[0]).back() == "consensus");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string cls = SplitCsvLine(rows[i]).back();
    CHECK((cls == "toward" || cls == "away" || cls == "double" || cls == "misc" || cls == "extinction"));
  }
}

}  // namespace medea

namespace medea {

TEST_CASE("final positions: orientation around the centre from +y toward +x, distance over half "
          "the diagonal, both 0..100") {
  const double w = 1000.0;
  const double h = 500.0;
  const std::vector<RobotPose> poses = {
      {{500.0, 500.0}, true},   // +y from the centre: 0
      {{1000.0, 250.0}, true},  // +x (east): 25
      {{500.0, 0.0}, false},    // -y: 50
      {{0.0, 250.0}, true},     // west: 75
      {{1000.0, 500.0}, true},  // a corner, at the full half diagonal
  };
  const std::string csv = FinalPositionsCsv(poses, w, h);
  std::istringstream lines(csv);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(SplitCsvLine(line));
  REQUIRE(rows.size() == 6);
  CHECK(rows[0] == std::vector<std::string>{"robot", "active", "x", "y", "orientation", "distance"});
  CHECK(rows[1][4] == "0.0000");
  CHECK(rows[2][4] == "25.0000");
  CHECK(rows[3][4] == "50.0000");
  CHECK(rows[3][1] == "0");
  CHECK(rows[4][4] == "75.0000");
  CHECK(std::stod(rows[5][4]) == Approx(std::atan2(500.0, 250.0) / (2 * M_PI) * 100.0).margin(1e-4));
  CHECK(rows[5][5] == "100.0000");
  CHECK(std::stod(rows[2][5]) == Approx(500.0 / std::hypot(500.0, 250.0) * 100.0).margin(1e-4));
}

}  // namespace medea
