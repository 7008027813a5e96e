#include "cli/track_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <ostream>

#include "cli/file_output.h"
#include "replay/track.h"
#include "replay/track_csv.h"
#include "replay/verify.h"

namespace medea {
namespace {

constexpr char kTables[] = "--active, --sun-distance, --weights IN->OUT or --restarts";

// The one table asked for, or an error naming the choices.
Result<TrackRequest> RequestOf(const TrackCommandOptions& options) {
  const int tables = (options.active ? 1 : 0) + (options.sun_distance ? 1 : 0) +
                     (options.weights.empty() ? 0 : 1) + (options.restarts ? 1 : 0);
  if (tables == 0) return Error{fmt::format("expected one of {}", kTables)};
  if (tables > 1) return Error{fmt::format("one table at a time: {}", kTables)};
  if (options.every && !options.sun_distance) {
    return Error{"--every: only with --sun-distance"};
  }
  TrackRequest request;
  request.active = options.active;
  request.sun_distance = options.sun_distance;
  request.every = options.every.value_or(kDefaultTrackEvery);
  request.weights = options.weights;
  request.restarts = options.restarts;
  return request;
}

std::string CsvOf(const TrackRequest& request, const TrackReport& report) {
  if (request.active) return ActiveCsv(report);
  if (request.sun_distance) return SunDistanceCsv(report);
  if (!request.weights.empty()) return WeightsCsv(report);
  return RestartsCsv(report);
}

}  // namespace

int TrackCommand(const TrackCommandOptions& options, std::ostream& out, std::ostream& err) {
  Result<TrackRequest> request = RequestOf(options);
  if (!request) {
    fmt::print(err, "medea track: {}\n", request.error());
    return 2;
  }
  Result<TrackReport> report = RunTrack(options.log_path, *request);
  if (!report) {
    fmt::print(err, "medea track: {}\n", report.error());
    return 2;
  }
  const SamplerOutcome& rerun = report->rerun;
  if (rerun.divergence) {
    fmt::print(err, "medea track: {}: DIVERGES from the re-run (seed {}) after {} identical "
               "events\n", options.log_path, rerun.header.seed, rerun.events_matched);
    err << FormatDivergence(*rerun.divergence, "log", "re-run");
    return 1;
  }
  if (rerun.log_status.end == LogEnd::kTruncated) {
    fmt::print(err, "medea track: {}: note: the log is truncated at offset {} ({}); the table "
               "stops there\n", options.log_path, rerun.log_status.offset,
               rerun.log_status.message);
  }
  const std::string csv = CsvOf(*request, *report);
  if (options.out.empty()) {
    out << csv;
    return 0;
  }
  if (!WriteFileWhole(options.out, csv, "track", err)) return 1;
  const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  fmt::print(out, "wrote {} ({} rows)\n", options.out, rows);
  return 0;
}

}  // namespace medea
