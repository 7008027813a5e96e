#include "sweep/plot_track.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>

#include "replay/indicators.h"

namespace medea {
namespace {

constexpr char kActiveKind[] = "active";
constexpr char kSunDistanceKind[] = "sun-distance";
constexpr char kWeightsKind[] = "weights";

std::optional<std::size_t> FindColumn(const CsvTable& table, const std::string& name) {
  for (std::size_t i = 0; i < table.header.size(); ++i) {
    if (table.header[i] == name) return i;
  }
  return std::nullopt;
}

Result<std::size_t> NeedColumn(const CsvTable& table, const std::string& path,
                               const std::string& kind, const std::string& name) {
  if (std::optional<std::size_t> i = FindColumn(table, name)) return *i;
  return Error{fmt::format("{}: --kind {}: no column {}: expected a table of medea track --{}",
                           path, kind, name, kind)};
}

double Number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

// The time axis: minutes from the `seconds` column when there is one, else steps.
struct TimeAxis {
  std::size_t column = 0;
  bool minutes = false;

  double Of(const std::vector<std::string>& row) const {
    return minutes ? Number(row[column]) / 60.0 : Number(row[column]);
  }
  std::string Label() const { return minutes ? "time (minutes)" : "step"; }
};

Result<TimeAxis> TimeAxisOf(const CsvTable& t, const std::string& path, const std::string& kind) {
  if (std::optional<std::size_t> seconds = FindColumn(t, "seconds")) {
    return TimeAxis{*seconds, true};
  }
  Result<std::size_t> step = NeedColumn(t, path, kind, "step");
  if (!step) return Error{step.error()};
  return TimeAxis{*step, false};
}

std::string Quoted(const std::string& text) {  // a gnuplot single-quoted string
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

Result<PlotFigure> ActiveFigure(const CsvTable& t, const std::string& path) {
  Result<TimeAxis> time = TimeAxisOf(t, path, kActiveKind);
  if (!time) return Error{time.error()};
  Result<std::size_t> active = NeedColumn(t, path, kActiveKind, "active");
  if (!active) return Error{active.error()};
  PlotFigure f;
  f.data = fmt::format("# {} active ({} rows)\n", time->minutes ? "minutes" : "step",
                       t.rows.size());
  for (const auto& row : t.rows) f.data += fmt::format("{} {}\n", time->Of(row), row[*active]);
  f.setup = fmt::format("set xlabel {}\nset ylabel 'active robots'\nset yrange [0:*]\n"
                        "set title 'active robots per step'\nunset key\nset autoscale xfix\n",
                        Quoted(time->Label()));
  f.plot = "plot data using 1:2 with lines lw 1.5 lc 1\n";
  return f;
}

// The sample times grouped into at most kMaxTimeBins runs of consecutive samples.
struct TimeBins {
  std::map<double, std::size_t> bin_of;  // sample time -> bin
  std::vector<double> start;             // bin b covers [start[b], start[b + 1])
  std::vector<std::uint64_t> samples;    // sample times in each bin

  explicit TimeBins(std::vector<double> times) {
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    const std::size_t n = times.size();
    const std::size_t bins = std::min(n, kMaxTimeBins);
    start.assign(bins + 1, 0.0);
    samples.assign(bins, 0);
    for (std::size_t i = n; i-- > 0;) {  // backwards: each bin's start is its first sample
      const std::size_t b = i * bins / n;
      bin_of[times[i]] = b;
      start[b] = times[i];
      ++samples[b];
    }
    // The last bin is as wide as the spacing of the samples before it.
    const double spacing = n > 1 ? (times.back() - times.front()) / static_cast<double>(n - 1) : 1;
    start[bins] = times.back() + spacing;
  }
};

using RobotSamples = std::map<std::pair<std::size_t, int>, std::uint64_t>;  // (time, distance bin)

// Every bin, a scan line per distance bin as `with image` reads them; an empty bin's robots NaN.
std::string DensityGrid(const TimeBins& bins, double height, const RobotSamples& robot_samples) {
  std::string data;
  for (int d = 0; d < kSunDistanceBins; ++d) {
    for (std::size_t b = 0; b < bins.samples.size(); ++b) {
      const auto cell = robot_samples.find({b, d});
      const std::uint64_t n = cell == robot_samples.end() ? 0 : cell->second;
      const double robots = static_cast<double>(n) / static_cast<double>(bins.samples[b]);
      data += fmt::format("{} {} {} {}\n", (bins.start[b] + bins.start[b + 1]) / 2,
                          (d + 0.5) * height, n == 0 ? "NaN" : fmt::format("{}", robots), n);
    }
    data += "\n";
  }
  return data;
}

Result<PlotFigure> SunDistanceFigure(const CsvTable& t, const std::string& path) {
  Result<TimeAxis> time = TimeAxisOf(t, path, kSunDistanceKind);
  if (!time) return Error{time.error()};
  Result<std::size_t> distance = NeedColumn(t, path, kSunDistanceKind, "distance");
  if (!distance) return Error{distance.error()};
  Result<std::size_t> active = NeedColumn(t, path, kSunDistanceKind, "active");
  if (!active) return Error{active.error()};
  std::vector<double> times;
  double far = 0.0;
  for (const auto& row : t.rows) {
    times.push_back(time->Of(row));
    far = std::max(far, Number(row[*distance]));
  }
  const TimeBins bins(std::move(times));
  const double height = far > 0 ? far / kSunDistanceBins : 1.0;
  RobotSamples robot_samples;
  std::uint64_t drawn = 0;
  for (const auto& row : t.rows) {
    if (row[*active] != "1") continue;
    const int d = std::min(kSunDistanceBins - 1, static_cast<int>(Number(row[*distance]) / height));
    ++robot_samples[{bins.bin_of.at(time->Of(row)), d}];
    ++drawn;
  }
  if (drawn == 0) return Error{fmt::format("{}: no active robot to draw", path)};
  PlotFigure f;
  f.data = fmt::format("# {}_centre distance_centre robots robot_samples ({} active robot "
                       "samples; robots NaN: none)\n", time->minutes ? "minutes" : "step", drawn);
  f.data += DensityGrid(bins, height, robot_samples);
  f.setup = fmt::format(
      "set xlabel {}\nset ylabel 'distance to the sun (px)'\n"
      "set title 'active robots by distance to the sun over time'\n"
      "set xrange [{}:{}]\nset yrange [0:{}]\nset cblabel 'robots (log scale)'\n"
      "set logscale cb\nset cbtics (0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, "
      "200, 500, 1000)\n"
      "set palette defined (0 '#fde725', 0.35 '#5ec962', 0.6 '#21918c', 0.8 '#3b528b', "
      "1 '#440154')\nunset key\nunset grid\n",
      Quoted(time->Label()), bins.start.front(), bins.start.back(), far > 0 ? far : 1.0);
  f.plot = "plot data using 1:2:3 with image\n";  // NaN, an empty bin, is left blank
  return f;
}

Result<PlotFigure> WeightsFigure(const CsvTable& t, const std::string& path) {
  Result<std::size_t> generation = NeedColumn(t, path, kWeightsKind, "generation");
  if (!generation) return Error{generation.error()};
  Result<std::size_t> genome = NeedColumn(t, path, kWeightsKind, "genome");
  if (!genome) return Error{genome.error()};
  if (*genome + 1 >= t.header.size()) {
    return Error{fmt::format("{}: --kind weights: no weight column after genome", path)};
  }
  PlotFigure f;
  std::string plot = "plot ";
  const std::size_t weights = t.header.size() - *genome - 1;
  double last_generation = 0;
  for (std::size_t k = 0; k < weights; ++k) {
    const std::size_t w = *genome + 1 + k;
    std::map<double, std::vector<double>> by_generation;
    f.data += fmt::format("# {}: generation value ({} rows)\n", t.header[w], t.rows.size());
    for (const auto& row : t.rows) {
      f.data += fmt::format("{} {}\n", row[*generation], row[w]);
      by_generation[Number(row[*generation])].push_back(Number(row[w]));
    }
    f.data += fmt::format("\n\n# {}: generation median\n", t.header[w]);
    for (auto& [g, values] : by_generation) {
      f.data += fmt::format("{} {}\n", g, Quantile(values, 0.5));
    }
    f.data += "\n\n";
    last_generation = std::max(last_generation, by_generation.rbegin()->first);
    // Side by side within a generation, so that the weights' points do not hide each other.
    const double shift = (static_cast<double>(k) - (weights - 1) / 2.0) * 0.6 / weights;
    plot += fmt::format("{}data index {} using ($1+{}):2 with points pt 7 ps 0.3 lc {} "
                        "notitle, \\\n"
                        "     data index {} using ($1+{}):2 with lines lw 2 lc {} title {}",
                        k == 0 ? "" : ", \\\n     ", 2 * k, shift, k + 1, 2 * k + 1, shift, k + 1,
                        Quoted(t.header[w] + " (median)"));
  }
  f.setup = fmt::format(
      "set xlabel 'generation'\nset ylabel 'weight'\nset key tmargin center horizontal\n"
      "set xrange [-0.5:{}]\nset xtics {}\n"
      "set title 'weights per robot and generation (points), median across robots (lines)'\n",
      last_generation + 0.5, std::max(1.0, std::ceil(last_generation / 10)));
  f.plot = plot + "\n";
  return f;
}

}  // namespace

bool IsTrackKind(const std::string& kind) {
  return kind == kActiveKind || kind == kSunDistanceKind || kind == kWeightsKind;
}

Result<PlotFigure> TrackFigure(const CsvTable& table, const std::string& path,
                               const PlotOptions& options) {
  if (!options.y.empty() || !options.x.empty() || !options.group.empty()) {
    return Error{fmt::format("--kind {}: takes no --y, --x or --group", options.kind)};
  }
  if (table.rows.empty()) return Error{fmt::format("{}: no row to draw", path)};
  if (options.kind == kActiveKind) return ActiveFigure(table, path);
  if (options.kind == kSunDistanceKind) return SunDistanceFigure(table, path);
  return WeightsFigure(table, path);
}

}  // namespace medea
