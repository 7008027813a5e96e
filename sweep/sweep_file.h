// Sweep files (docs/sweeps.md): a base scenario, parameter axes, seeds per point, and where the
// outputs go, parsed from TOML into a plain SweepSpec; and the expansion of a SweepSpec into its
// runs (every point of the grid x every seed), in a fixed order that names each run's directory.
//
// Order: points are the cartesian product of the axes with the first axis outermost (the last
// axis varies fastest); runs are point-major, seeds in the order the file lists them. A run's
// index is point * seeds + seed position: it decides the slice a SLURM task runs (index % K).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"

namespace medea {

// One value of an axis, kept in two forms: TOML text for `medea run --set`, and plain text for
// tables and directory names (strings unquoted, numbers as written).
struct AxisValue {
  std::string toml;   // e.g. 32.0, "kin_tournament"
  std::string plain;  // e.g. 32.0, kin_tournament
};

struct SweepAxis {
  std::string key;  // a dotted scenario key, e.g. medea.radio_radius
  std::vector<AxisValue> values;
};

struct SweepSpec {
  std::string path;           // the sweep file, as given
  std::string scenario_path;  // the base scenario, resolved relative to the sweep file
  std::string scenario_as_written;  // the file's `scenario` value, for messages
  std::vector<SweepAxis> axes;
  std::vector<std::uint64_t> seeds;
  std::optional<std::uint32_t> generations;
  std::string out_dir;        // resolved relative to the sweep file
  std::string out_as_written;  // the file's `out` value, for messages
};

// Parses sweep text; `path` names it in errors ("FILE:LINE: key: expected ..., got ...") and
// anchors the relative paths in it.
Result<SweepSpec> ParseSweep(const std::string& text, const std::string& path);
// Reads and parses the sweep file at `path`.
Result<SweepSpec> LoadSweepFile(const std::string& path);

struct SweepRun {
  std::uint64_t index = 0;          // point * seeds + seed position
  std::uint64_t point = 0;
  std::vector<std::size_t> value_index;  // per axis, the value this point takes
  std::uint64_t seed = 0;
  std::string dir;                  // relative to the sweep's output directory
};

// Every run of the sweep, in index order.
std::vector<SweepRun> ExpandRuns(const SweepSpec& spec);
std::uint64_t PointCount(const SweepSpec& spec);

// "robots.count=20,medea.radio_radius=16.0": the point's parameters, as in its directory name
// (characters other than letters, digits and . _ = , + - become _ there).
std::string PointLabel(const SweepSpec& spec, const SweepRun& run);
// "runs/<point>-<label>/seed-<seed>", the point zero-padded to the width of the point count.
std::string RunDirName(const SweepSpec& spec, std::uint64_t point,
                       const std::vector<std::size_t>& value_index, std::uint64_t seed);

// The `medea run` arguments of a run (after the program name), writing into `run_dir`.
// The run's scenario overrides as `medea run` applies them: the point's axis values, then
// run.generations if the sweep sets it (the resume check rebuilds the run's scenario from these).
std::vector<std::string> RunOverrides(const SweepSpec& spec, const SweepRun& run);
std::vector<std::string> RunArguments(const SweepSpec& spec, const SweepRun& run,
                                      const std::string& run_dir);

// points.csv: run,point,<axis keys...>,seed,dir; one row per run in index order.
std::string PointsCsv(const SweepSpec& spec, const std::vector<SweepRun>& runs);

// A CSV field, quoted when it holds a comma, a quote or a newline.
std::string CsvField(const std::string& text);
// Splits one CSV line (RFC 4180 quoting, no embedded newlines).
std::vector<std::string> SplitCsvLine(const std::string& line);

}  // namespace medea
