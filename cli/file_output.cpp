#include "cli/file_output.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>
#include <fstream>

namespace medea {

bool WriteFileWhole(const std::string& path, std::string_view text, std::string_view command,
                    std::ostream& err) {
  const std::string temporary = path + ".partial";
  std::error_code error;
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file.write(text.data(), static_cast<std::streamsize>(text.size()));
    file.close();
    if (file) std::filesystem::rename(temporary, path, error);
    if (!file || error) {
      std::filesystem::remove(temporary, error);
      fmt::print(err, "medea {}: cannot write {}\n", command, path);
      return false;
    }
  }
  return true;
}

}  // namespace medea
