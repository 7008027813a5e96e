// CellSet: a set of 64-bit cell indices (the cells one robot visited in its lifetime), held in an
// open-addressing hash table with linear probing. Its size follows what it holds (at most one
// new cell per step), never the arena: the table doubles when three quarters full and keeps its
// capacity when cleared, so a robot's next lifetime reuses it without allocating.
//
// The slot order depends on the insertion history and the capacity, so nothing that must be
// deterministic across a snapshot reads it: the digest combines the cells order-free
// (OrderFreeHash) and snapshots write them sorted (Sorted).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace medea {

class CellSet {
 public:
  // Adds cell; true if it was not in the set. REQUIRES: cell != kEmpty.
  bool Insert(std::uint64_t cell) {
    if (4 * (std::size_t{size_} + 1) > 3 * slots_.size()) Grow();
    for (std::size_t i = Home(cell);; i = (i + 1) & mask_) {
      std::uint64_t& slot = slots_[i];
      if (slot == cell) return false;
      if (slot == kEmpty) {
        slot = cell;
        ++size_;
        return true;
      }
    }
  }
  bool Contains(std::uint64_t cell) const;
  // Asks the memory for the slot where Insert(cell) starts probing.
  void Prefetch(std::uint64_t cell) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[Home(cell)]);
  }
  std::uint32_t size() const { return size_; }
  std::size_t capacity() const { return slots_.size(); }
  void Clear();  // empties the set, keeping its capacity

  // The cells in ascending order.
  std::vector<std::uint64_t> Sorted() const;
  // A digest of the set that does not depend on insertion order: the wrapping sum of a
  // bijective mix of each cell, so sets that differ in one cell always differ.
  std::uint64_t OrderFreeHash() const;

  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

 private:
  // Fibonacci hashing: the top bits of cell x 2^64/phi spread neighbouring cells apart.
  std::size_t Home(std::uint64_t cell) const {
    return static_cast<std::size_t>((cell * 0x9E3779B97F4A7C15ULL) >> shift_);
  }
  void Grow();

  std::vector<std::uint64_t> slots_;  // a power of two of them, kEmpty where free
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::uint32_t size_ = 0;
};

}  // namespace medea
