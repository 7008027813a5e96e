#include "engine/broadcast_filter.h"

#include <algorithm>
#include <cstdint>

namespace medea {

void BroadcastFilter::Configure(std::uint32_t robot_count) {
  robot_count_ = robot_count;
  whole_swarm_ = robot_count <= kWholeSwarm;
  slot_words_ = whole_swarm_ ? (std::size_t{robot_count} + 63) / 64 : kSharedSlots;
  // A larger swarm's line is one cache line; a whole swarm's lines are few, and stay in the cache.
  stride_ = whole_swarm_ ? 1 + slot_words_ : kLineWords;
  // Room to start the lines on a cache-line boundary.
  words_.assign(std::size_t{robot_count} * stride_ + kLineWords - 1, kEmpty);
  const auto address = reinterpret_cast<std::uintptr_t>(words_.data());
  const std::size_t skip = (64 - address % 64) % 64 / sizeof(std::uint64_t);
  first_ = words_.data() + skip;
  list_epoch_.assign(whole_swarm_ ? 0 : robot_count, 0);
  Reset();
}

void BroadcastFilter::Reset() {
  for (RobotId r = 0; r < robot_count_; ++r) ClearLine(Line(r), kNoGenome);
}

void BroadcastFilter::ClearLine(std::uint64_t* line, GenomeId genome) {
  line[0] = genome;
  std::fill(line + 1, line + 1 + slot_words_, whole_swarm_ ? 0 : kEmpty);
}

void BroadcastFilter::ForgetReceiver(RobotId r) {
  const std::uint64_t keep = ~Bit(r);
  for (std::uint64_t* word = first_ + 1 + r / 64; word < first_ + robot_count_ * stride_;
       word += stride_) {
    *word &= keep;
  }
}

void BroadcastFilter::Record(RobotId sender, GenomeId genome, RobotId receiver) {
  std::uint64_t* line = Line(sender);
  if (line[0] != genome) ClearLine(line, genome);
  if (whole_swarm_) {
    line[1 + receiver / 64] |= Bit(receiver);
    return;
  }
  std::uint64_t* slots = line + 1;
  std::uint64_t* slot = nullptr;
  for (std::size_t s = 0; s < kSharedSlots; ++s) {
    if (slots[s] >> 32 == receiver) {
      slot = slots + s;  // its earlier record, maybe of an earlier epoch
      break;
    }
    if (slot == nullptr && slots[s] == kEmpty) slot = slots + s;
  }
  if (slot == nullptr) slot = slots + receiver % kSharedSlots;
  *slot = Key(receiver);
}

}  // namespace medea
