#include "replay/page_blobs.h"

#include <zlib.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

namespace medea {
namespace {

// The difference b - a modulo `modulus`, as a signed value in [-modulus/2, modulus/2).
std::int32_t WrappedDifference(std::uint32_t a, std::uint32_t b, std::uint32_t modulus) {
  const std::uint32_t d = (b - a) & (modulus - 1);
  return d >= modulus / 2 ? static_cast<std::int32_t>(d) - static_cast<std::int32_t>(modulus)
                          : static_cast<std::int32_t>(d);
}

}  // namespace

namespace {

// Frames per block when turning frame-major columns robot-major: a block's rows stay in cache
// while every robot's run of it is written.
constexpr std::size_t kFramesPerBlock = 256;

// Calls visit(r, i, d) for every robot r and frame i >= 1 with d = the wrapped difference from
// frame i - 1, frame blocks outermost.
template <typename Visit>
void ForEachDifference(const std::vector<std::uint16_t>& quantised, std::size_t robots,
                       std::size_t frames, std::uint32_t modulus, Visit visit) {
  for (std::size_t first = 1; first < frames; first += kFramesPerBlock) {
    const std::size_t last = std::min(frames, first + kFramesPerBlock);
    for (std::size_t r = 0; r < robots; ++r) {
      for (std::size_t i = first; i < last; ++i) {
        visit(r, i, WrappedDifference(quantised[(i - 1) * robots + r], quantised[i * robots + r],
                                      modulus));
      }
    }
  }
}

template <typename T>
void Put(std::vector<std::uint8_t>& bytes, std::size_t index, T value) {
  std::memcpy(bytes.data() + index * sizeof(T), &value, sizeof(T));
}

}  // namespace

DeltaColumn DeltaCode(std::string name, const std::vector<std::uint16_t>& quantised,
                      std::size_t robots, std::uint32_t modulus) {
  const std::size_t frames = robots == 0 ? 0 : quantised.size() / robots;
  // First pass: the narrowest type every difference fits (any difference fits int16, since the
  // modulus is at most 2^16). Second pass: the differences, straight into the blob.
  bool fits_int8 = true;
  ForEachDifference(quantised, robots, frames, modulus, [&](std::size_t, std::size_t, std::int32_t d) {
    fits_int8 = fits_int8 && d >= -128 && d <= 127;
  });
  DeltaColumn column;
  const std::size_t width = fits_int8 ? 1 : 2;
  column.deltas = PageBlob{std::move(name), fits_int8 ? "int8" : "int16", quantised.size(),
                           std::vector<std::uint8_t>(quantised.size() * width, 0)};
  std::vector<std::uint8_t>& bytes = column.deltas.bytes;
  ForEachDifference(quantised, robots, frames, modulus, [&](std::size_t r, std::size_t i, std::int32_t d) {
    if (fits_int8) {
      Put(bytes, r * frames + i, static_cast<std::int8_t>(d));
    } else {
      Put(bytes, r * frames + i, static_cast<std::int16_t>(d));
    }
  });
  std::vector<std::uint16_t> starts(robots, 0);
  for (std::size_t r = 0; r < robots && frames > 0; ++r) starts[r] = quantised[r];
  column.starts = MakeBlob<std::uint16_t>(column.deltas.name + "_start", "uint16", starts);
  return column;
}

PageBlob DeltaCodeInt32(std::string name, const std::vector<std::int32_t>& values,
                        std::size_t robots) {
  const std::size_t frames = robots == 0 ? 0 : values.size() / robots;
  PageBlob blob{std::move(name), "int32", values.size(),
                std::vector<std::uint8_t>(values.size() * sizeof(std::int32_t))};
  for (std::size_t first = 0; first < frames; first += kFramesPerBlock) {
    const std::size_t last = std::min(frames, first + kFramesPerBlock);
    for (std::size_t r = 0; r < robots; ++r) {
      std::int32_t previous = first == 0 ? 0 : values[(first - 1) * robots + r];
      for (std::size_t i = first; i < last; ++i) {
        const std::int32_t v = values[i * robots + r];
        Put(blob.bytes, r * frames + i, v - previous);
        previous = v;
      }
    }
  }
  return blob;
}

Result<std::vector<std::uint8_t>> Gzip(std::span<const std::uint8_t> data, int level) {
  z_stream stream{};
  // windowBits 15 + 16: a gzip wrapper instead of zlib's.
  if (deflateInit2(&stream, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    return Error{"gzip: cannot initialise zlib"};
  }
  std::vector<std::uint8_t> out(deflateBound(&stream, data.size()));
  stream.next_in = const_cast<std::uint8_t*>(data.data());
  stream.avail_in = static_cast<uInt>(data.size());
  stream.next_out = out.data();
  stream.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&stream, Z_FINISH);
  deflateEnd(&stream);
  if (status != Z_STREAM_END) return Error{fmt::format("gzip: zlib failed ({})", status)};
  out.resize(stream.total_out);
  return out;
}

std::string Base64(std::span<const std::uint8_t> data) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((data.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= data.size(); i += 3) {
    const std::uint32_t v = std::uint32_t{data[i]} << 16 | std::uint32_t{data[i + 1]} << 8 |
                            std::uint32_t{data[i + 2]};
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  const std::size_t left = data.size() - i;
  if (left > 0) {
    std::uint32_t v = std::uint32_t{data[i]} << 16;
    if (left == 2) v |= std::uint32_t{data[i + 1]} << 8;
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += left == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace medea
