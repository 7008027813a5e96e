// The steps of reading one frame of a log (events/log_format.h), without I/O: each takes bytes
// already read and returns what they hold, or the sentence that says what is wrong with them.
// LogReader reads the bytes, runs these steps in order and turns an error into "corrupt frame at
// offset N: <sentence>":
//
//   ParseFrameHeader      the 40 header bytes: checksum, tag, lengths, counts
//   CheckPayloadChecksum  the compressed payload against the header's checksum
//   DecompressPayload     the payload into a Cap'n Proto message of the header's length
//   DecodeEventPayload    an events frame's message into events, checked against the header
//   DecodeTrailerPayload  the trailer frame's message into its counts
//
// Internal to the log library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/result.h"
#include "events/event.h"
#include "events/log_format.h"

typedef struct ZSTD_DCtx_s ZSTD_DCtx;

namespace medea {

struct FrameHeader {
  std::uint32_t tag = 0;
  std::uint32_t compressed_length = 0;
  std::uint32_t uncompressed_length = 0;
  std::uint32_t event_count = 0;
  Time first_time = 0;
  Time last_time = 0;
  std::uint32_t payload_crc = 0;

  bool known_tag() const {
    return tag == kFrameEvents || tag == kFrameTrailer || tag == kFrameSnapshot;
  }
  // Frame header and payload.
  std::uint64_t frame_size() const { return kFrameHeaderSize + std::uint64_t{compressed_length}; }
};

// Checks the header's checksum, then each field against the format's limits. A tag this build
// does not know is an error unless the log is of a newer minor (which may add frame kinds).
Result<FrameHeader> ParseFrameHeader(std::span<const std::uint8_t, kFrameHeaderSize> bytes,
                                     bool newer_minor);

Result<Ok> CheckPayloadChecksum(const FrameHeader& header,
                                std::span<const std::uint8_t> compressed);

// Decompresses one zstd frame, which must give exactly header.uncompressed_length bytes, into
// *message (resized to that many 8-byte words, as Cap'n Proto requires).
Result<Ok> DecompressPayload(ZSTD_DCtx* context, const FrameHeader& header,
                             std::span<const std::uint8_t> compressed,
                             std::vector<std::uint64_t>* message);

// Replaces *events with the frame's events: exactly header.event_count of them (of which those
// of unknown kinds, in a newer-minor log, are skipped), spanning header.first_time..last_time.
// Returns how many were skipped. On error *events is empty.
Result<std::uint64_t> DecodeEventPayload(const FrameHeader& header,
                                         std::span<const std::uint64_t> message, bool newer_minor,
                                         std::vector<Event>* events);

struct TrailerCounts {
  std::uint64_t events = 0;
  std::uint64_t frames = 0;
};
Result<TrailerCounts> DecodeTrailerPayload(std::span<const std::uint64_t> message);

// A snapshot frame's message (since 1.1), checked against its header's time.
struct SnapshotPayload {
  Time time = 0;
  std::uint32_t generation = 0;
  std::vector<std::uint8_t> state;
};
Result<SnapshotPayload> DecodeSnapshotPayload(const FrameHeader& header,
                                              std::span<const std::uint64_t> message);

// The file header's body (an uncompressed message): the fields of LogHeader besides its version.
Result<Ok> DecodeHeaderBody(std::span<const std::uint64_t> message, LogHeader* header);

}  // namespace medea
