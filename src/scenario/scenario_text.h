// The canonical text of a scenario: every field of the spec, in a fixed order, with doubles in
// shortest round-trip form and obstacles inline (no map file). It is what a log header stores,
// and ParseScenario(CanonicalScenarioText(s)) == s for every valid spec.
//
// The text is written by this file alone (no TOML library formatter), so its bytes, and so the
// hash in every log header, depend only on the spec and on this code. The grammar is the layout
// of docs/scenario_format.md: top-level `name`, then [world] (width, height, one
// [[world.obstacle]] per obstacle), [robots], [controller], [medea], [clock], [sun], [food],
// [energy], [pressure], [run], each with every key in the documented order, one blank line
// between tables, "\n" line ends. The exception: keys added after log format 1.0
// (energy.refill, energy.maturity_steps) appear only when they differ from their defaults, so
// that logs of scenarios that do not use them keep their bytes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "scenario/scenario_spec.h"

namespace medea {

std::string CanonicalScenarioText(const ScenarioSpec& spec);

// 64-bit FNV-1a of the canonical text, as stored in log headers.
std::uint64_t ScenarioTextHash(std::string_view canonical_text);

// The spellings of the enums in scenario files; the parser accepts exactly these.
std::string_view GenerationModeName(GenerationMode mode);
std::string_view SelectionMethodName(SelectionMethod method);
std::string_view AlgorithmKindName(AlgorithmKind kind);
std::string_view InputGroupName(InputGroup group);
std::string_view RegrowRuleName(RegrowRule rule);
std::string_view HarvestModeName(HarvestMode mode);
std::string_view DeathRuleName(DeathRule rule);
std::string_view RefillRuleName(RefillRule rule);

// A double as a TOML float: the shortest text that reads back as the same double, with ".0"
// added when it would otherwise read as an integer ("1024.0", "0.1", "1e+20"). Non-finite values
// are written as TOML's inf, -inf, nan (they never occur in a valid spec).
std::string TomlFloatText(double value);

// A TOML basic string: quoted, with backslash, quote and control characters escaped.
std::string TomlStringText(std::string_view text);

}  // namespace medea
