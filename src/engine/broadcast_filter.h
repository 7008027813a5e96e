// BroadcastFilter: the receivers a sender's broadcast cannot change, remembered on the sender's
// side, so that a broadcast skips them without reading their genome lists.
//
// Why on the sender's side: most receivers of a broadcast already hold the sender's genome, and
// asking each of them means reading a list somewhere in memory per receiver; in a large swarm
// those reads miss the cache and cost more than the rest of the broadcast. A sender's records sit
// together in a line of its own.
//
// Receive changes nothing at a receiver whose list already holds the sender's genome or is full,
// and that stays so until the list is cleared. A record says so for a receiver, kept for the
// genome the sender carries, and none is ever wrong: it counts only while the sender carries that
// genome and the receiver's list has not been cleared since.
//
// A swarm of up to kWholeSwarm robots gets a bit per receiver in each sender's line, so that its
// dense clusters, where a sender has dozens of such receivers, lose no record; a cleared list
// clears its robot's bit in every line (a few words per sender, once a lifetime). A larger swarm
// gets 7 slots per sender, one cache line with the genome, each slot a (receiver, list epoch)
// pair, where the epoch counts the clears of the receiver's list. A record goes into the slot of
// the receiver's earlier record, else the first empty slot, else the slot its id maps to, so
// that a sender's few receivers never evict one another until it has met more than 7. A record
// can be evicted (the receiver is then judged by its list: slower, same result), and one of an
// earlier epoch no longer counts. (A genome lives one lifetime, and a list is cleared once
// a lifetime, so the 32-bit epoch cannot wrap around within a record's life.)
//
// Not model state: a speed cache, empty after Configure or Reset, with the same decisions
// either way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/ids.h"
#include "engine/prefetch_line.h"
#include "engine/storage_order.h"

namespace medea {

class BroadcastFilter {
 public:
  BroadcastFilter() = default;
  void Configure(std::uint32_t robot_count);
  void Reset();  // forgets every record
  // The rows moved (RowPermutation): the lines move with their senders' rows and the records
  // name their receivers' new rows (row_now[old row]). A whole swarm's bits are forgotten instead:
  // its lines are few, and its rows are not sorted but in tests.
  void Reorder(const RowPermutation& rows, std::span<const std::uint32_t> row_now);

  // r's list was cleared: records of r stop counting.
  void ListCleared(RobotId r) {
    if (whole_swarm_) {
      ForgetReceiver(r);
    } else {
      ++list_epoch_[r];
    }
  }

  // True only if a broadcast of genome by sender changes nothing at receiver.
  bool Settled(RobotId sender, GenomeId genome, RobotId receiver) const {
    const std::uint64_t* line = Line(sender);
    if (line[0] != genome) return false;
    if (whole_swarm_) return (line[1 + receiver / 64] & Bit(receiver)) != 0;
    const std::uint64_t key = Key(receiver);
    bool found = false;
    for (std::size_t s = 1; s <= kSharedSlots; ++s) found |= line[s] == key;
    return found;
  }
  // Asks the memory for sender's records, for Settled and Record soon after.
  void PrefetchSender(RobotId sender) const { PrefetchLine(Line(sender)); }
  // Asks the memory for what Settled reads of receiver's.
  void PrefetchKey(RobotId receiver) const {
    if (!whole_swarm_) PrefetchLine(&list_epoch_[receiver]);
  }
  // Receive found that genome from sender changes nothing at receiver until its list is cleared.
  void Record(RobotId sender, GenomeId genome, RobotId receiver);

  // Heap bytes held, counting capacity.
  std::size_t bytes() const {
    return lines_.capacity() * sizeof(SenderLine) +
           list_epoch_.capacity() * sizeof(std::uint32_t);
  }

  static constexpr std::uint32_t kWholeSwarm = 128;

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // no robot has id 2^32 - 1
  static constexpr std::size_t kLineWords = 8;                // 64 bytes
  static constexpr std::uint32_t kSharedSlots = 7;            // a larger swarm's, per sender

  // A sender's line: its genome (kNoGenome: no records), then in a whole swarm a bit per
  // receiver, or else kSharedSlots slots of receiver << 32 | its list epoch, or kEmpty. One
  // cache line, on a line's boundary.
  struct alignas(64) SenderLine {
    std::uint64_t words[kLineWords];
  };
  static_assert(sizeof(SenderLine) == 64);
  const std::uint64_t* Line(RobotId sender) const { return lines_[sender].words; }
  std::uint64_t* Line(RobotId sender) { return lines_[sender].words; }
  void ClearLine(std::uint64_t* line, GenomeId genome);
  void ForgetReceiver(RobotId r);  // clears r's bit in every line of a whole swarm

  static std::uint64_t Bit(RobotId receiver) { return std::uint64_t{1} << (receiver % 64); }

  std::uint64_t Key(RobotId receiver) const {
    return std::uint64_t{receiver} << 32 | list_epoch_[receiver];
  }

  bool whole_swarm_ = true;
  std::uint32_t robot_count_ = 0;
  std::size_t slot_words_ = 0;  // the words of a line after its genome
  std::vector<SenderLine> lines_;
  std::vector<std::uint32_t> list_epoch_;  // a larger swarm's only
};

}  // namespace medea
