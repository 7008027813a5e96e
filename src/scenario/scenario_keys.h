// The numeric keys of a scenario file, the values each accepts and their units: the one table
// that the parser checks values against and that docs/scenario_format.md documents. Tests walk
// it to run every key at its bounds, so a key added here is tried at its bounds without a new
// test.
//
// Every bound is finite: a value without a natural limit (a length, an energy, a sigma) is
// capped well beyond any meaningful experiment, so that the engine's arithmetic (times in
// int64 units, cell counts, casts to integers) never overflows on a value the parser accepts.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace medea {

enum class KeyType {
  kNumber,   // a finite double (TOML float or integer)
  kInteger,  // a TOML integer stored as uint32
  kStep,     // a TOML integer stored as uint64 (a step number)
};

struct NumericKey {
  std::string_view path;  // dotted, e.g. "robots.radius"; obstacles: "world.obstacle.thickness"
  KeyType type = KeyType::kNumber;
  double min = 0;         // integers' bounds are below 2^53, so exact as doubles
  bool min_inclusive = true;
  double max = 0;
  bool max_inclusive = true;
  // What a value counts: "px", "steps", "robots", "px/step", "per minute", "s", ...; empty for
  // a pure number (a sigma, a probability, a factor). Axis labels and the docs show it.
  std::string_view unit;

  bool Contains(double x) const;
  // How an error states the range: "a number in (0, 180]", "an integer >= 1".
  std::string Expected() const;
  // The smallest and largest accepted values (a step inside an exclusive bound).
  double Lowest() const;
  double Highest() const;
};

// Every numeric key of a scenario, in the order of docs/scenario_format.md.
std::span<const NumericKey> ScenarioNumericKeys();

// The entry of `path`, or null when no numeric key has that path.
const NumericKey* FindNumericKey(std::string_view path);

// The entry of `path`; a path missing from the table is a programming error (std::logic_error),
// so that the parser cannot read a numeric key the table does not bound.
const NumericKey& NumericKeyOf(std::string_view path);

}  // namespace medea
