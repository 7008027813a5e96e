#include "engine/cell_set.h"

#include <algorithm>
#include <cstring>
#include <new>
#include <utility>

namespace medea {
namespace {

// splitmix64's finaliser: a bijection on 64-bit words.
std::uint64_t Mix(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xBF58476D1CE4E5B9ULL;
  x ^= x >> 27;
  x *= 0x94D049BB133111EBULL;
  x ^= x >> 31;
  return x;
}

}  // namespace

CellSet::CellSet(CellSet&& other) noexcept
    : slots_(std::exchange(other.slots_, nullptr)),
      origin_x_(other.origin_x_),
      origin_y_(other.origin_y_),
      columns_(other.columns_),
      size_(std::exchange(other.size_, 0)),
      capacity_(std::exchange(other.capacity_, 0)),
      width_(std::exchange(other.width_, 2)) {}

CellSet& CellSet::operator=(CellSet&& other) noexcept {
  if (this != &other) {
    Free();
    slots_ = std::exchange(other.slots_, nullptr);
    origin_x_ = other.origin_x_;
    origin_y_ = other.origin_y_;
    columns_ = other.columns_;
    size_ = std::exchange(other.size_, 0);
    capacity_ = std::exchange(other.capacity_, 0);
    width_ = std::exchange(other.width_, 2);
  }
  return *this;
}

template <typename Key>
bool CellSet::ContainsKey(Key key) const {
  const Key* slots = static_cast<const Key*>(slots_);
  for (std::size_t i = Home(key);; i = Next(i)) {
    if (slots[i] == key) return true;
    if (slots[i] == EmptyKey<Key>()) return false;
  }
}

bool CellSet::Contains(std::uint64_t cell) const {
  if (size_ == 0) return false;
  if (width_ == 2) {
    const std::uint64_t row = cell / columns_;
    if (row > 0xFFFFFFFF) return false;  // no cell of the set is that far
    const std::uint32_t key = ShortKey(static_cast<std::uint32_t>(cell % columns_),
                                       static_cast<std::uint32_t>(row));
    return key < kEmpty16 && ContainsKey<std::uint16_t>(static_cast<std::uint16_t>(key));
  }
  if (width_ == 4) {
    const std::uint64_t key = KeyOf(cell);
    return key < kEmpty32 && ContainsKey<std::uint32_t>(static_cast<std::uint32_t>(key));
  }
  return cell != kEmpty64 && ContainsKey<std::uint64_t>(cell);
}

template <typename F>
void CellSet::ForEachCell(F f) const {
  const std::size_t n = capacity();
  if (width_ == 2) {
    const auto* slots = static_cast<const std::uint16_t*>(slots_);
    for (std::size_t i = 0; i < n; ++i) {
      if (slots[i] != kEmpty16) f(CellOfShortKey(slots[i]));
    }
  } else if (width_ == 4) {
    const auto* slots = static_cast<const std::uint32_t*>(slots_);
    for (std::size_t i = 0; i < n; ++i) {
      if (slots[i] != kEmpty32) f(CellOfKey(slots[i]));
    }
  } else {
    const auto* slots = static_cast<const std::uint64_t*>(slots_);
    for (std::size_t i = 0; i < n; ++i) {
      if (slots[i] != kEmpty64) f(slots[i]);
    }
  }
}

bool CellSet::InsertSlow(std::uint64_t cell) {
  if (width_ == 2) {
    // The 4-byte keys, unless a cell of the set or this one lies too far for them too.
    bool fits = cell - Origin() + kBias < kEmpty32;
    ForEachCell([&](std::uint64_t c) { fits = fits && c - Origin() + kBias < kEmpty32; });
    Rebuild(fits ? 4 : 8, capacity_);
  }
  if (width_ == 4) {
    const std::uint64_t key = KeyOf(cell);
    if (key < kEmpty32) return InsertKey<std::uint32_t>(static_cast<std::uint32_t>(key));
    Rebuild(8, capacity());
  }
  return InsertKey<std::uint64_t>(cell);
}

void CellSet::Rebuild(int width, std::size_t capacity) {
  // The keys as they are when the width stays, else the cells, to be keyed at the new width.
  const bool same_width = width == width_;
  std::vector<std::uint64_t> held;
  held.reserve(size_);
  if (same_width && width_ == 2) {
    const auto* slots = static_cast<const std::uint16_t*>(slots_);
    for (std::size_t i = 0; i < this->capacity(); ++i) {
      if (slots[i] != kEmpty16) held.push_back(slots[i]);
    }
  } else {
    ForEachCell([&](std::uint64_t c) { held.push_back(c); });
  }
  Allocate(width, capacity);
  for (std::uint64_t value : held) {
    const std::uint64_t key = same_width && width_ == 2 ? value : KeyOf(value);
    if (width_ == 2) {
      InsertKey<std::uint16_t>(static_cast<std::uint16_t>(key));
    } else if (width_ == 4) {
      InsertKey<std::uint32_t>(static_cast<std::uint32_t>(key));
    } else {
      InsertKey<std::uint64_t>(key);
    }
  }
}

void CellSet::Allocate(int width, std::size_t capacity) {
  Free();
  slots_ = ::operator new(capacity * static_cast<std::size_t>(width));
  std::memset(slots_, 0xFF, capacity * static_cast<std::size_t>(width));  // every key empty
  width_ = static_cast<std::uint8_t>(width);
  capacity_ = static_cast<std::uint32_t>(capacity);
  size_ = 0;
}

void CellSet::Free() {
  ::operator delete(slots_);
  slots_ = nullptr;
  capacity_ = 0;
}

std::size_t CellSet::Fit(std::size_t cells) {
  const std::size_t fit = (8 * cells + 6) / 7;  // the least capacity with 8 cells <= 7 capacity
  return std::max(kGranule, (fit + kGranule - 1) / kGranule * kGranule);
}

std::size_t CellSet::Grown(std::size_t capacity) {
  return Fit(capacity + capacity / 2);
}

void CellSet::Clear() {
  std::size_t capacity = capacity_;
  capacity = std::min(capacity, Fit(size_ / 2));
  if (capacity == 0) {
    Free();
    width_ = 2;
  } else if (width_ != 2 || capacity != this->capacity()) {
    Allocate(2, capacity);  // fresh storage of the new capacity (the old is freed, not kept)
  } else {
    std::memset(slots_, 0xFF, capacity * 2);
  }
  size_ = 0;
}

std::vector<std::uint64_t> CellSet::Sorted() const {
  std::vector<std::uint64_t> cells;
  cells.reserve(size_);
  ForEachCell([&](std::uint64_t c) { cells.push_back(c); });
  std::sort(cells.begin(), cells.end());
  return cells;
}

std::uint64_t CellSet::OrderFreeHash() const {
  std::uint64_t sum = 0;
  ForEachCell([&](std::uint64_t c) { sum += Mix(c); });
  return sum;
}

}  // namespace medea
