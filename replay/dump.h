// `medea dump`: a log as stable text, one event per line (replay/event_text.h), optionally
// filtered by kind and time; what golden files hold (docs/replay.md).
#pragma once

#include <bitset>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "common/result.h"
#include "events/event.h"
#include "events/log_reader.h"

namespace medea {

using EventKindSet = std::bitset<kEventKindCount>;

// "birth,reception" -> those kinds. An unknown name is an error that lists the valid ones.
Result<EventKindSet> ParseEventKinds(std::string_view list);

struct DumpOptions {
  EventKindSet kinds = EventKindSet().set();  // which kinds to print (default: all)
  std::optional<Time> from;                   // print events with time >= from
  std::optional<Time> to;                     // ... and time <= to
  bool header = false;                        // start with the header as `#` lines
};

// Writes the selected events of the log at `path` to `out`, one line each. Frames wholly
// outside [from, to] are stepped over without being decompressed. Fails only when the log cannot
// be opened; otherwise returns how reading ended (end == kNotYet when it stopped at `to`).
Result<LogStatus> DumpLog(const std::string& path, const DumpOptions& options, std::ostream& out);

}  // namespace medea
