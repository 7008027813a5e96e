#include "cli/view_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <filesystem>
#include <ostream>

#include "cli/file_output.h"
#include "replay/frame_svg.h"
#include "replay/verify.h"
#include "replay/view.h"

namespace medea {
namespace {

std::string DefaultViewPath(const std::string& log_path) {
  const std::filesystem::path dir = std::filesystem::path(log_path).parent_path();
  return (dir / "view.html").string();
}

void PrintDivergence(std::string_view command, const std::string& log_path,
                     const LogHeader& header, const Divergence& divergence,
                     std::uint64_t events_matched, std::ostream& err) {
  fmt::print(err, "medea {}: {}: DIVERGES from the re-run (seed {}) after {} identical events\n",
             command, log_path, header.seed, events_matched);
  err << FormatDivergence(divergence, "log", "re-run");
}

}  // namespace

int ViewCommand(const ViewCommandOptions& options, std::ostream& out, std::ostream& err) {
  ViewOptions view;
  view.log_path = options.log_path;
  view.from_generation = options.from_generation;
  view.to_generation = options.to_generation;
  view.every = options.every;
  const auto start = std::chrono::steady_clock::now();
  ViewProgress progress;
  if (options.progress) {
    progress = [&err](Time now, Time end) {
      fmt::print(err, "\r\033[K[re-running: step {} of {}]", now / kStep, end / kStep);
      err.flush();
    };
  }
  Result<ViewResult> result = MakeView(view, progress);
  if (options.progress) err << "\r\033[K";
  if (!result) {
    fmt::print(err, "medea view: {}\n", result.error());
    return 2;
  }
  if (result->divergence) {
    PrintDivergence("view", options.log_path, result->header, *result->divergence,
                    result->events_matched, err);
    return 1;
  }
  const std::string path = options.out.empty() ? DefaultViewPath(options.log_path) : options.out;
  if (!WriteFileWhole(path, result->page, "view", err)) return 1;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result->log_status.end == LogEnd::kTruncated) {
    fmt::print(err, "medea view: {}: note: the log is truncated at offset {} ({}); the page shows "
               "its prefix\n", options.log_path, result->log_status.offset,
               result->log_status.message);
  }
  fmt::print(out, "wrote {} ({:.1f} MB): {} robots, {} frames, one every {} step{}{}, in {:.1f} s\n",
             path, result->size.total / 1e6, result->robots, result->frames, result->every,
             result->every == 1 ? "" : "s",
             result->every_was_chosen ? " (the finest that fits the 20 MB budget)" : "", seconds);
  return 0;
}

int FrameCommand(const FrameCommandOptions& options, std::ostream& out, std::ostream& err) {
  const std::optional<FrameColour> colour = ParseFrameColour(options.colour);
  if (!colour) {
    fmt::print(err, "medea frame: --colour: unknown colouring '{}' (expected state, lineage, "
               "sigma, energy, region or cluster)\n", options.colour);
    return 2;
  }
  FrameOptions frame;
  frame.log_path = options.log_path;
  frame.at_step = options.at_step;
  frame.colour = *colour;
  Result<FrameResult> result = MakeFrameSvg(frame);
  if (!result) {
    fmt::print(err, "medea frame: {}\n", result.error());
    return 2;
  }
  if (result->divergence) {
    err << "medea frame: " << options.log_path << ": the re-run diverges from the log:\n";
    err << FormatDivergence(*result->divergence, "log", "re-run");
    return 1;
  }
  if (!WriteFileWhole(options.out, result->svg, "frame", err)) return 1;
  fmt::print(out, "wrote {}: step {}, {} robots, coloured by {}\n", options.out, options.at_step,
             result->robots, options.colour);
  return 0;
}

}  // namespace medea
