// The colours of `medea plot`'s lines: the same value of a column gets the same colour in every
// figure. A value's colour is picked by a hash of "COLUMN=VALUE" among eight colours that stay
// apart for colour-blind readers (Okabe and Ito's without their sky blue and
// yellow, with Tol's wine and a grey); when two values
// of one table would share a colour, the later one in sort order takes the next free one. The
// values are those of the whole table (before --where and --facet), so that the panels and the
// filtered figures of one sweep agree.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace medea {

inline constexpr int kPaletteSize = 8;

// "#rrggbb" for each of `levels` (the distinct values of `column`, sorted).
std::map<std::string, std::string> LevelColours(const std::string& column,
                                                const std::vector<std::string>& levels);

}  // namespace medea
