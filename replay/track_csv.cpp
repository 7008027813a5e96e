#include "replay/track_csv.h"

#include <fmt/format.h>

namespace medea {
namespace {

// "step" or "step,seconds", and the matching fields of one time.
struct StepColumns {
  double seconds_per_step = 0.0;

  std::string Header() const { return seconds_per_step > 0 ? "step,seconds" : "step"; }
  std::string Fields(Time time) const {
    const std::int64_t step = time / kStep;
    if (seconds_per_step <= 0) return fmt::format("{}", step);
    const double seconds = static_cast<double>(time) / kStep * seconds_per_step;
    return fmt::format("{},{:.6f}", step, seconds);
  }
};

Time StepTime(std::uint64_t step) { return StepsToTime(static_cast<std::int64_t>(step)); }

}  // namespace

std::string ActiveCsv(const TrackReport& report) {
  const StepColumns columns{report.seconds_per_step};
  std::string csv = columns.Header() + ",generation,active\n";
  for (const ActiveRow& row : report.active) {
    csv += fmt::format("{},{},{}\n", columns.Fields(StepTime(row.step)), row.generation,
                       row.active);
  }
  return csv;
}

std::string SunDistanceCsv(const TrackReport& report) {
  const StepColumns columns{report.seconds_per_step};
  std::string csv = "robot," + columns.Header() + ",distance,active\n";
  for (const SunDistanceRow& row : report.sun_distance) {
    csv += fmt::format("{},{},{:.6f},{}\n", row.robot, columns.Fields(StepTime(row.step)),
                       row.distance, row.active ? 1 : 0);
  }
  return csv;
}

std::string WeightsCsv(const TrackReport& report) {
  std::string csv = "robot,generation,genome";
  for (const std::string& name : report.weight_names) csv += "," + name;
  csv += "\n";
  for (const WeightRow& row : report.weights) {
    csv += fmt::format("{},{},{}", row.robot, row.generation, row.genome);
    for (double value : row.values) csv += fmt::format(",{}", value);
    csv += "\n";
  }
  return csv;
}

std::string RestartsCsv(const TrackReport& report) {
  const StepColumns columns{report.seconds_per_step};
  std::string csv = "robot," + columns.Header() + ",generation\n";
  for (const RestartRow& row : report.restarts) {
    csv += fmt::format("{},{},{}\n", row.robot, columns.Fields(row.time), row.generation);
  }
  return csv;
}

}  // namespace medea
