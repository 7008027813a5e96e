// A 64-bit digest built from raw bits: doubles enter as their IEEE bit patterns, never rounded or
// printed, so two states digest equal only if they are bit-equal (up to hash collisions). The
// mixing function is fixed: changing it changes every golden run.
#pragma once

#include <bit>
#include <cstdint>
#include <span>

namespace medea {

class Digest64 {
 public:
  void Add(std::uint64_t word);
  void AddDouble(double x) { Add(std::bit_cast<std::uint64_t>(x)); }
  void AddDoubles(std::span<const double> xs) {
    for (double x : xs) AddDouble(x);
  }
  std::uint64_t value() const;

 private:
  std::uint64_t state_ = 0x6d656465615f7631ULL;  // "medea_v1"
  std::uint64_t count_ = 0;
};

}  // namespace medea
