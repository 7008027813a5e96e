#include "events/frame_reading.h"

#include <capnp/message.h>
#include <capnp/serialize.h>
#include <fmt/format.h>
#include <zstd.h>

#include <exception>
#include <string>

#include "common/coding.h"
#include "events/crc32c.h"
#include "events/event_codec.h"

namespace medea {
namespace {

// Cap'n Proto counts every struct and list it hands out against this limit; each is read once,
// so a well-formed frame uses at most its own size. Twice that plus slack refuses messages
// whose pointers alias (the amplification attack) without refusing any honest frame.
capnp::ReaderOptions FrameReaderOptions(std::size_t words) {
  capnp::ReaderOptions options;
  options.traversalLimitInWords = 2 * words + 64;
  options.nestingLimit = 8;  // root -> list -> event -> kind -> weights
  return options;
}

// Runs `decode` on a flat message; returns what went wrong, or an empty string. The message
// must fill its words exactly: no trailing bytes go unchecked.
template <typename Fn>
std::string DecodeMessage(std::span<const std::uint64_t> message, Fn&& decode) {
  try {
    const auto* begin = reinterpret_cast<const capnp::word*>(message.data());
    const std::size_t words = message.size();
    capnp::FlatArrayMessageReader reader(kj::arrayPtr(begin, words), FrameReaderOptions(words));
    if (reader.getEnd() != begin + words) {
      return fmt::format("the message ends {} bytes before its frame does",
                         (begin + words - reader.getEnd()) * sizeof(capnp::word));
    }
    return decode(reader);
  } catch (const kj::Exception& e) {
    return fmt::format("Cap'n Proto decoding failed: {}", e.getDescription().cStr());
  } catch (const std::exception& e) {
    return fmt::format("decoding failed: {}", e.what());
  }
}

// The header's fields against the format's limits (the checksum has been checked).
Result<Ok> CheckFrameHeaderFields(const FrameHeader& h, bool newer_minor) {
  if (!h.known_tag() && !newer_minor) return Error{fmt::format("unknown frame tag {}", h.tag)};
  if (h.compressed_length == 0 || h.compressed_length > kMaxFrameCompressedBytes) {
    return Error{fmt::format("bad length: compressed length {} (limit {})", h.compressed_length,
                             kMaxFrameCompressedBytes)};
  }
  if (h.uncompressed_length == 0 || h.uncompressed_length % 8 != 0 ||
      h.uncompressed_length > kMaxFramePayloadBytes) {
    return Error{fmt::format("bad length: uncompressed length {} (a multiple of 8 up to {})",
                             h.uncompressed_length, kMaxFramePayloadBytes)};
  }
  if (h.tag == kFrameEvents && (h.event_count == 0 || h.event_count > kMaxFrameEvents)) {
    return Error{fmt::format("bad event count {} (1 to {})", h.event_count, kMaxFrameEvents)};
  }
  if (h.tag == kFrameTrailer && (h.event_count != 0 || h.first_time != 0 || h.last_time != 0)) {
    return Error{"trailer frame header with event fields set"};
  }
  if (h.tag == kFrameSnapshot && (h.event_count != 0 || h.first_time != h.last_time)) {
    return Error{"snapshot frame header with an event count or a time span"};
  }
  return Ok{};
}

}  // namespace

Result<FrameHeader> ParseFrameHeader(std::span<const std::uint8_t, kFrameHeaderSize> bytes,
                                     bool newer_minor) {
  const std::uint8_t* b = bytes.data();
  if (Crc32c(b, kFrameHeaderCrcOffset) != DecodeFixed32(b + kFrameHeaderCrcOffset)) {
    return Error{"frame header checksum mismatch"};
  }
  FrameHeader header;
  header.tag = DecodeFixed32(b + 0);
  header.compressed_length = DecodeFixed32(b + 4);
  header.uncompressed_length = DecodeFixed32(b + 8);
  header.event_count = DecodeFixed32(b + 12);
  header.first_time = static_cast<Time>(DecodeFixed64(b + 16));
  header.last_time = static_cast<Time>(DecodeFixed64(b + 24));
  header.payload_crc = DecodeFixed32(b + kFramePayloadCrcOffset);
  Result<Ok> fields = CheckFrameHeaderFields(header, newer_minor);
  if (!fields.ok()) return Error{fields.error()};
  return header;
}

Result<Ok> CheckPayloadChecksum(const FrameHeader& header,
                                std::span<const std::uint8_t> compressed) {
  if (Crc32c(compressed.data(), compressed.size()) != header.payload_crc) {
    return Error{"payload checksum mismatch"};
  }
  return Ok{};
}

Result<Ok> DecompressPayload(ZSTD_DCtx* context, const FrameHeader& header,
                             std::span<const std::uint8_t> compressed,
                             std::vector<std::uint64_t>* message) {
  const std::size_t length = header.uncompressed_length;
  message->resize(length / 8);
  if (ZSTD_findFrameCompressedSize(compressed.data(), compressed.size()) != compressed.size()) {
    return Error{"decompression failed: the payload is not exactly one zstd frame"};
  }
  const std::size_t got = ZSTD_decompressDCtx(context, message->data(), length,
                                              compressed.data(), compressed.size());
  if (ZSTD_isError(got)) {
    return Error{fmt::format("decompression failed: {}", ZSTD_getErrorName(got))};
  }
  if (got != length) {
    return Error{fmt::format("decompression failed: {} bytes, the header says {}", got, length)};
  }
  return Ok{};
}

Result<std::uint64_t> DecodeEventPayload(const FrameHeader& header,
                                         std::span<const std::uint64_t> message, bool newer_minor,
                                         std::vector<Event>* events) {
  events->clear();
  std::uint64_t skipped = 0;
  std::string error = DecodeMessage(message, [&](auto& reader) {
    return DecodeEventFrame(reader.template getRoot<schema::EventFrame>(), header.event_count,
                            newer_minor, events, &skipped);
  });
  // With events skipped, the first or last may be gone: the span is checked on whole frames.
  if (error.empty() && skipped == 0 &&
      (EventTime(events->front()) != header.first_time ||
       EventTime(events->back()) != header.last_time)) {
    error = fmt::format("the frame header says its events span t={}..{}, they span t={}..{}",
                        header.first_time, header.last_time, EventTime(events->front()),
                        EventTime(events->back()));
  }
  if (!error.empty()) {
    events->clear();
    return Error{std::move(error)};
  }
  return skipped;
}

Result<TrailerCounts> DecodeTrailerPayload(std::span<const std::uint64_t> message) {
  TrailerCounts counts;
  std::string error = DecodeMessage(message, [&](auto& reader) {
    auto trailer = reader.template getRoot<schema::Trailer>();
    counts.events = trailer.getEventCount();
    counts.frames = trailer.getFrameCount();
    return std::string();
  });
  if (!error.empty()) return Error{std::move(error)};
  return counts;
}

Result<SnapshotPayload> DecodeSnapshotPayload(const FrameHeader& header,
                                              std::span<const std::uint64_t> message) {
  SnapshotPayload payload;
  std::string error = DecodeMessage(message, [&](auto& reader) {
    auto snapshot = reader.template getRoot<schema::Snapshot>();
    payload.time = snapshot.getTime();
    payload.generation = snapshot.getGeneration();
    const capnp::Data::Reader state = snapshot.getState();
    payload.state.assign(state.begin(), state.end());
    return std::string();
  });
  if (!error.empty()) return Error{std::move(error)};
  if (payload.time != header.first_time) {
    return Error{fmt::format("the snapshot's time {} is not its frame header's {}", payload.time,
                             header.first_time)};
  }
  return payload;
}

Result<Ok> DecodeHeaderBody(std::span<const std::uint64_t> message, LogHeader* header) {
  std::string error = DecodeMessage(message, [&](auto& reader) {
    DecodeHeader(reader.template getRoot<schema::Header>(), header);
    return std::string();
  });
  if (!error.empty()) return Error{std::move(error)};
  return Ok{};
}

}  // namespace medea
