// A damaged or cut log is reported, never misread (truncated is not corrupt): truncation at every
// offset, a flipped byte at every offset, crafted frames that lie about their lengths, and
// version edits with the checksum fixed.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <zstd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "common/coding.h"
#include "events/crc32c.h"
#include "events/log_format.h"
#include "events/log_reader.h"
#include "events/log_writer.h"

namespace medea {
namespace {

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("medea_log_damage_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void Spit(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::uint8_t* U8(std::string& s) { return reinterpret_cast<std::uint8_t*>(s.data()); }

// A small log: 30 events in frames of 8 (and a checkpoint closing one early), then a trailer.
struct SmallLog {
  std::vector<Event> events;
  std::string bytes;
  std::size_t header_end = 0;
  std::vector<FrameInfo> frames;
  std::size_t trailer_offset = 0;

  // Events of the frames that end at or before `offset`.
  std::vector<Event> EventsBefore(std::size_t offset) const {
    std::size_t n = 0;
    for (const FrameInfo& f : frames) {
      if (f.offset + f.size <= offset) n = f.first_event + f.event_count;
    }
    return std::vector<Event>(events.begin(), events.begin() + static_cast<long>(n));
  }
  // Start of the frame (or trailer) holding byte `offset`.
  std::size_t FrameStart(std::size_t offset) const {
    std::size_t start = header_end;
    for (const FrameInfo& f : frames) {
      if (f.offset <= offset) start = f.offset;
    }
    return offset >= trailer_offset ? trailer_offset : start;
  }
};

SmallLog MakeSmallLog() {
  SmallLog log;
  for (int i = 0; i < 30; ++i) {
    const Time t = 1000 * i;
    if (i % 11 == 3) {
      log.events.push_back(BirthEvent{t, RobotId(i), GenomeId(100 + i), GenomeId(i), 1, 0.125,
                                      BirthCause::kSelection, {0.5, -0.25, double(i)}});
    } else if (i == 12) {
      log.events.push_back(CheckpointEvent{t, 0xDEADBEEFCAFEF00Dull, 7});
    } else {
      log.events.push_back(ReceptionEvent{t, RobotId(i % 5), RobotId(i % 3), GenomeId(i), 0.1});
    }
  }
  LogHeader header;
  header.engine_version = "0.1.0";
  header.scenario_text = "robots = 5\n";
  header.scenario_hash = 99;
  header.seed = 7;
  const std::string path = TempPath("small.medealog");
  LogWriterOptions options;
  options.frame_events = 8;
  auto writer = LogWriter::Create(path, header, options);
  REQUIRE(writer.ok());
  for (const Event& e : log.events) (*writer)->Record(e);
  REQUIRE((*writer)->Finish().ok());

  log.bytes = Slurp(path);
  log.header_end = kFileHeaderFixedSize + DecodeFixed32(U8(log.bytes) + 12);
  auto index = IndexLog(path);
  REQUIRE(index.ok());
  REQUIRE(index->status.end == LogEnd::kComplete);
  log.frames = index->frames;
  REQUIRE(log.frames.size() == 5);  // 8, 5 (checkpoint), 8, 8, 1
  log.trailer_offset = log.frames.back().offset + log.frames.back().size;
  return log;
}

void FixHeaderCrc(std::string* bytes) {
  std::uint8_t* p = U8(*bytes);
  const std::uint32_t body = DecodeFixed32(p + 12);
  std::uint32_t crc = Crc32c(p, kHeaderCrcOffset);
  crc = Crc32cExtend(crc, p + kFileHeaderFixedSize, body);
  EncodeFixed32(p + kHeaderCrcOffset, crc);
}

void FixFrameHeaderCrc(std::string* bytes, std::size_t frame_offset) {
  std::uint8_t* h = U8(*bytes) + frame_offset;
  EncodeFixed32(h + kFrameHeaderCrcOffset, Crc32c(h, kFrameHeaderCrcOffset));
}

// A frame with correct checksums around whatever it is given.
std::string CraftFrame(std::uint32_t tag, const std::string& payload,
                       std::uint32_t uncompressed_length, std::uint32_t event_count,
                       Time first = 0, Time last = 0) {
  std::string frame(kFrameHeaderSize, '\0');
  std::uint8_t* h = U8(frame);
  EncodeFixed32(h + 0, tag);
  EncodeFixed32(h + 4, static_cast<std::uint32_t>(payload.size()));
  EncodeFixed32(h + 8, uncompressed_length);
  EncodeFixed32(h + 12, event_count);
  EncodeFixed64(h + 16, static_cast<std::uint64_t>(first));
  EncodeFixed64(h + 24, static_cast<std::uint64_t>(last));
  EncodeFixed32(h + kFramePayloadCrcOffset, Crc32c(payload.data(), payload.size()));
  EncodeFixed32(h + kFrameHeaderCrcOffset, Crc32c(h, kFrameHeaderCrcOffset));
  return frame + payload;
}

Result<LogContents> ReadBytes(const std::string& bytes, const std::string& name = "damaged") {
  const std::string path = TempPath(name + ".medealog");
  Spit(path, bytes);
  return ReadLog(path);
}

}  // namespace

TEST_CASE("a log cut at any offset reads as a valid prefix or fails in the header", "[log]") {
  const SmallLog log = MakeSmallLog();
  for (std::size_t cut = 0; cut <= log.bytes.size(); ++cut) {
    INFO("cut at " << cut << " of " << log.bytes.size());
    auto read = ReadBytes(log.bytes.substr(0, cut));
    if (cut < log.header_end) {
      REQUIRE_FALSE(read.ok());
      CHECK_THAT(read.error(), Catch::Contains("truncated file header") ||
                                   Catch::Contains("not a medea log (empty file)"));
      continue;
    }
    REQUIRE(read.ok());
    if (cut == log.bytes.size()) {
      CHECK(read->status.end == LogEnd::kComplete);
      CHECK(read->events == log.events);
      continue;
    }
    REQUIRE(read->status.end == LogEnd::kTruncated);
    const std::vector<Event> expected = log.EventsBefore(cut);
    CHECK(read->events == expected);
    CHECK(read->status.events == expected.size());
    // The valid prefix ends where the last complete frame does.
    std::size_t prefix_end = log.header_end;
    for (const FrameInfo& f : log.frames) {
      if (f.offset + f.size <= cut) prefix_end = f.offset + f.size;
    }
    CHECK(read->status.offset == prefix_end);
  }
}

TEST_CASE("a flipped byte at any offset is reported at or before its frame", "[log]") {
  const SmallLog log = MakeSmallLog();
  for (const std::uint8_t mask : {std::uint8_t{0x01}, std::uint8_t{0xFF}}) {
    for (std::size_t at = 0; at < log.bytes.size(); ++at) {
      INFO("byte " << at << " xor " << int(mask));
      std::string bytes = log.bytes;
      bytes[at] = static_cast<char>(bytes[at] ^ static_cast<char>(mask));
      auto read = ReadBytes(bytes);
      if (at < log.header_end) {
        CHECK_FALSE(read.ok());
        continue;
      }
      REQUIRE(read.ok());
      REQUIRE(read->status.end == LogEnd::kCorrupt);
      CHECK(read->status.offset == log.FrameStart(at));
      CHECK(read->status.offset <= at);
      CHECK(read->events == log.EventsBefore(log.FrameStart(at)));
      CHECK_THAT(read->status.message, Catch::Contains("corrupt frame at offset"));
    }
  }
}

TEST_CASE("a newer major version is refused with the upgrade message", "[log]") {
  const SmallLog log = MakeSmallLog();
  std::string bytes = log.bytes;
  EncodeFixed16(U8(bytes) + 8, 2);
  EncodeFixed16(U8(bytes) + 10, 0);
  FixHeaderCrc(&bytes);
  auto read = ReadBytes(bytes, "major2");
  REQUIRE_FALSE(read.ok());
  CHECK_THAT(read.error(),
             Catch::EndsWith("log format 2.0 is newer than this medea reads (1.x); upgrade medea"));
  CHECK_THAT(read.error(), Catch::Contains("major2.medealog"));
}

TEST_CASE("an older major version is refused with its own message", "[log]") {
  const SmallLog log = MakeSmallLog();
  std::string bytes = log.bytes;
  EncodeFixed16(U8(bytes) + 8, 0);
  EncodeFixed16(U8(bytes) + 10, 9);
  FixHeaderCrc(&bytes);
  auto read = ReadBytes(bytes);
  REQUIRE_FALSE(read.ok());
  CHECK_THAT(read.error(), Catch::Contains("log format 0.9 is older than this medea reads (1.x)"));
}

TEST_CASE("a newer minor version is read", "[log]") {
  const SmallLog log = MakeSmallLog();
  std::string bytes = log.bytes;
  EncodeFixed16(U8(bytes) + 10, 3);
  FixHeaderCrc(&bytes);
  auto read = ReadBytes(bytes);
  REQUIRE(read.ok());
  CHECK(read->header.format_major == 1);
  CHECK(read->header.format_minor == 3);
  CHECK(read->status.end == LogEnd::kComplete);
  CHECK(read->events == log.events);
}

TEST_CASE("a file that is not a log is refused", "[log]") {
  auto text = ReadBytes("name = \"two_suns\"\nrobots = 20\nthis is a scenario, not a log\n");
  REQUIRE_FALSE(text.ok());
  CHECK_THAT(text.error(), Catch::EndsWith("not a medea log (bad magic)"));
  auto tiny = ReadBytes("PK");
  REQUIRE_FALSE(tiny.ok());
  CHECK_THAT(tiny.error(), Catch::EndsWith("not a medea log (bad magic)"));
  auto empty = ReadBytes("");
  REQUIRE_FALSE(empty.ok());
  CHECK_THAT(empty.error(), Catch::Contains("not a medea log"));
  auto missing = LogReader::Open(TempPath("does_not_exist.medealog"));
  REQUIRE_FALSE(missing.ok());
  CHECK_THAT(missing.error(), Catch::Contains("cannot open"));
}

TEST_CASE("an unknown frame tag is corrupt in a current log and skipped in a newer minor",
          "[log]") {
  const SmallLog log = MakeSmallLog();
  const std::string alien = CraftFrame(77, "payload of a future frame kind", 8, 0);
  std::string bytes = log.bytes;
  bytes.insert(log.trailer_offset, alien);

  auto current = ReadBytes(bytes);
  REQUIRE(current.ok());
  CHECK(current->status.end == LogEnd::kCorrupt);
  CHECK(current->status.offset == log.trailer_offset);
  CHECK_THAT(current->status.message, Catch::Contains("unknown frame tag 77"));
  CHECK(current->events == log.events);

  EncodeFixed16(U8(bytes) + 10, kFormatMinor + 1);
  FixHeaderCrc(&bytes);
  auto newer = ReadBytes(bytes);
  REQUIRE(newer.ok());
  CHECK(newer->status.end == LogEnd::kComplete);
  CHECK(newer->events == log.events);
}

TEST_CASE("a frame header asking for too much is refused before reading", "[log]") {
  const SmallLog log = MakeSmallLog();
  const std::size_t at = log.frames[1].offset;
  for (const std::uint32_t length : {0u, kMaxFrameCompressedBytes + 1, 0xFFFFFFFFu}) {
    std::string bytes = log.bytes;
    EncodeFixed32(U8(bytes) + at + 4, length);
    FixFrameHeaderCrc(&bytes, at);
    auto read = ReadBytes(bytes);
    REQUIRE(read.ok());
    CHECK(read->status.end == LogEnd::kCorrupt);
    CHECK(read->status.offset == at);
    CHECK_THAT(read->status.message, Catch::Contains("bad length"));
  }
  for (const std::uint32_t length : {0u, 12u, kMaxFramePayloadBytes + 8}) {
    std::string bytes = log.bytes;
    EncodeFixed32(U8(bytes) + at + 8, length);
    FixFrameHeaderCrc(&bytes, at);
    auto read = ReadBytes(bytes);
    REQUIRE(read.ok());
    CHECK(read->status.end == LogEnd::kCorrupt);
    CHECK_THAT(read->status.message, Catch::Contains("bad length"));
  }
  for (const std::uint32_t count : {0u, kMaxFrameEvents + 1}) {
    std::string bytes = log.bytes;
    EncodeFixed32(U8(bytes) + at + 12, count);
    FixFrameHeaderCrc(&bytes, at);
    auto read = ReadBytes(bytes);
    REQUIRE(read.ok());
    CHECK(read->status.end == LogEnd::kCorrupt);
    CHECK_THAT(read->status.message, Catch::Contains("bad event count"));
  }
}

TEST_CASE("a frame header that disagrees with its events is corrupt", "[log]") {
  const SmallLog log = MakeSmallLog();
  const std::size_t at = log.frames[2].offset;
  {
    std::string bytes = log.bytes;
    EncodeFixed32(U8(bytes) + at + 12, log.frames[2].event_count + 1);
    FixFrameHeaderCrc(&bytes, at);
    auto read = ReadBytes(bytes);
    REQUIRE(read.ok());
    CHECK(read->status.end == LogEnd::kCorrupt);
    CHECK(read->status.offset == at);
    CHECK_THAT(read->status.message, Catch::Contains("frame header counts"));
  }
  {
    std::string bytes = log.bytes;
    EncodeFixed64(U8(bytes) + at + 24, 123);
    FixFrameHeaderCrc(&bytes, at);
    auto read = ReadBytes(bytes);
    REQUIRE(read.ok());
    CHECK(read->status.end == LogEnd::kCorrupt);
    CHECK_THAT(read->status.message, Catch::Contains("span"));
  }
  {
    std::string bytes = log.bytes;
    EncodeFixed32(U8(bytes) + at + 8, DecodeFixed32(U8(bytes) + at + 8) + 8);
    FixFrameHeaderCrc(&bytes, at);
    auto read = ReadBytes(bytes);
    REQUIRE(read.ok());
    CHECK(read->status.end == LogEnd::kCorrupt);
    CHECK_THAT(read->status.message, Catch::Contains("decompression failed"));
  }
}

TEST_CASE("a payload with a good checksum that is not zstd fails decompression", "[log]") {
  const SmallLog log = MakeSmallLog();
  std::string bytes = log.bytes;
  bytes.insert(log.trailer_offset, CraftFrame(kFrameEvents, "not zstd at all", 64, 1));
  auto read = ReadBytes(bytes);
  REQUIRE(read.ok());
  CHECK(read->status.end == LogEnd::kCorrupt);
  CHECK(read->status.offset == log.trailer_offset);
  CHECK_THAT(read->status.message, Catch::Contains("decompression failed"));
  CHECK(read->events == log.events);
}

TEST_CASE("zstd of something that is not an event frame fails decoding", "[log]") {
  const SmallLog log = MakeSmallLog();
  for (const std::string& inner :
       {std::string(64, '\xAB'), std::string(64, '\0'), std::string("\0\0\0\0\x02\0\0\0", 8) +
                                                            std::string(16, '\x01')}) {
    std::string compressed(ZSTD_compressBound(inner.size()), '\0');
    compressed.resize(
        ZSTD_compress(compressed.data(), compressed.size(), inner.data(), inner.size(), 1));
    std::string bytes = log.bytes;
    bytes.insert(log.trailer_offset,
                 CraftFrame(kFrameEvents, compressed, std::uint32_t(inner.size()), 1));
    auto read = ReadBytes(bytes);
    REQUIRE(read.ok());
    CHECK(read->status.end == LogEnd::kCorrupt);
    CHECK(read->status.offset == log.trailer_offset);
    CHECK(read->events == log.events);
  }
}

TEST_CASE("a missing middle frame is caught by the trailer's counts", "[log]") {
  const SmallLog log = MakeSmallLog();
  std::string bytes = log.bytes;
  bytes.erase(log.frames[1].offset, log.frames[1].size);
  auto read = ReadBytes(bytes);
  REQUIRE(read.ok());
  CHECK(read->status.end == LogEnd::kCorrupt);
  CHECK(read->status.offset == log.trailer_offset - log.frames[1].size);
  CHECK_THAT(read->status.message, Catch::Contains("trailer counts"));
}

// Two whole frames swapped: each frame is intact and the trailer's counts still hold, but time
// runs backwards from one frame to the next. Every way of reading the log must refuse it.
TEST_CASE("two whole frames swapped are corrupt: frames out of order", "[log]") {
  const SmallLog log = MakeSmallLog();
  const FrameInfo& a = log.frames[2];
  const FrameInfo& b = log.frames[3];
  REQUIRE(a.offset + a.size == b.offset);
  std::string bytes = log.bytes;
  bytes.replace(a.offset, a.size + b.size,
                log.bytes.substr(b.offset, b.size) + log.bytes.substr(a.offset, a.size));
  auto read = ReadBytes(bytes, "swapped");
  REQUIRE(read.ok());
  CHECK(read->status.end == LogEnd::kCorrupt);
  CHECK(read->status.offset == a.offset + b.size);  // where the earlier frame now sits
  CHECK_THAT(read->status.message, Catch::Contains("frames out of order"));
  // The events before it are good, and in time order.
  REQUIRE(read->events.size() == a.first_event + b.event_count);
  for (std::size_t i = 1; i < read->events.size(); ++i) {
    CHECK(EventTime(read->events[i - 1]) <= EventTime(read->events[i]));
  }

  // Skipping frames (what an index and RunIsComplete do) sees it too.
  auto reader = LogReader::Open(TempPath("swapped.medealog"));
  REQUIRE(reader.ok());
  FrameInfo info;
  while ((*reader)->SkipFrame(&info)) {
  }
  CHECK((*reader)->status().end == LogEnd::kCorrupt);
  CHECK_THAT((*reader)->status().message, Catch::Contains("frames out of order"));
}

TEST_CASE("bytes after the trailer are corrupt", "[log]") {
  const SmallLog log = MakeSmallLog();
  auto read = ReadBytes(log.bytes + std::string(3, 'x'));
  REQUIRE(read.ok());
  CHECK(read->status.end == LogEnd::kCorrupt);
  CHECK(read->status.offset == log.bytes.size());
  CHECK(read->events == log.events);
}

TEST_CASE("a damaged header reports offset 0", "[log]") {
  const SmallLog log = MakeSmallLog();
  std::string bytes = log.bytes;
  bytes[kFileHeaderFixedSize + 3] ^= 0x10;
  auto read = ReadBytes(bytes);
  REQUIRE_FALSE(read.ok());
  CHECK_THAT(read.error(), Catch::Contains("damaged file header at offset 0: checksum mismatch"));
}

TEST_CASE("random bytes after a good header are reported, never read as events", "[log]") {
  const SmallLog log = MakeSmallLog();
  std::mt19937_64 rng(1234);
  for (int round = 0; round < 300; ++round) {
    std::string bytes = log.bytes.substr(0, log.header_end);
    const std::size_t n = rng() % 2000;
    for (std::size_t i = 0; i < n; ++i) bytes.push_back(static_cast<char>(rng()));
    auto read = ReadBytes(bytes);
    REQUIRE(read.ok());
    CHECK(read->events.empty());
    CHECK(read->status.end != LogEnd::kComplete);
  }
}

}  // namespace medea
