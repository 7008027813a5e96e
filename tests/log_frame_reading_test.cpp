// The steps of reading a frame (events/frame_reading.h), each on its own: on the bytes of a
// real log's frames, then with each check's field damaged.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <unistd.h>
#include <zstd.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "common/coding.h"
#include "events/crc32c.h"
#include "events/frame_reading.h"
#include "events/log_format.h"
#include "events/log_reader.h"
#include "events/log_writer.h"

namespace medea {
namespace {

using Bytes = std::vector<std::uint8_t>;
using HeaderBytes = std::array<std::uint8_t, kFrameHeaderSize>;

// Ten events in frames of 4, 4 and 2, then the trailer: the bytes of each frame.
struct SmallLog {
  std::vector<Event> events;
  std::vector<FrameInfo> frames;
  std::vector<Bytes> frame_bytes;  // header + payload, one per events frame
  Bytes trailer_bytes;
};

SmallLog WriteSmallLog() {
  SmallLog log;
  for (int i = 0; i < 10; ++i) {
    log.events.push_back(ReceptionEvent{1000 * i, RobotId(i % 4), RobotId(i % 3), GenomeId(i),
                                        0.25 * i});
  }
  const auto path = std::filesystem::temp_directory_path() /
                    ("medea_frame_reading_" + std::to_string(::getpid()) + ".mlog");
  LogHeader header;
  header.engine_version = "0.1.0";
  header.scenario_text = "robots = 4\n";
  LogWriterOptions options;
  options.frame_events = 4;
  {
    auto writer = LogWriter::Create(path.string(), header, options);
    REQUIRE(writer.ok());
    for (const Event& e : log.events) (*writer)->Record(e);
    REQUIRE((*writer)->Finish().ok());
  }
  std::ifstream in(path, std::ios::binary);
  const Bytes file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto index = IndexLog(path.string());
  std::filesystem::remove(path);
  REQUIRE(index.ok());
  REQUIRE(index->frames.size() == 3);
  log.frames = index->frames;
  for (const FrameInfo& f : log.frames) {
    log.frame_bytes.emplace_back(file.begin() + static_cast<long>(f.offset),
                                 file.begin() + static_cast<long>(f.offset + f.size));
  }
  const FrameInfo& last = log.frames.back();
  log.trailer_bytes.assign(file.begin() + static_cast<long>(last.offset + last.size), file.end());
  return log;
}

HeaderBytes HeaderOf(const Bytes& frame) {
  HeaderBytes h;
  std::memcpy(h.data(), frame.data(), h.size());
  return h;
}

std::span<const std::uint8_t> PayloadOf(const Bytes& frame) {
  return std::span<const std::uint8_t>(frame).subspan(kFrameHeaderSize);
}

// Rewrites a 32-bit field of a frame header and fixes the header checksum.
HeaderBytes WithField(HeaderBytes h, std::size_t offset, std::uint32_t value) {
  EncodeFixed32(h.data() + offset, value);
  EncodeFixed32(h.data() + kFrameHeaderCrcOffset, Crc32c(h.data(), kFrameHeaderCrcOffset));
  return h;
}

std::string ErrorOf(const Result<FrameHeader>& r) { return r.ok() ? "(ok)" : r.error(); }

struct DCtx {
  DCtx() : context(ZSTD_createDCtx()) {}
  ~DCtx() { ZSTD_freeDCtx(context); }
  ZSTD_DCtx* context;
};

TEST_CASE("ParseFrameHeader reads the fields of a real frame header") {
  const SmallLog log = WriteSmallLog();
  for (std::size_t i = 0; i < log.frames.size(); ++i) {
    auto header = ParseFrameHeader(HeaderOf(log.frame_bytes[i]), false);
    REQUIRE(header.ok());
    CHECK(header->tag == kFrameEvents);
    CHECK(header->known_tag());
    CHECK(header->event_count == log.frames[i].event_count);
    CHECK(header->first_time == log.frames[i].first_time);
    CHECK(header->last_time == log.frames[i].last_time);
    CHECK(header->frame_size() == log.frames[i].size);
  }
  auto trailer = ParseFrameHeader(HeaderOf(log.trailer_bytes), false);
  REQUIRE(trailer.ok());
  CHECK(trailer->tag == kFrameTrailer);
  CHECK(trailer->frame_size() == log.trailer_bytes.size());
}

TEST_CASE("ParseFrameHeader refuses a header with any byte flipped") {
  const HeaderBytes good = HeaderOf(WriteSmallLog().frame_bytes[0]);
  for (std::size_t i = 0; i < kFrameHeaderSize; ++i) {
    HeaderBytes bad = good;
    bad[i] ^= 0x10;
    INFO("byte " << i);
    CHECK(ErrorOf(ParseFrameHeader(bad, false)) == "frame header checksum mismatch");
  }
}

TEST_CASE("ParseFrameHeader checks each field against the format's limits") {
  const SmallLog log = WriteSmallLog();
  const HeaderBytes events = HeaderOf(log.frame_bytes[0]);
  const HeaderBytes trailer = HeaderOf(log.trailer_bytes);

  CHECK(ErrorOf(ParseFrameHeader(WithField(events, 0, 7), false)) == "unknown frame tag 7");
  auto newer = ParseFrameHeader(WithField(events, 0, 7), true);
  REQUIRE(newer.ok());  // a newer minor's frame kind, to be stepped over
  CHECK_FALSE(newer->known_tag());

  CHECK(ErrorOf(ParseFrameHeader(WithField(events, 4, 0), false)) ==
        "bad length: compressed length 0 (limit 67633152)");
  CHECK(ErrorOf(ParseFrameHeader(WithField(events, 4, kMaxFrameCompressedBytes + 1), false))
            .starts_with("bad length: compressed length"));
  CHECK(ErrorOf(ParseFrameHeader(WithField(events, 8, 12), false)) ==
        "bad length: uncompressed length 12 (a multiple of 8 up to 67108864)");
  CHECK(ErrorOf(ParseFrameHeader(WithField(events, 8, kMaxFramePayloadBytes + 8), false))
            .starts_with("bad length: uncompressed length"));
  CHECK(ErrorOf(ParseFrameHeader(WithField(events, 12, 0), false)) ==
        "bad event count 0 (1 to 65536)");
  CHECK(ErrorOf(ParseFrameHeader(WithField(events, 12, kMaxFrameEvents + 1), false)) ==
        "bad event count 65537 (1 to 65536)");
  CHECK(ErrorOf(ParseFrameHeader(WithField(trailer, 12, 1), false)) ==
        "trailer frame header with event fields set");
  CHECK(ErrorOf(ParseFrameHeader(WithField(trailer, 16, 1), false)) ==
        "trailer frame header with event fields set");
}

TEST_CASE("CheckPayloadChecksum refuses a payload with any byte flipped") {
  const Bytes frame = WriteSmallLog().frame_bytes[1];
  auto header = ParseFrameHeader(HeaderOf(frame), false);
  REQUIRE(header.ok());
  CHECK(CheckPayloadChecksum(*header, PayloadOf(frame)).ok());
  for (std::size_t i = kFrameHeaderSize; i < frame.size(); ++i) {
    Bytes bad = frame;
    bad[i] ^= 0x01;
    auto checked = CheckPayloadChecksum(*header, PayloadOf(bad));
    REQUIRE_FALSE(checked.ok());
    CHECK(checked.error() == "payload checksum mismatch");
  }
}

TEST_CASE("DecompressPayload gives exactly the header's length, or says why not") {
  const Bytes frame = WriteSmallLog().frame_bytes[0];
  auto header = ParseFrameHeader(HeaderOf(frame), false);
  REQUIRE(header.ok());
  DCtx dctx;
  std::vector<std::uint64_t> message;
  REQUIRE(DecompressPayload(dctx.context, *header, PayloadOf(frame), &message).ok());
  CHECK(message.size() * 8 == header->uncompressed_length);

  SECTION("a byte after the zstd frame") {
    Bytes longer = frame;
    longer.push_back(0);
    auto r = DecompressPayload(dctx.context, *header, PayloadOf(longer), &message);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == "decompression failed: the payload is not exactly one zstd frame");
  }
  SECTION("the header claims 8 bytes more than the payload holds") {
    FrameHeader more = *header;
    more.uncompressed_length += 8;
    auto r = DecompressPayload(dctx.context, more, PayloadOf(frame), &message);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == fmt::format("decompression failed: {} bytes, the header says {}",
                                   header->uncompressed_length, more.uncompressed_length));
  }
  SECTION("the header claims 8 bytes fewer") {
    FrameHeader fewer = *header;
    fewer.uncompressed_length -= 8;
    auto r = DecompressPayload(dctx.context, fewer, PayloadOf(frame), &message);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().starts_with("decompression failed: "));
  }
}

// The decompressed message of a frame.
std::vector<std::uint64_t> MessageOf(const Bytes& frame, FrameHeader* header) {
  auto parsed = ParseFrameHeader(HeaderOf(frame), false);
  REQUIRE(parsed.ok());
  *header = *parsed;
  DCtx dctx;
  std::vector<std::uint64_t> message;
  REQUIRE(DecompressPayload(dctx.context, *header, PayloadOf(frame), &message).ok());
  return message;
}

TEST_CASE("DecodeEventPayload gives the frame's events, checked against its header") {
  const SmallLog log = WriteSmallLog();
  FrameHeader header;
  const std::vector<std::uint64_t> message = MessageOf(log.frame_bytes[1], &header);
  std::vector<Event> events = {CheckpointEvent{}};  // replaced, not appended to
  auto skipped = DecodeEventPayload(header, message, false, &events);
  REQUIRE(skipped.ok());
  CHECK(*skipped == 0);
  CHECK(events == std::vector<Event>(log.events.begin() + 4, log.events.begin() + 8));

  SECTION("an event count the message does not hold") {
    FrameHeader wrong = header;
    wrong.event_count += 1;
    auto r = DecodeEventPayload(wrong, message, false, &events);
    REQUIRE_FALSE(r.ok());
    CHECK(events.empty());
  }
  SECTION("a time span the events do not have") {
    FrameHeader wrong = header;
    wrong.first_time -= 1;
    auto r = DecodeEventPayload(wrong, message, false, &events);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == "the frame header says its events span t=3999..7000, they span "
                       "t=4000..7000");
    CHECK(events.empty());
  }
  SECTION("a message cut by a word") {
    auto r = DecodeEventPayload(header, std::span(message).first(message.size() - 1), false,
                                &events);
    REQUIRE_FALSE(r.ok());
    CHECK(events.empty());
  }
}

TEST_CASE("DecodeTrailerPayload gives the trailer's counts") {
  const SmallLog log = WriteSmallLog();
  FrameHeader header;
  const std::vector<std::uint64_t> message = MessageOf(log.trailer_bytes, &header);
  auto counts = DecodeTrailerPayload(message);
  REQUIRE(counts.ok());
  CHECK(counts->events == 10);
  CHECK(counts->frames == 3);

  const std::vector<std::uint64_t> garbage(message.size(), ~std::uint64_t{0});
  auto bad = DecodeTrailerPayload(garbage);
  REQUIRE_FALSE(bad.ok());
  CHECK_FALSE(bad.error().empty());
}

TEST_CASE("DecodeHeaderBody refuses a message with trailing words") {
  std::vector<std::uint64_t> message = {0, 0};  // a one-segment message of one (empty) word...
  message[0] = std::uint64_t{1} << 32;         // segment count 1, segment size 1
  LogHeader header;
  CHECK(DecodeHeaderBody(message, &header).ok());
  message.push_back(0);  // ...and a word after it
  auto bad = DecodeHeaderBody(message, &header);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error() == "the message ends 8 bytes before its frame does");
}

}  // namespace
}  // namespace medea
