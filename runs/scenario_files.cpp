#include "runs/scenario_files.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario/scenario_parse.h"

namespace medea {

// Scenario, map and sweep files are a few KB; anything this large is not one.
constexpr std::uintmax_t kMaxTextFileBytes = 16u << 20;

Result<std::string> ReadTextFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Error{path + ": is a directory, not a file"};
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    return Error{path + ": not a regular file"};
  }
  if (std::filesystem::file_size(path, ec) > kMaxTextFileBytes && !ec) {
    return Error{path + ": larger than " + std::to_string(kMaxTextFileBytes >> 20) +
                 " MiB: not a scenario file"};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open: " + std::strerror(errno)};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{path + ": read error"};
  return text.str();
}

Result<ScenarioSpec> LoadScenarioFile(const std::string& path,
                                      const std::vector<std::string>& overrides) {
  Result<std::string> text = ReadTextFile(path);
  if (!text) return Error{text.error()};
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  ScenarioSource source;
  source.text = text.value();
  source.name = path;
  source.overrides = overrides;
  source.load_file = [folder](const std::string& relative) {
    return ReadTextFile((folder / relative).string());
  };
  return ParseScenario(source);
}

}  // namespace medea
