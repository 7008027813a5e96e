#include "engine/cell_set.h"

#include <algorithm>
#include <bit>

namespace medea {
namespace {

constexpr std::size_t kFirstCapacity = 16;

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

bool CellSet::Contains(std::uint64_t cell) const {
  if (size_ == 0) return false;
  if (wide_) {
    for (std::size_t i = Home(cell);; i = (i + 1) & mask_) {
      if (wide_slots_[i] == cell) return true;
      if (wide_slots_[i] == kEmpty) return false;
    }
  }
  const std::uint64_t key = cell - base_;
  if (key >= kEmptyKey) return false;  // every cell of a narrow set has a key
  for (std::size_t i = Home(key);; i = (i + 1) & mask_) {
    if (keys_[i] == key) return true;
    if (keys_[i] == kEmptyKey) return false;
  }
}

void CellSet::Clear() {
  std::size_t capacity = this->capacity();
  // A lifetime that would have fitted in a quarter of the table at the load limit.
  if (capacity > kFirstCapacity && 16 * std::size_t{size_} <= 3 * capacity) capacity /= 2;
  if (wide_ || capacity != keys_.size()) {
    // Fresh storage of the new capacity (the old is freed, not kept beside it).
    std::vector<std::uint32_t>(capacity, kEmptyKey).swap(keys_);
    std::vector<std::uint64_t>().swap(wide_slots_);
    wide_ = false;
    if (capacity != 0) SetCapacity(capacity);
  } else {
    std::fill(keys_.begin(), keys_.end(), kEmptyKey);
  }
  size_ = 0;
}

std::vector<std::uint64_t> CellSet::Sorted() const {
  std::vector<std::uint64_t> cells;
  cells.reserve(size_);
  if (wide_) {
    for (std::uint64_t slot : wide_slots_) {
      if (slot != kEmpty) cells.push_back(slot);
    }
  } else {
    for (std::uint32_t key : keys_) {
      if (key != kEmptyKey) cells.push_back(base_ + key);
    }
  }
  std::sort(cells.begin(), cells.end());
  return cells;
}

std::uint64_t CellSet::OrderFreeHash() const {
  std::uint64_t sum = 0;
  if (wide_) {
    for (std::uint64_t slot : wide_slots_) {
      if (slot != kEmpty) sum += Mix(slot);
    }
  } else {
    for (std::uint32_t key : keys_) {
      if (key != kEmptyKey) sum += Mix(base_ + key);
    }
  }
  return sum;
}

void CellSet::SetCapacity(std::size_t capacity) {
  mask_ = capacity - 1;
  shift_ = 64 - std::countr_zero(capacity);
}

void CellSet::GrowKeys() {
  std::vector<std::uint32_t> old = std::move(keys_);
  const std::size_t capacity = old.empty() ? kFirstCapacity : 2 * old.size();
  keys_.assign(capacity, kEmptyKey);
  SetCapacity(capacity);
  size_ = 0;
  for (std::uint32_t key : old) {
    if (key != kEmptyKey) InsertKey(key);
  }
}

void CellSet::MakeWide() {
  std::vector<std::uint32_t> old;
  old.swap(keys_);
  const std::size_t capacity = std::max(kFirstCapacity, old.size());
  wide_slots_.assign(capacity, kEmpty);
  SetCapacity(capacity);
  wide_ = true;
  size_ = 0;
  for (std::uint32_t key : old) {
    if (key != kEmptyKey) InsertWide(base_ + key);
  }
}

bool CellSet::InsertWide(std::uint64_t cell) {
  if (Crowded()) {
    std::vector<std::uint64_t> old = std::move(wide_slots_);
    const std::size_t capacity = 2 * old.size();
    wide_slots_.assign(capacity, kEmpty);
    SetCapacity(capacity);
    size_ = 0;
    for (std::uint64_t c : old) {
      if (c != kEmpty) InsertWide(c);
    }
  }
  for (std::size_t i = Home(cell);; i = (i + 1) & mask_) {
    std::uint64_t& slot = wide_slots_[i];
    if (slot == cell) return false;
    if (slot == kEmpty) {
      slot = cell;
      ++size_;
      return true;
    }
  }
}

}  // namespace medea
