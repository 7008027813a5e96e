// The stable text form of events and log headers: what `medea dump` prints and golden files hold
// (docs/replay.md). One event per line, exact (doubles in shortest round-trip form, every weight
// listed, ids in full), so two dumps are equal exactly when the events are.
//
// Grammar of an event line: `t=<time> <kind>` then ` <field>=<value>` for every field of the
// event struct (events/event.h) in declaration order, with the struct's field names. Values:
// integers in decimal; kNoGenome as `none`; doubles as fmt "{}" (shortest round trip: `0.1`,
// `-0`, `1e+300`, `inf`, `nan`); enums by lower-case name; digests as 0x + 16 hex digits;
// weights as `[w0,w1,...]`. Changing this form is changing every golden file: add fields at the
// end of their line only.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "events/event.h"
#include "events/log_format.h"

namespace medea {

// One line, no trailing newline.
std::string FormatEvent(const Event& event);

// `# key: value` lines, each ending in a newline; the scenario text follows as `#   ` lines.
// The provenance line appears only when provenance is not empty.
std::string FormatHeader(const LogHeader& header);

// The lower-case names of the events' enums, as the text form writes them.
std::string_view BirthCauseName(BirthCause cause);          // initial, selection, ...
std::string_view SelectionKindName(SelectionKind kind);
std::string_view EvaluationRoleName(EvaluationRole role);     // random, kin_tournament
std::string_view EnvironmentChangeKindName(EnvironmentChangeKind kind);  // sun_move, ...

// The variant index of the kind named as EventKindName names it ("birth", ...), if any.
std::optional<int> EventKindFromName(std::string_view name);

}  // namespace medea
