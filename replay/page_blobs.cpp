#include "replay/page_blobs.h"

#include <zlib.h>

#include <fmt/format.h>

namespace medea {
namespace {

// The difference b - a modulo `modulus`, as a signed value in [-modulus/2, modulus/2).
std::int32_t WrappedDifference(std::uint32_t a, std::uint32_t b, std::uint32_t modulus) {
  const std::uint32_t d = (b - a) & (modulus - 1);
  return d >= modulus / 2 ? static_cast<std::int32_t>(d) - static_cast<std::int32_t>(modulus)
                          : static_cast<std::int32_t>(d);
}

}  // namespace

DeltaColumn DeltaCode(std::string name, const std::vector<std::uint16_t>& quantised,
                      std::size_t robots, std::uint32_t modulus) {
  const std::size_t frames = robots == 0 ? 0 : quantised.size() / robots;
  std::vector<std::int16_t> deltas(quantised.size());
  std::vector<std::uint16_t> starts(robots, 0);
  bool fits_int8 = true;
  for (std::size_t r = 0; r < robots; ++r) {
    std::int16_t* out = deltas.data() + r * frames;
    if (frames > 0) {
      starts[r] = quantised[r];
      out[0] = 0;
    }
    for (std::size_t i = 1; i < frames; ++i) {
      const std::int32_t d =
          WrappedDifference(quantised[(i - 1) * robots + r], quantised[i * robots + r], modulus);
      out[i] = static_cast<std::int16_t>(d);  // in [-2^15, 2^15) for any modulus up to 2^16
      fits_int8 = fits_int8 && d >= -128 && d <= 127;
    }
  }
  DeltaColumn column;
  column.starts = MakeBlob<std::uint16_t>(name + "_start", "uint16", starts);
  if (fits_int8) {
    std::vector<std::int8_t> narrow(deltas.begin(), deltas.end());
    column.deltas = MakeBlob<std::int8_t>(std::move(name), "int8", narrow);
  } else {
    column.deltas = MakeBlob<std::int16_t>(std::move(name), "int16", deltas);
  }
  return column;
}

PageBlob DeltaCodeInt32(std::string name, const std::vector<std::int32_t>& values,
                        std::size_t robots) {
  const std::size_t frames = robots == 0 ? 0 : values.size() / robots;
  std::vector<std::int32_t> deltas(values.size(), 0);
  for (std::size_t r = 0; r < robots; ++r) {
    std::int32_t previous = 0;
    for (std::size_t i = 0; i < frames; ++i) {
      const std::int32_t v = values[i * robots + r];
      deltas[r * frames + i] = v - previous;
      previous = v;
    }
  }
  return MakeBlob<std::int32_t>(std::move(name), "int32", deltas);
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
