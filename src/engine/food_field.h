// FoodField: the food items ("energy points") of a run: fixed positions, each available or away
// until its regrowth event (docs/model.md, "Food").
//
// Positions never change, so they are indexed once in a cell-sorted array. The nearest-item
// query searches rings of cells outwards and stops once no farther ring can hold a closer item;
// ties in distance go to the lower item id, so the answer does not depend on visiting order.
#pragma once

#include <cstdint>
#include <vector>

#include "common/ids.h"
#include "common/time.h"
#include "geometry/grid_cell.h"
#include "geometry/vec2.h"

namespace medea {

inline constexpr FoodId kNoFood = ~FoodId{0};

class FoodField {
 public:
  // Cells of cell_size, or larger when the items are few for the arena (the cells stay within
  // a few per item). REQUIRES: cell_size > 0; every position inside [0, width] x [0, height].
  void Build(double width, double height, double cell_size, std::vector<Vec2> positions);

  std::uint32_t size() const { return static_cast<std::uint32_t>(positions_.size()); }
  Vec2 position(FoodId item) const { return positions_[item]; }
  bool available(FoodId item) const { return slot_available_[slot_of_[item]] != 0; }
  void SetAvailable(FoodId item, bool available) {
    slot_available_[slot_of_[item]] = available ? 1 : 0;
  }
  void SetAllAvailable(bool available);

  // The nearest available item whose centre is within `range` of p, or kNoFood.
  FoodId NearestAvailable(Vec2 p, double range) const;

  // Appends to *out, in increasing id order, every available item whose centre is within
  // `radius` of p.
  void AvailableWithin(Vec2 p, double radius, std::vector<FoodId>* out) const;

 private:
  int CellX(double x) const { return layout_.CellX(x); }
  int CellY(double y) const { return layout_.CellY(y); }

  std::vector<Vec2> positions_;  // by item id
  GridLayout layout_;
  // Items in slots sorted by cell (row-major), then id: the cells of one grid row are one
  // contiguous run, and a scan reads packed arrays.
  std::vector<std::uint32_t> cell_start_;  // nx * ny + 1
  std::vector<FoodId> slot_item_;
  std::vector<double> slot_x_;
  std::vector<double> slot_y_;
  std::vector<std::uint8_t> slot_available_;
  std::vector<std::uint32_t> slot_of_;     // by item id
};

}  // namespace medea
