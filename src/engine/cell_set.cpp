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
  if (slots_.empty()) return false;
  for (std::size_t i = Home(cell);; i = (i + 1) & mask_) {
    if (slots_[i] == cell) return true;
    if (slots_[i] == kEmpty) return false;
  }
}

void CellSet::Clear() {
  std::fill(slots_.begin(), slots_.end(), kEmpty);
  size_ = 0;
}

std::vector<std::uint64_t> CellSet::Sorted() const {
  std::vector<std::uint64_t> cells;
  cells.reserve(size_);
  for (std::uint64_t slot : slots_) {
    if (slot != kEmpty) cells.push_back(slot);
  }
  std::sort(cells.begin(), cells.end());
  return cells;
}

std::uint64_t CellSet::OrderFreeHash() const {
  std::uint64_t sum = 0;
  for (std::uint64_t slot : slots_) {
    if (slot != kEmpty) sum += Mix(slot);
  }
  return sum;
}

void CellSet::Grow() {
  std::vector<std::uint64_t> old = std::move(slots_);
  const std::size_t capacity = old.empty() ? kFirstCapacity : 2 * old.size();
  slots_.assign(capacity, kEmpty);
  mask_ = capacity - 1;
  shift_ = 64 - std::countr_zero(capacity);
  size_ = 0;
  for (std::uint64_t cell : old) {
    if (cell != kEmpty) Insert(cell);
  }
}

}  // namespace medea
