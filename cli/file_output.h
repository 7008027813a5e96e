// Writing a command's output file whole: through a temporary file renamed into place, so that a
// failure never leaves a file that looks complete.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>

namespace medea {

// Writes `text` to `path`; on failure prints "medea COMMAND: cannot write PATH" on err, leaves
// no file behind and returns false.
bool WriteFileWhole(const std::string& path, std::string_view text, std::string_view command,
                    std::ostream& err);

}  // namespace medea
