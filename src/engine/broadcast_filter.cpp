#include "engine/broadcast_filter.h"

#include <algorithm>

namespace medea {

void BroadcastFilter::Configure(std::uint32_t robot_count) {
  lines_.assign(robot_count, Line{});
  list_epoch_.assign(robot_count, 0);
  Reset();
}

void BroadcastFilter::Reset() {
  for (Line& line : lines_) {
    line.genome = kNoGenome;
    std::fill(std::begin(line.slots), std::end(line.slots), kEmpty);
  }
}

void BroadcastFilter::Record(RobotId sender, GenomeId genome, RobotId receiver) {
  Line& line = lines_[sender];
  if (line.genome != genome) {
    line.genome = genome;
    std::fill(std::begin(line.slots), std::end(line.slots), kEmpty);
  }
  line.slots[receiver % kSlots] = Key(receiver);
}

}  // namespace medea
