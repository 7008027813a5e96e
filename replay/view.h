// `medea view`: re-runs a log, checking it as it goes, and makes its replay page.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "common/result.h"
#include "events/log_format.h"
#include "events/log_reader.h"
#include "replay/divergence.h"
#include "replay/view_page.h"

namespace medea {

struct ViewOptions {
  std::string log_path;
  std::optional<std::uint32_t> from_generation;  // default: 0
  std::optional<std::uint32_t> to_generation;    // default: the run's last
  std::optional<std::uint32_t> every;            // steps between frames; default: fit the budget
  std::size_t budget_bytes = 20'000'000;         // the page's size budget, for the default every
};

// Called about once a lifetime with the re-run's time and the time it runs to.
using ViewProgress = std::function<void(Time now, Time end)>;

struct ViewResult {
  LogHeader header;
  std::string page;            // empty when the re-run diverged
  std::uint32_t every = 1;     // steps between frames
  bool every_was_chosen = false;  // true when `every` was picked to fit the budget
  std::size_t frames = 0;
  std::uint32_t robots = 0;
  PageSize size;
  LogStatus log_status;        // how the log ended: complete or truncated (corrupt is an error)
  std::optional<Divergence> divergence;  // the re-run diverged from the log: no page
  std::uint64_t events_matched = 0;
};

// Errors: the log cannot be read (or is corrupt where the re-run reaches), its scenario does
// not rebuild, or the options do not fit the run (generations out of range, every = 0).
Result<ViewResult> MakeView(const ViewOptions& options, const ViewProgress& progress = {});

// The steps between frames that keep a page of `robots` x `steps` within `budget_bytes`,
// given the genomes it will hold (a conservative estimate: the page is checked after).
std::uint32_t ChooseFrameEvery(std::uint32_t robots, std::int64_t steps, std::uint64_t genomes,
                               std::uint32_t weight_count, bool energy, std::size_t budget_bytes);

}  // namespace medea
