// The medea event log format: every constant and the byte grammar, in one place. The prose spec
// with the reasons is docs/log_format.md; the messages inside the frames are
// events/medea_log.capnp.
//
// All integers are little-endian. CRC32C is the Castagnoli CRC (events/crc32c.h), unmasked.
//
//   file          := file_header frame* [trailer_frame]
//
//   file_header   := magic[8]                 kMagic
//                    major:u16 minor:u16       kFormatMajor, kFormatMinor of the writer
//                    body_length:u32           multiple of 8, <= kMaxHeaderBodyBytes
//                    header_crc:u32            CRC32C(bytes 0..16 ++ body)
//                    body[body_length]         uncompressed Cap'n Proto message, root Header
//
//   frame         := tag:u32                  kFrameEvents (or an unknown tag of a newer minor)
//                    compressed_length:u32     1 ..= kMaxFrameCompressedBytes
//                    uncompressed_length:u32   multiple of 8, 8 ..= kMaxFramePayloadBytes
//                    event_count:u32           events in the payload, 1 ..= kMaxFrameEvents
//                    first_time:i64            time of the first and the last event
//                    last_time:i64
//                    payload_crc:u32           CRC32C(payload)
//                    header_crc:u32            CRC32C(bytes 0..36 of this frame header)
//                    payload[compressed_length]  one zstd frame; decompressed: a Cap'n Proto
//                                              message, root EventFrame
//
//   snapshot      := (1.1) a frame with tag kFrameSnapshot, event_count 0, first_time = last_time
//                    = the snapshot's time, whose payload decompresses to a message with root
//                    Snapshot; it follows the events frame that the checkpoint at that time closed.
//
//   branch        := (1.2) a log whose header names a parent log is a branch of it: its first
//                    frame is the snapshot at the branch time, and its events begin there.
//
//   trailer_frame := a frame with tag kFrameTrailer, event_count 0, first/last time 0, whose
//                    payload decompresses to a message with root Trailer. Nothing follows it.
//
// Bytes 0..12 (magic and version) keep this layout in every major version, so any reader can
// say "newer than I read" before it understands the rest. Every other byte of the file is
// covered by a checksum, and every header field is cross-checked against what it describes, so
// no single damaged byte goes unnoticed.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/time.h"

namespace medea {

// "\x8A" keeps text tools and 7-bit channels off the file; "\r\n" catches newline translation
// (the PNG trick).
inline constexpr std::array<std::uint8_t, 8> kMagic = {0x8A, 'm', 'e', 'd', 'e', 'a', '\r', '\n'};

// A reader accepts any minor of its own major (newer minors only add fields, event kinds and
// frame tags, which it skips) and refuses any other major.
inline constexpr std::uint16_t kFormatMajor = 1;
inline constexpr std::uint16_t kFormatMinor = 2;

inline constexpr std::size_t kMagicSize = 8;
inline constexpr std::size_t kFileHeaderFixedSize = 20;  // magic, major, minor, length, crc
inline constexpr std::size_t kHeaderCrcOffset = 16;
inline constexpr std::uint32_t kMaxHeaderBodyBytes = 16u << 20;

inline constexpr std::size_t kFrameHeaderSize = 40;
inline constexpr std::size_t kFramePayloadCrcOffset = 32;
inline constexpr std::size_t kFrameHeaderCrcOffset = 36;

// Frame tags. Values are never reused.
inline constexpr std::uint32_t kFrameEvents = 1;
inline constexpr std::uint32_t kFrameTrailer = 2;
// Since 1.1: the model state at a checkpoint, to resume or branch a run from (docs/log_format.md).
inline constexpr std::uint32_t kFrameSnapshot = 3;

// Reader limits: a frame header asking for more is refused as corrupt before anything is
// allocated, so a damaged or hostile file costs at most ~130 MiB of buffers.
inline constexpr std::uint32_t kMaxFrameEvents = 1u << 16;
inline constexpr std::uint32_t kMaxFramePayloadBytes = 64u << 20;
inline constexpr std::uint32_t kMaxFrameCompressedBytes =
    kMaxFramePayloadBytes + (kMaxFramePayloadBytes >> 7);  // >= ZSTD_compressBound(payload)

// Writer policy (not part of the grammar: a reader accepts any frame within the limits above).
// A frame closes at every CheckpointEvent, at kDefaultFrameEvents events, or once its payload
// estimate reaches kTargetFrameBytes, whichever comes first.
inline constexpr std::uint32_t kDefaultFrameEvents = 4096;
inline constexpr std::size_t kTargetFrameBytes = 1u << 20;
// One birth must fit well inside a frame: 1 Mi weights is 8 MiB, far below the payload limit.
inline constexpr std::size_t kMaxWeightsPerBirth = 1u << 20;

// zstd level 1: the log is written on the simulator's hot path, and on a run-like stream
// (bench_log) higher levels cost much more write time for files barely smaller, because mutated
// weights are near-incompressible doubles (docs/log_format.md; figures in docs/performance.md,
// "Event log"). Any level reads the same.
inline constexpr int kDefaultZstdLevel = 1;

// What a log header says about the run. Plain value; header-only so that consumers of the
// text form (replay/event_text.h) need not link the log library.
struct LogHeader {
  // The format version of the file, as read. The writer ignores these and always writes
  // kFormatMajor.kFormatMinor.
  std::uint16_t format_major = kFormatMajor;
  std::uint16_t format_minor = kFormatMinor;
  std::string engine_version;
  std::string scenario_text;       // canonical text (scenario/scenario_text.h)
  std::uint64_t scenario_hash = 0;  // ScenarioTextHash(scenario_text)
  std::uint64_t seed = 0;
  std::uint32_t pose_every = 0;    // steps between pose samples; 0 = no poses
  std::string provenance;          // empty by default; not part of the run, diff ignores it
  // A branch of another log (since 1.2): that log's LogFileHash (0: not a branch), and the time
  // and generation of the snapshot it went on from, where its events begin.
  std::uint64_t parent_log_hash = 0;
  Time branch_time = 0;
  std::uint32_t branch_generation = 0;
  bool is_branch() const { return parent_log_hash != 0; }
  bool operator==(const LogHeader&) const = default;
};

}  // namespace medea
