// ByteWriter and ByteReader: a flat little-endian encoding of fixed-width values (common/coding.h)
// for the engine's state snapshots. The reader checks every length against what is left, so bytes
// from outside (a damaged or hostile snapshot) give an error, never a read past the end.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/coding.h"

namespace medea {

class ByteWriter {
 public:
  void U8(std::uint8_t v) { bytes_.push_back(v); }
  void U32(std::uint32_t v) { Put(v, 4); }
  void U64(std::uint64_t v) { Put(v, 8); }
  void I64(std::int64_t v) { U64(static_cast<std::uint64_t>(v)); }
  void F64(double v) { U64(std::bit_cast<std::uint64_t>(v)); }

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t> Take() { return std::move(bytes_); }

 private:
  void Put(std::uint64_t v, int width) {
    for (int i = 0; i < width; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t> bytes_;
};

// Reads what a ByteWriter wrote, in the same order. Once a read runs past the end, every later
// read gives 0 and ok() is false: callers check ok() once, after the values they need.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  std::uint8_t U8() { return Take(1) ? bytes_[at_ - 1] : 0; }
  std::uint32_t U32() { return Take(4) ? DecodeFixed32(bytes_.data() + at_ - 4) : 0; }
  std::uint64_t U64() { return Take(8) ? DecodeFixed64(bytes_.data() + at_ - 8) : 0; }
  std::int64_t I64() { return static_cast<std::int64_t>(U64()); }
  double F64() { return std::bit_cast<double>(U64()); }

  bool ok() const { return ok_; }
  bool AtEnd() const { return ok_ && at_ == bytes_.size(); }
  // True if at least n more values of `width` bytes can be read: checks a count before it is
  // used to size anything.
  bool CanRead(std::uint64_t n, std::size_t width) const {
    return ok_ && n <= (bytes_.size() - at_) / width;
  }

 private:
  bool Take(std::size_t n) {
    if (!ok_ || bytes_.size() - at_ < n) {
      ok_ = false;
      return false;
    }
    at_ += n;
    return true;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

}  // namespace medea
