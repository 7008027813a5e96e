// CellSet: a set of the cells of one grid (the cells one robot visited in its lifetime), held in
// an open-addressing hash table with linear probing. Its size follows what it holds (at most one
// new cell per step), never the arena: the table grows by half when seven eighths full, in steps
// of 16 slots (not powers of two, which would leave up to half of it unused).
//
// A lifetime's cells lie near each other, so the table holds each as a short key relative to the
// first cell inserted since the last Clear (the origin), in the narrowest of three widths that
// holds every cell of the set:
//   2 bytes  the column and row offsets from the origin, each in [-128, 127] (a robot that stayed
//            within 512 px of where its lifetime began, on 4 px cells), but not both 127;
//   4 bytes  the row-major distance from the origin plus 2^31, for cells from 2^31 below the
//            origin to 2^31 - 2 above it;
//   8 bytes  the whole row-major cell.
// A cell that does not fit moves the set to the next width for the rest of the lifetime. Every
// width holds the same cells.
//
// Clear leaves the next lifetime room for half the cells of this one (if the table had more), and
// the table grows from there: all robots end their lifetimes at once, so the sum of the tables
// peaks then, with each table sized by its own lifetime and not by a larger one before it. A
// lifetime like the last grows its table twice, a rehash of a few hundred keys per lifetime.
//
// The slot order depends on the insertion history, the origin, the width and the capacity, so
// nothing that must be deterministic across a snapshot reads it: the digest combines the cells
// order-free (OrderFreeHash) and snapshots write them sorted (Sorted), both from the cells.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/prefetch_line.h"

namespace medea {

class CellSet {
 public:
  // columns: the grid's columns (a cell is row * columns + column). REQUIRES: columns >= 1.
  explicit CellSet(std::uint32_t columns = 1) : columns_(columns) {}
  CellSet(const CellSet&) = delete;
  CellSet& operator=(const CellSet&) = delete;
  CellSet(CellSet&& other) noexcept;
  CellSet& operator=(CellSet&& other) noexcept;
  ~CellSet() { Free(); }

  // Adds the cell at column x, row y; true if it was not in the set.
  bool Insert(std::uint32_t x, std::uint32_t y) {
    if (size_ == 0) {
      origin_x_ = x;
      origin_y_ = y;
    }
    if (width_ == 2) {
      const std::uint32_t key = ShortKey(x, y);
      if (key < kEmpty16) return InsertKey<std::uint16_t>(static_cast<std::uint16_t>(key));
    }
    return InsertSlow(Cell(x, y));
  }
  // The same for a row-major cell. REQUIRES: cell / columns < 2^32.
  bool Insert(std::uint64_t cell) {
    return Insert(static_cast<std::uint32_t>(cell % columns_),
                  static_cast<std::uint32_t>(cell / columns_));
  }
  bool Contains(std::uint64_t cell) const;
  // Asks the memory for the slot where Insert(x, y) starts probing.
  void Prefetch(std::uint32_t x, std::uint32_t y) const {
    if (size_ == 0) return;
    const std::uint64_t key = width_ == 2 ? ShortKey(x, y) : KeyOf(Cell(x, y));
    PrefetchLine(static_cast<const char*>(slots_) + Home(key) * width_);
  }
  // Asks the memory for the whole table, for a pass over every cell (Sorted, OrderFreeHash).
  void PrefetchTable() const { PrefetchBytes(slots_, capacity() * width_); }
  std::uint32_t size() const { return size_; }
  // Slots in the table.
  std::size_t capacity() const { return capacity_; }
  // Bytes per slot: 2, 4 or 8 (see above).
  int width() const { return width_; }
  bool wide() const { return width_ == 8; }
  // Empties the set for a new lifetime, keeping its capacity or cutting it (see above).
  void Clear();

  // The cells in ascending order.
  std::vector<std::uint64_t> Sorted() const;
  // A digest of the set that does not depend on insertion order: the wrapping sum of a
  // bijective mix of each cell, so sets that differ in one cell always differ.
  std::uint64_t OrderFreeHash() const;
  // Heap bytes held, counting reserved capacity.
  std::size_t bytes() const { return capacity() * width_; }

 private:
  static constexpr std::uint32_t kEmpty16 = 0xFFFF;
  static constexpr std::uint64_t kEmpty32 = 0xFFFFFFFF;
  static constexpr std::uint64_t kEmpty64 = ~std::uint64_t{0};
  // The origin's 4-byte key: cells from 2^31 below it to 2^31 - 2 above it have one.
  static constexpr std::uint64_t kBias = std::uint64_t{1} << 31;

  std::uint64_t Cell(std::uint32_t x, std::uint32_t y) const {
    return std::uint64_t{y} * columns_ + x;
  }
  std::uint64_t Origin() const { return Cell(origin_x_, origin_y_); }
  // (row offset + 128) << 8 | (column offset + 128), or a value >= kEmpty16 when an offset does
  // not fit (the unsigned differences wrap to large values below the origin's column or row).
  std::uint32_t ShortKey(std::uint32_t x, std::uint32_t y) const {
    const std::uint32_t dx = x - origin_x_ + 128;
    const std::uint32_t dy = y - origin_y_ + 128;
    return dx < 256 && dy < 256 ? dy << 8 | dx : kEmpty16;
  }
  std::uint64_t CellOfShortKey(std::uint64_t key) const {
    return Cell(origin_x_ + static_cast<std::uint32_t>(key & 0xFF) - 128,
                origin_y_ + static_cast<std::uint32_t>(key >> 8) - 128);
  }
  // The key of cell at the current width, which is >= that width's empty key when it does not
  // fit (for widths 4 and 8; the short key is ShortKey's).
  std::uint64_t KeyOf(std::uint64_t cell) const {
    return width_ == 8 ? cell : cell - Origin() + kBias;  // wraps below the origin
  }
  std::uint64_t CellOfKey(std::uint64_t key) const {
    if (width_ == 2) return CellOfShortKey(key);
    return width_ == 4 ? key + Origin() - kBias : key;
  }
  // Fibonacci hashing: the top bits of x * 2^64/phi spread neighbouring keys apart; scaled to
  // the capacity by a multiplication (Lemire's reduction), which needs no power of two.
  std::size_t Home(std::uint64_t x) const {
    return static_cast<std::size_t>(((x * 0x9E3779B97F4A7C15ULL) >> 32) * capacity_ >> 32);
  }
  std::size_t Next(std::size_t i) const { return i + 1 == capacity_ ? 0 : i + 1; }
  // Whether a table of capacity slots is too small for cells cells.
  static bool Crowded(std::size_t cells, std::size_t capacity) { return 8 * cells > 7 * capacity; }
  // The capacity for cells cells: the smallest multiple of kGranule that holds them.
  static std::size_t Fit(std::size_t cells);
  static std::size_t Grown(std::size_t capacity);

  template <typename Key>
  static constexpr Key EmptyKey() {
    return static_cast<Key>(~Key{0});
  }
  template <typename Key>
  bool InsertKey(Key key) {
    if (Crowded(std::size_t{size_} + 1, capacity_)) Rebuild(width_, Grown(capacity_));
    Key* slots = static_cast<Key*>(slots_);
    for (std::size_t i = Home(key);; i = Next(i)) {
      if (slots[i] == key) return false;
      if (slots[i] == EmptyKey<Key>()) {
        slots[i] = key;
        ++size_;
        return true;
      }
    }
  }
  // Insert for a cell of a 4- or 8-byte set, or one that widens the set.
  bool InsertSlow(std::uint64_t cell);
  // Calls f(cell) for every cell of the set, in slot order.
  template <typename F>
  void ForEachCell(F f) const;
  template <typename Key>
  bool ContainsKey(Key key) const;
  // Moves every cell into a fresh table of the given width and capacity.
  // REQUIRES: every cell fits the width.
  void Rebuild(int width, std::size_t capacity);
  void Allocate(int width, std::size_t capacity);  // an empty table; frees the old one
  void Free();

  static constexpr std::size_t kGranule = 16;  // slots: 32 bytes of 2-byte keys

  void* slots_ = nullptr;  // capacity() keys of width_ bytes, all ones where free
  std::uint32_t origin_x_ = 0;
  std::uint32_t origin_y_ = 0;
  std::uint32_t columns_;
  std::uint32_t size_ = 0;
  std::uint32_t capacity_ = 0;
  std::uint8_t width_ = 2;
};

}  // namespace medea
