#include "engine/broadcast_filter.h"

#include <algorithm>
#include <cstdint>

namespace medea {

void BroadcastFilter::Configure(std::uint32_t robot_count) {
  slots_ = robot_count <= kWholeSwarm ? std::max<std::uint32_t>(robot_count, 1) : 7;
  stride_ = (1 + slots_ + kLineWords - 1) / kLineWords * kLineWords;
  // Room to start the lines on a cache-line boundary.
  words_.assign(std::size_t{robot_count} * stride_ + kLineWords - 1, kEmpty);
  const auto address = reinterpret_cast<std::uintptr_t>(words_.data());
  const std::size_t skip = (64 - address % 64) % 64 / sizeof(std::uint64_t);
  first_ = words_.data() + skip;
  list_epoch_.assign(robot_count, 0);
  Reset();
}

void BroadcastFilter::Reset() {
  for (RobotId r = 0; r < list_epoch_.size(); ++r) ClearLine(Line(r), kNoGenome);
}

void BroadcastFilter::ClearLine(std::uint64_t* line, GenomeId genome) {
  line[0] = genome;
  std::fill(line + 1, line + 1 + slots_, kEmpty);
}

void BroadcastFilter::Record(RobotId sender, GenomeId genome, RobotId receiver) {
  std::uint64_t* line = Line(sender);
  if (line[0] != genome) ClearLine(line, genome);
  line[1 + receiver % slots_] = Key(receiver);
}

}  // namespace medea
