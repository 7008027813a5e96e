// `medea view` and `medea frame`: thin wrappers over replay/view.h and replay/frame_svg.h that
// write the page or the still and print what was written. Exit codes: 0 written, 1 the re-run
// diverged from the log (verify's message; nothing written), 2 bad input (nothing written).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace medea {

struct ViewCommandOptions {
  std::string log_path;
  std::string out;  // default: view.html beside the log
  std::optional<std::uint32_t> from_generation;
  std::optional<std::uint32_t> to_generation;
  std::optional<std::uint32_t> every;
  bool progress = false;  // a status line on err (when it is a terminal)
};
int ViewCommand(const ViewCommandOptions& options, std::ostream& out, std::ostream& err);

struct FrameCommandOptions {
  std::string log_path;
  std::int64_t at_step = 0;
  std::string out;
  std::string colour = "state";
};
int FrameCommand(const FrameCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
