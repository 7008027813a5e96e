// The log over a faulty file (events/byte_io.h): short reads and short writes change nothing,
// a read error is reported as one (not as a truncated log), and a write error is reported and
// leaves a file whose good prefix reads back.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "events/byte_io.h"
#include "common/coding.h"
#include "events/log_format.h"
#include "events/log_reader.h"
#include "events/log_writer.h"

namespace medea {
namespace {

constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();

// The bytes of a log in memory, handed out at most `chunk` at a time; reading at or past
// `fail_at` fails as a disk would.
class FaultySource final : public ByteSource {
 public:
  FaultySource(std::string bytes, std::size_t chunk, std::uint64_t fail_at = kNever)
      : bytes_(std::move(bytes)), chunk_(chunk), fail_at_(fail_at) {}
  std::uint64_t size() const override { return bytes_.size(); }
  Result<std::size_t> ReadAt(std::uint64_t offset, void* data, std::size_t size) override {
    if (offset >= fail_at_) return Error{"Input/output error"};
    std::uint64_t n = std::min<std::uint64_t>({size, chunk_, bytes_.size() - offset});
    if (fail_at_ != kNever) n = std::min(n, fail_at_ - offset);
    std::memcpy(data, bytes_.data() + offset, n);
    return static_cast<std::size_t>(n);
  }

 private:
  const std::string bytes_;
  const std::size_t chunk_;
  const std::uint64_t fail_at_;
};

// Appends to *out at most `chunk` bytes a write; once `fail_after` bytes are in, writing fails
// as a full disk would. Closing fails if `close_fails`.
class FaultySink final : public ByteSink {
 public:
  FaultySink(std::string* out, std::size_t chunk, std::uint64_t fail_after = kNever,
             bool close_fails = false)
      : out_(out), chunk_(chunk), fail_after_(fail_after), close_fails_(close_fails) {}
  Result<std::size_t> Write(const void* data, std::size_t size) override {
    if (out_->size() >= fail_after_) return Error{"No space left on device"};
    std::uint64_t n = std::min<std::uint64_t>(size, chunk_);
    if (fail_after_ != kNever) n = std::min<std::uint64_t>(n, fail_after_ - out_->size());
    out_->append(static_cast<const char*>(data), n);
    return static_cast<std::size_t>(n);
  }
  Result<Ok> Close() override {
    if (close_fails_) return Error{"Input/output error"};
    return Ok{};
  }

 private:
  std::string* out_;
  const std::size_t chunk_;
  const std::uint64_t fail_after_;
  const bool close_fails_;
};

std::vector<Event> SomeEvents() {
  std::vector<Event> events;
  for (int i = 0; i < 40; ++i) {
    const Time t = 1000 * i;
    if (i % 13 == 5) {
      events.push_back(BirthEvent{t, RobotId(i % 6), GenomeId(200 + i), GenomeId(i), 1, 0.5,
                                  BirthCause::kSelection, {0.25, -1.5, double(i)}});
    } else {
      events.push_back(ReceptionEvent{t, RobotId(i % 6), RobotId(i % 4), GenomeId(i), 0.3});
    }
  }
  return events;
}

LogHeader SomeHeader() {
  LogHeader header;
  header.engine_version = "0.1.0";
  header.scenario_text = "robots = 6\n";
  header.seed = 11;
  return header;
}

LogWriterOptions SmallFrames() {
  LogWriterOptions options;
  options.frame_events = 6;
  return options;
}

// Writes SomeEvents() through `sink`; returns what Finish() said.
Result<Ok> WriteSomeLog(std::unique_ptr<ByteSink> sink) {
  auto writer = LogWriter::Create(std::move(sink), "mem.mlog", SomeHeader(), SmallFrames());
  if (!writer.ok()) return Error{writer.error()};
  for (const Event& e : SomeEvents()) (*writer)->Record(e);
  return (*writer)->Finish();
}

std::string WholeLog() {
  std::string bytes;
  REQUIRE(WriteSomeLog(std::make_unique<FaultySink>(&bytes, kNever)).ok());
  return bytes;
}

struct ReadBack {
  std::vector<Event> events;
  LogStatus status;
};

ReadBack ReadAll(std::unique_ptr<ByteSource> source) {
  auto reader = LogReader::Open(std::move(source), "mem.mlog");
  REQUIRE(reader.ok());
  ReadBack back;
  Event event;
  while ((*reader)->Next(&event)) back.events.push_back(event);
  back.status = (*reader)->status();
  return back;
}

TEST_CASE("A log written through the file interface has the bytes of a file written whole") {
  const std::string path = "/tmp/medea_log_io_fault_" + std::to_string(::getpid()) + ".mlog";
  {
    auto writer = LogWriter::Create(path, SomeHeader(), SmallFrames());
    REQUIRE(writer.ok());
    for (const Event& e : SomeEvents()) (*writer)->Record(e);
    REQUIRE((*writer)->Finish().ok());
  }
  auto file = OpenFileSource(path);
  REQUIRE(file.ok());
  std::string on_disk((*file)->size(), '\0');
  REQUIRE(*ReadFully(**file, 0, on_disk.data(), on_disk.size()) == on_disk.size());
  std::remove(path.c_str());
  CHECK(on_disk == WholeLog());
}

TEST_CASE("Short writes are completed: the bytes do not change") {
  const std::string whole = WholeLog();
  for (std::size_t chunk : {1, 3, 40, 41}) {
    std::string bytes;
    REQUIRE(WriteSomeLog(std::make_unique<FaultySink>(&bytes, chunk)).ok());
    INFO("chunk " << chunk);
    CHECK(bytes == whole);
  }
}

TEST_CASE("Short reads still read the whole log") {
  const std::string whole = WholeLog();
  for (std::size_t chunk : {1, 7, 40, 4096}) {
    INFO("chunk " << chunk);
    const ReadBack back = ReadAll(std::make_unique<FaultySource>(whole, chunk));
    CHECK(back.status.end == LogEnd::kComplete);
    CHECK(back.events == SomeEvents());
  }
}

TEST_CASE("A read error is reported as a read error, with the events before it") {
  const std::string whole = WholeLog();
  const std::vector<Event> events = SomeEvents();
  auto index = LogReader::Open(std::make_unique<FaultySource>(whole, kNever), "mem.mlog");
  REQUIRE(index.ok());
  std::vector<FrameInfo> frames;
  FrameInfo frame;
  while ((*index)->SkipFrame(&frame)) frames.push_back(frame);
  REQUIRE(frames.size() == 7);  // 40 events in frames of 6

  for (const FrameInfo& f : frames) {
    for (std::uint64_t into : {std::uint64_t{0}, std::uint64_t{20}, f.size - 1}) {
      INFO("frame " << f.index << ", " << into << " bytes into it");
      const ReadBack back = ReadAll(std::make_unique<FaultySource>(whole, 5, f.offset + into));
      CHECK(back.status.end == LogEnd::kCorrupt);  // never kTruncated: the file may hold more
      CHECK(back.status.offset == f.offset);
      // The offset named is that of the read that failed: the frame's header, or its payload.
      const std::uint64_t read_at = f.offset + (into < kFrameHeaderSize ? 0 : kFrameHeaderSize);
      CHECK(back.status.message ==
            "mem.mlog: read error at offset " + std::to_string(read_at) +
                ": Input/output error: the file could not be read there (not damage found in "
                "the log)");
      CHECK(back.events == std::vector<Event>(events.begin(),
                                              events.begin() + static_cast<long>(f.first_event)));
    }
  }
  SECTION("in the file header, Open fails") {
    auto reader = LogReader::Open(std::make_unique<FaultySource>(whole, kNever, 10), "mem.mlog");
    REQUIRE_FALSE(reader.ok());
    CHECK(reader.error() == "mem.mlog: cannot read the file header: Input/output error");
  }
}

TEST_CASE("A write error is reported and leaves a log whose good prefix reads back") {
  const std::string whole = WholeLog();
  const std::vector<Event> events = SomeEvents();
  const std::uint64_t header_end =
      kFileHeaderFixedSize +
      DecodeFixed32(reinterpret_cast<const std::uint8_t*>(whole.data()) + 12);
  for (std::uint64_t fail_after = 0; fail_after < whole.size(); ++fail_after) {
    INFO("the disk fills after " << fail_after << " bytes");
    std::string bytes;
    Result<Ok> finish = WriteSomeLog(std::make_unique<FaultySink>(&bytes, 7, fail_after));
    REQUIRE_FALSE(finish.ok());
    CHECK(finish.error() == "mem.mlog: write failed: No space left on device");
    REQUIRE(bytes == whole.substr(0, fail_after));

    auto reader = LogReader::Open(std::make_unique<FaultySource>(bytes, kNever), "mem.mlog");
    if (!reader.ok()) {  // cut inside the file header: refused, never misread
      CHECK(fail_after < header_end);
      continue;
    }
    ReadBack back;
    Event event;
    while ((*reader)->Next(&event)) back.events.push_back(event);
    back.status = (*reader)->status();
    CHECK(back.status.end == LogEnd::kTruncated);
    REQUIRE(back.events.size() <= events.size());
    CHECK(back.events ==
          std::vector<Event>(events.begin(), events.begin() + static_cast<long>(back.events.size())));
  }
}

TEST_CASE("A close error is reported by Finish") {
  std::string bytes;
  Result<Ok> finish = WriteSomeLog(std::make_unique<FaultySink>(&bytes, kNever, kNever, true));
  REQUIRE_FALSE(finish.ok());
  CHECK(finish.error() == "mem.mlog: close failed: Input/output error");
  CHECK(bytes == WholeLog());
}

}  // namespace
}  // namespace medea
