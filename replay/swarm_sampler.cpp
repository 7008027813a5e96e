#include "replay/swarm_sampler.h"

#include <fmt/format.h>

#include <algorithm>

#include "replay/rerun.h"

namespace medea {

Result<SamplerOutcome> RerunAndSample(const std::string& log_path, const MomentChooser& setup,
                                      const SampleCallback& sample, EventSink* observer) {
  Result<std::unique_ptr<LogRerun>> opened = LogRerun::Open(log_path, {});
  if (!opened) return Error{opened.error()};
  LogRerun& rerun = **opened;
  Result<std::vector<Time>> chosen = setup(rerun.world(), rerun.header());
  if (!chosen) return Error{fmt::format("{}: {}", log_path, chosen.error())};
  std::vector<Time> moments = std::move(chosen.value());
  std::sort(moments.begin(), moments.end());
  moments.erase(std::unique(moments.begin(), moments.end()), moments.end());
  // A branch's log starts from the state after every event of its branch point: the moments up
  // to that point are the parent's to sample.
  const Time first = rerun.header().is_branch() ? rerun.header().branch_time : -1;
  moments.erase(moments.begin(), std::upper_bound(moments.begin(), moments.end(), first));
  Result<Ok> started = rerun.Start(observer);
  if (!started) return Error{started.error()};

  SamplerOutcome outcome;
  outcome.header = rerun.header();
  const Time end = rerun.world().end_time();
  for (Time t : moments) {
    rerun.RunUntil(std::min(t, end));
    if (rerun.stopped()) break;
    sample(t, rerun.simulation());
    ++outcome.moments_sampled;
  }
  if (!rerun.stopped()) {
    rerun.RunUntil(end + 1);
    if (!rerun.stopped()) rerun.Finish();
  }
  outcome.events_matched = rerun.finder().events_matched();
  outcome.divergence = rerun.finder().divergence();
  outcome.log_status = rerun.log_status();
  if (!outcome.divergence && outcome.log_status.end == LogEnd::kCorrupt) {
    return Error{fmt::format("{}: the log is corrupt at offset {}: {}", log_path,
                             outcome.log_status.offset, outcome.log_status.message)};
  }
  return outcome;
}

}  // namespace medea
