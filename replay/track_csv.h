// The tables of `medea track` (replay/track.h) as CSV: a header line, then one line per row
// (docs/track.md lists the columns). When the scenario gives a step its physical duration
// (clock.seconds_per_step > 0), a `seconds` column follows `step`: the time the step began.
#pragma once

#include <string>

#include "replay/track.h"

namespace medea {

std::string ActiveCsv(const TrackReport& report);       // step,[seconds,]generation,active
std::string SunDistanceCsv(const TrackReport& report);  // robot,step,[seconds,]distance,active
std::string WeightsCsv(const TrackReport& report);      // robot,generation,genome,NAME...
std::string RestartsCsv(const TrackReport& report);     // robot,step,[seconds,]generation

}  // namespace medea
