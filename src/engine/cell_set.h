// CellSet: a set of 64-bit cell indices (the cells one robot visited in its lifetime), held in an
// open-addressing hash table with linear probing. Its size follows what it holds (at most one
// new cell per step), never the arena: the table doubles when three quarters full.
//
// A lifetime's cells lie near each other, so the table holds each as a 32-bit key, its distance
// from the first cell inserted since the last Clear (the base), which halves the bytes of the
// 64-bit cells. A cell more than about 2^31 from the base (a robot that travelled thousands of
// rows in one lifetime of a large arena) turns the set into a table of whole 64-bit cells for
// the rest of the lifetime. Either way the set holds the same cells.
//
// Clear keeps the table's room for the next lifetime, which visits about as many cells, but
// halves it when the lifetime used under a quarter of what the table can hold, so that a robot's
// table follows its recent lifetimes rather than its largest.
//
// The slot order depends on the insertion history, the base and the capacity, so nothing that
// must be deterministic across a snapshot reads it: the digest combines the cells order-free
// (OrderFreeHash) and snapshots write them sorted (Sorted), both from the absolute cells.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace medea {

class CellSet {
 public:
  // Adds cell; true if it was not in the set. REQUIRES: cell != kEmpty.
  bool Insert(std::uint64_t cell) {
    if (wide_) return InsertWide(cell);
    if (size_ == 0) base_ = cell - kBias;
    const std::uint64_t key = cell - base_;  // wraps: a cell below the base is a key below kBias
    if (key >= kEmptyKey) {
      MakeWide();
      return InsertWide(cell);
    }
    return InsertKey(static_cast<std::uint32_t>(key));
  }
  bool Contains(std::uint64_t cell) const;
  // Asks the memory for the slot where Insert(cell) starts probing.
  void Prefetch(std::uint64_t cell) const {
    if (wide_) {
      if (!wide_slots_.empty()) __builtin_prefetch(&wide_slots_[Home(cell)]);
    } else if (size_ > 0 && !keys_.empty() && cell - base_ < kEmptyKey) {
      __builtin_prefetch(&keys_[Home(cell - base_)]);
    }
  }
  std::uint32_t size() const { return size_; }
  // Slots in the table (of 4 bytes, or of 8 once wide).
  std::size_t capacity() const { return wide_ ? wide_slots_.size() : keys_.size(); }
  bool wide() const { return wide_; }
  // Empties the set for a new lifetime, keeping its capacity or halving it (see above).
  void Clear();

  // The cells in ascending order.
  std::vector<std::uint64_t> Sorted() const;
  // A digest of the set that does not depend on insertion order: the wrapping sum of a
  // bijective mix of each cell, so sets that differ in one cell always differ.
  std::uint64_t OrderFreeHash() const;
  // Heap bytes held, counting reserved capacity.
  std::size_t bytes() const {
    return keys_.capacity() * sizeof(std::uint32_t) +
           wide_slots_.capacity() * sizeof(std::uint64_t);
  }

  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

 private:
  static constexpr std::uint32_t kEmptyKey = ~std::uint32_t{0};
  // The base's key: cells from 2^31 below the base to 2^31 - 2 above it have 32-bit keys.
  static constexpr std::uint64_t kBias = std::uint64_t{1} << 31;

  // Fibonacci hashing: the top bits of x * 2^64/phi spread neighbouring cells apart.
  std::size_t Home(std::uint64_t x) const {
    return static_cast<std::size_t>((x * 0x9E3779B97F4A7C15ULL) >> shift_);
  }
  bool Crowded() const { return 4 * (std::size_t{size_} + 1) > 3 * capacity(); }
  bool InsertKey(std::uint32_t key) {
    if (Crowded()) GrowKeys();
    for (std::size_t i = Home(key);; i = (i + 1) & mask_) {
      std::uint32_t& slot = keys_[i];
      if (slot == key) return false;
      if (slot == kEmptyKey) {
        slot = key;
        ++size_;
        return true;
      }
    }
  }
  bool InsertWide(std::uint64_t cell);
  void GrowKeys();
  void MakeWide();  // moves every cell into a table of 64-bit cells of the same capacity
  void SetCapacity(std::size_t capacity);  // mask_ and shift_ for a power of two

  std::vector<std::uint32_t> keys_;        // a power of two of them, kEmptyKey where free
  std::vector<std::uint64_t> wide_slots_;  // when wide_: a power of two, kEmpty where free
  std::uint64_t base_ = 0;                 // the cell of key 0
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::uint32_t size_ = 0;
  bool wide_ = false;
};

}  // namespace medea
