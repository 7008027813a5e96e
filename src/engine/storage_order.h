// StorageOrder: which robot's state each row of the per-robot columns holds. The model names a
// robot by its RobotId, in events, random streams, the queue and the saved state; the columns
// store robot id_of(row) at row, so that the engine can keep robots that are near in the arena
// near in memory too (a large swarm's neighbours are then read from the same cache lines and
// pages).
//
// The order is not model state: every decision and every event is the same whatever the order
// (tests/storage_order_test.cpp runs shuffled orders against the identity), and the state is
// saved and handed out only in the identity order (Simulation returns to it between two runs of
// its event loop).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "common/ids.h"

namespace medea {

class StorageOrder {
 public:
  // The identity over robot_count robots: robot r at row r.
  void Reset(std::uint32_t robot_count);
  RobotId id_of(std::uint32_t row) const { return identity_ ? row : id_of_[row]; }
  std::uint32_t row_of(RobotId id) const { return identity_ ? id : row_of_[id]; }
  bool identity() const { return identity_; }
  // The robots move rows: row s gets the robot at row from[s]. REQUIRES: from is a permutation
  // of [0, count). Every column must be reordered alike (RowPermutation).
  void Reorder(std::span<const std::uint32_t> from);
  // The permutation that brings every robot back to the row of its id.
  std::vector<std::uint32_t> ToIdentity() const;

 private:
  std::uint32_t count_ = 0;
  bool identity_ = true;
  // Filled only while the order is not the identity.
  std::vector<RobotId> id_of_;
  std::vector<std::uint32_t> row_of_;
};

// A reordering of the rows, row s getting what row from[s] held, as its cycles, to apply to one
// column after another in place: no column is reallocated, so the heap keeps its shape (a
// sort by place between two nearby moments is close to the identity, its cycles short).
class RowPermutation {
 public:
  // REQUIRES: from is a permutation of [0, from.size()).
  explicit RowPermutation(std::span<const std::uint32_t> from);
  // Applies it to a per-robot column of `width` elements per robot. An empty column (a feature
  // that is off) stays empty.
  template <class T>
  void Apply(std::vector<T>* column, std::size_t width = 1) const;

 private:
  template <class T>
  void ApplyToRows(T* v, std::size_t width) const;  // REQUIRES: T default-constructible

  // Each cycle t0, t1 = from[t0], t2 = from[t1], ...: row t0 takes t1's, t1 takes t2's, and the
  // last takes t0's. Cycles end where ends_ says; rows that keep theirs are left out.
  std::vector<std::uint32_t> cycles_;
  std::vector<std::uint32_t> ends_;
};

template <class T>
void RowPermutation::Apply(std::vector<T>* column, std::size_t width) const {
  if (column->empty()) return;
  if (width > 1) {
    ApplyToRows(column->data(), width);
    return;
  }
  std::vector<T>& v = *column;
  std::size_t begin = 0;
  for (const std::uint32_t end : ends_) {
    T held = std::move(v[cycles_[begin]]);
    for (std::size_t i = begin; i + 1 < end; ++i) v[cycles_[i]] = std::move(v[cycles_[i + 1]]);
    v[cycles_[end - 1]] = std::move(held);
    begin = end;
  }
}

template <class T>
void RowPermutation::ApplyToRows(T* v, std::size_t width) const {
  // A row's elements move together, so that each cycle is walked once, not once per element.
  std::vector<T> held(width);
  const auto row = [&](std::uint32_t r) { return v + std::size_t{r} * width; };
  std::size_t begin = 0;
  for (const std::uint32_t end : ends_) {
    std::move(row(cycles_[begin]), row(cycles_[begin]) + width, held.begin());
    for (std::size_t i = begin; i + 1 < end; ++i) {
      std::move(row(cycles_[i + 1]), row(cycles_[i + 1]) + width, row(cycles_[i]));
    }
    std::move(held.begin(), held.end(), row(cycles_[end - 1]));
    begin = end;
  }
}

}  // namespace medea
