// `medea track LOG`: one of the tables of replay/track.h (active robots per step, distances to
// the sun, chosen weights per generation, restarts) as CSV, to --out or stdout. Exit codes:
// 0 done, 1 the re-run diverged from the log or the CSV cannot be written, 2 bad input.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace medea {

struct TrackCommandOptions {
  std::string log_path;
  bool active = false;
  bool sun_distance = false;
  std::optional<std::uint32_t> every;  // only with sun_distance
  std::vector<std::string> weights;    // "IN->OUT", in order
  bool restarts = false;
  std::string out;  // the CSV; empty: stdout
};
int TrackCommand(const TrackCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
