#include "engine/broadcast_filter.h"

#include <algorithm>
#include <cstdint>

namespace medea {

void BroadcastFilter::Configure(std::uint32_t robot_count) {
  robot_count_ = robot_count;
  whole_swarm_ = robot_count <= kWholeSwarm;
  slot_words_ = whole_swarm_ ? (std::size_t{robot_count} + 63) / 64 : kSharedSlots;
  static_assert((kWholeSwarm + 63) / 64 < kLineWords, "a whole swarm's bits fit in a line");
  lines_.assign(robot_count, SenderLine{});
  list_epoch_.assign(whole_swarm_ ? 0 : robot_count, 0);
  Reset();
}

void BroadcastFilter::Reset() {
  for (RobotId r = 0; r < robot_count_; ++r) ClearLine(Line(r), kNoGenome);
}

void BroadcastFilter::Reorder(const RowPermutation& rows, std::span<const std::uint32_t> row_now) {
  if (whole_swarm_) {
    Reset();
    return;
  }
  rows.Apply(&lines_);
  rows.Apply(&list_epoch_);
  for (SenderLine& line : lines_) {
    for (std::size_t s = 1; s <= kSharedSlots; ++s) {
      std::uint64_t& slot = line.words[s];
      if (slot != kEmpty) slot = std::uint64_t{row_now[slot >> 32]} << 32 | (slot & 0xFFFFFFFF);
    }
  }
}

void BroadcastFilter::ClearLine(std::uint64_t* line, GenomeId genome) {
  line[0] = genome;
  std::fill(line + 1, line + 1 + slot_words_, whole_swarm_ ? 0 : kEmpty);
}

void BroadcastFilter::ForgetReceiver(RobotId r) {
  const std::uint64_t keep = ~Bit(r);
  for (SenderLine& line : lines_) line.words[1 + r / 64] &= keep;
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
