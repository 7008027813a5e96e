// GenomeStore: the weights of every genome a robot carries or a genome list refers to, each kept
// once.
//
// A genome's weights never change once it is born, so the robot that carries it and every list
// that received it refer to one copy instead of holding their own. The robot holds one
// reference to its current weights and one to its previous genome's, and each list entry holds
// one more. A slot is freed when its last reference goes and is reused by the next Add (last
// freed, first reused), so the store holds at most two slots per robot plus one per distinct
// genome that lists still refer to and no robot carries any more. Which slot a genome gets changes nothing a run
// computes: slots never reach the log, the digest or a snapshot.
//
// The weights live in blocks of kBlockSlots slots that never move: the store grows a block at a
// time, without copying what it holds (a single vector that doubled would hold its old and new
// storage at once while copying, and up to twice the slots it needs after), and a slot's
// weights stay where they are while the slot lives, until Renumber moves every slot at once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace medea {

using GenomeSlot = std::uint32_t;
inline constexpr GenomeSlot kNoSlot = ~GenomeSlot{0};

class GenomeStore {
 public:
  // REQUIRES: weight_count > 0. Drops every slot.
  void Configure(std::uint32_t weight_count);

  // Copies weights into a free slot, which the caller holds one reference to.
  // REQUIRES: weights.size() == weight_count.
  GenomeSlot Add(std::span<const double> weights);
  // A free slot whose weights the caller, holding its one reference, writes through Fill before
  // anything else reads it.
  GenomeSlot AddBlank();
  std::span<double> Fill(GenomeSlot slot) { return {At(slot), weight_count_}; }
  void Retain(GenomeSlot slot);
  // Drops one reference; the slot is free once none is left.
  void Release(GenomeSlot slot);

  // Valid while the slot holds a reference.
  std::span<const double> Weights(GenomeSlot slot) const {
    return {At(slot), weight_count_};
  }
  std::uint32_t References(GenomeSlot slot) const { return references_[slot]; }

  // Moves the weights in place so that the slots named in `first` come first, in that order
  // (each at its first mention), then the other live slots in their order, then the free ones.
  // Returns the new number of every old slot: every holder of a reference must renumber its own.
  // For the reads that follow rows (engine/storage_order.h): a robot's weights then sit near
  // its neighbours' in memory.
  std::vector<GenomeSlot> Renumber(std::span<const GenomeSlot> first);

  std::uint32_t weight_count() const { return weight_count_; }
  std::size_t live() const { return references_.size() - free_.size(); }
  std::size_t slots() const { return references_.size(); }
  // Heap bytes held, counting reserved capacity.
  std::size_t bytes() const;

  static constexpr GenomeSlot kBlockSlots = 32;

 private:
  // Where slot's weights start.
  double* At(GenomeSlot slot) const {
    return blocks_[slot / kBlockSlots].get() + std::size_t{slot % kBlockSlots} * weight_count_;
  }

  std::uint32_t weight_count_ = 0;
  // Slot s at [(s % kBlockSlots) * weight_count_ ..] of block s / kBlockSlots.
  std::vector<std::unique_ptr<double[]>> blocks_;
  std::vector<std::uint32_t> references_;   // 0 for a free slot
  std::vector<GenomeSlot> free_;            // free slots, the last freed at the back
};

}  // namespace medea
