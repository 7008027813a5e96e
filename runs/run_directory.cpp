#include "runs/run_directory.h"

#include <filesystem>
#include <memory>

#include "events/log_reader.h"

namespace medea {

bool RunIsComplete(const std::string& run_dir) {
  const std::filesystem::path dir(run_dir);
  std::error_code ec;
  if (!std::filesystem::exists(dir / kRunOutcomeName, ec)) return false;
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open((dir / kRunLogName).string());
  if (!reader) return false;
  FrameInfo info;
  while ((*reader)->SkipFrame(&info)) {
  }
  return (*reader)->status().end == LogEnd::kComplete;
}

}  // namespace medea
