#include "events/log_reader.h"

#include <fmt/format.h>
#include <zstd.h>

#include <array>
#include <cstring>
#include <utility>

#include "common/coding.h"
#include "events/crc32c.h"
#include "events/frame_reading.h"

namespace medea {

struct LogReader::Decompressor {
  Decompressor() : dctx(ZSTD_createDCtx()) {}
  ~Decompressor() { ZSTD_freeDCtx(dctx); }
  Decompressor(const Decompressor&) = delete;
  Decompressor& operator=(const Decompressor&) = delete;
  ZSTD_DCtx* dctx;
};

Result<std::unique_ptr<LogReader>> LogReader::Open(const std::string& path) {
  Result<std::unique_ptr<ByteSource>> source = OpenFileSource(path);
  if (!source.ok()) return Error{fmt::format("{}: {}", path, source.error())};
  return Open(std::move(*source), path);
}

Result<std::unique_ptr<LogReader>> LogReader::Open(std::unique_ptr<ByteSource> source,
                                                   const std::string& name) {
  std::unique_ptr<LogReader> reader(new LogReader(std::move(source), name));
  Result<Ok> header = reader->ReadHeader();
  if (!header.ok()) return Error{fmt::format("{}: {}", name, header.error())};
  return reader;
}

LogReader::LogReader(std::unique_ptr<ByteSource> source, std::string path)
    : source_(std::move(source)),
      path_(std::move(path)),
      file_size_(source_->size()),
      decompressor_(std::make_unique<Decompressor>()) {}

LogReader::~LogReader() = default;

Result<Ok> LogReader::ReadHeader() {
  std::uint8_t fixed[kFileHeaderFixedSize] = {};
  const std::size_t have =
      file_size_ < kFileHeaderFixedSize ? static_cast<std::size_t>(file_size_) : sizeof fixed;
  if (file_size_ == 0) return Error{"not a medea log (empty file)"};
  if (Result<Ok> read = ReadHeaderBytes(0, fixed, have); !read.ok()) return read;
  const std::size_t magic_have = have < kMagicSize ? have : kMagicSize;
  if (std::memcmp(fixed, kMagic.data(), magic_have) != 0) {
    return Error{"not a medea log (bad magic)"};
  }
  const auto truncated = [&] {
    return Error{fmt::format("truncated file header: the file has {} bytes, a log header at "
                             "least {}; the file was cut short",
                             file_size_, kFileHeaderFixedSize)};
  };
  if (have < 12) return truncated();
  header_.format_major = DecodeFixed16(fixed + 8);
  header_.format_minor = DecodeFixed16(fixed + 10);
  if (header_.format_major > kFormatMajor) {
    return Error{fmt::format("log format {}.{} is newer than this medea reads ({}.x); "
                             "upgrade medea",
                             header_.format_major, header_.format_minor, kFormatMajor)};
  }
  if (header_.format_major < kFormatMajor) {
    return Error{fmt::format("log format {}.{} is older than this medea reads ({}.x); read it "
                             "with the medea release that wrote it",
                             header_.format_major, header_.format_minor, kFormatMajor)};
  }
  if (have < kFileHeaderFixedSize) return truncated();
  const std::uint32_t body_length = DecodeFixed32(fixed + 12);
  if (body_length % 8 != 0 || body_length == 0 || body_length > kMaxHeaderBodyBytes) {
    return Error{fmt::format("damaged file header at offset 0: bad header length {} (a multiple "
                             "of 8 up to {})",
                             body_length, kMaxHeaderBodyBytes)};
  }
  if (file_size_ < kFileHeaderFixedSize + body_length) {
    return Error{fmt::format("truncated file header: it needs {} bytes, the file has {}; the "
                             "file was cut short",
                             kFileHeaderFixedSize + body_length, file_size_)};
  }
  message_.resize(body_length / 8);
  if (Result<Ok> read = ReadHeaderBytes(kFileHeaderFixedSize, message_.data(), body_length);
      !read.ok()) {
    return read;
  }
  std::uint32_t crc = Crc32c(fixed, kHeaderCrcOffset);
  crc = Crc32cExtend(crc, message_.data(), body_length);
  if (crc != DecodeFixed32(fixed + kHeaderCrcOffset)) {
    return Error{"damaged file header at offset 0: checksum mismatch"};
  }
  Result<Ok> body = DecodeHeaderBody(message_, &header_);
  if (!body.ok()) return Error{"damaged file header at offset 0: " + body.error()};
  pos_ = kFileHeaderFixedSize + body_length;
  return Ok{};
}

Result<Ok> LogReader::ReadHeaderBytes(std::uint64_t offset, void* data, std::size_t size) {
  Result<std::size_t> got = ReadFully(*source_, offset, data, size);
  if (!got.ok()) return Error{fmt::format("cannot read the file header: {}", got.error())};
  if (*got < size) return Error{"cannot read the file header: the file shrank while being read"};
  return Ok{};
}

bool LogReader::Next(Event* event) {
  while (cursor_ >= current_.size()) {
    FrameInfo info;
    cursor_ = 0;
    if (!NextFrame(&info, &current_)) {
      current_.clear();
      return false;
    }
  }
  *event = std::move(current_[cursor_++]);
  return true;
}

bool LogReader::ReadFrame(FrameInfo* info, std::vector<Event>* events) {
  current_.clear();
  cursor_ = 0;
  return NextFrame(info, events);
}

bool LogReader::SkipFrame(FrameInfo* info) {
  current_.clear();
  cursor_ = 0;
  return NextFrame(info, nullptr);
}

void LogReader::Seek(const FrameInfo& frame) {
  current_.clear();
  cursor_ = 0;
  status_ = LogStatus{};
  status_.frames = frame.index;
  status_.events = frame.first_event;
  pos_ = frame.offset;
  // The frame read before it ended no later than it starts (it was read in order once).
  previous_last_time_ = frame.first_time;
}

bool LogReader::NextFrame(FrameInfo* info, std::vector<Event>* events) {
  if (events != nullptr) events->clear();
  FrameHeader frame;
  // Loops only to step over frames of a tag this build does not know, in a newer-minor log:
  // checked, their length known, they are safe to step over.
  // Snapshot frames are stepped over the same way: they hold no events.
  const auto step_over = [](const FrameHeader& f) {
    return !f.known_tag() || f.tag == kFrameSnapshot;
  };
  do {
    if (status_.end != LogEnd::kNotYet) return false;
    if (!ReadFrameHeader(&frame) || !ReadPayload(frame)) return false;
    if (frame.tag == kFrameSnapshot) NoteSnapshot(frame);
    if (step_over(frame)) pos_ += frame.frame_size();
  } while (step_over(frame));
  if (frame.tag == kFrameTrailer) return ReadTrailer(frame);

  std::uint64_t skipped = 0;
  if (events != nullptr) {
    if (!Decompress(frame)) return false;
    Result<std::uint64_t> decoded = DecodeEventPayload(frame, message_, newer_minor(), events);
    if (!decoded.ok()) return Corrupt(pos_, decoded.error());
    skipped = *decoded;
  }
  // Frames follow each other in time (docs/log_format.md): two whole frames swapped (each
  // intact, the trailer's counts still right) show as one that starts before the end of the
  // one read before it.
  if (status_.frames > 0 && frame.first_time < previous_last_time_) {
    return Corrupt(pos_, fmt::format("frame {} starts at t={}, before frame {} ends (t={}): "
                                     "frames out of order",
                                     status_.frames, frame.first_time, status_.frames - 1,
                                     previous_last_time_));
  }
  *info = FrameInfo{.offset = pos_,
                    .size = frame.frame_size(),
                    .index = status_.frames,
                    .first_event = status_.events,
                    .event_count = frame.event_count,
                    .first_time = frame.first_time,
                    .last_time = frame.last_time};
  pos_ += frame.frame_size();
  previous_last_time_ = frame.last_time;
  ++status_.frames;
  status_.events += frame.event_count;
  status_.skipped_unknown += skipped;
  return true;
}

void LogReader::NoteSnapshot(const FrameHeader& frame) {
  // Seek may revisit frames: note each snapshot once.
  if (!snapshots_.empty() && snapshots_.back().offset >= pos_) return;
  snapshots_.push_back(SnapshotInfo{.offset = pos_,
                                    .size = frame.frame_size(),
                                    .time = frame.first_time,
                                    .frames_before = status_.frames,
                                    .events_before = status_.events});
}

Result<SnapshotContents> LogReader::ReadSnapshot(const SnapshotInfo& snapshot) {
  const auto fail = [&](const std::string& why) -> Result<SnapshotContents> {
    return Error{fmt::format("{}: snapshot frame at offset {}: {}", path_, snapshot.offset, why)};
  };
  std::array<std::uint8_t, kFrameHeaderSize> bytes;
  Result<std::size_t> got = ReadFully(*source_, snapshot.offset, bytes.data(), bytes.size());
  if (!got.ok()) return fail("read error: " + got.error());
  if (*got < bytes.size()) return fail("cut short");
  Result<FrameHeader> frame = ParseFrameHeader(bytes, newer_minor());
  if (!frame.ok()) return fail(frame.error());
  if (frame->tag != kFrameSnapshot) return fail("not a snapshot frame");
  std::vector<std::uint8_t> compressed(frame->compressed_length);
  got = ReadFully(*source_, snapshot.offset + kFrameHeaderSize, compressed.data(),
                  compressed.size());
  if (!got.ok()) return fail("read error: " + got.error());
  if (*got < compressed.size()) return fail("cut short");
  if (Result<Ok> crc = CheckPayloadChecksum(*frame, compressed); !crc.ok()) return fail(crc.error());
  std::vector<std::uint64_t> message;
  Result<Ok> inflated = DecompressPayload(decompressor_->dctx, *frame, compressed, &message);
  if (!inflated.ok()) return fail(inflated.error());
  Result<SnapshotPayload> payload = DecodeSnapshotPayload(*frame, message);
  if (!payload.ok()) return fail(payload.error());
  return SnapshotContents{payload->time, payload->generation, std::move(payload->state)};
}

bool LogReader::ReadFrameHeader(FrameHeader* frame) {
  const std::uint64_t offset = pos_;
  if (offset > file_size_) return Corrupt(offset, "frame offset beyond the end of the file");
  const std::uint64_t remaining = file_size_ - offset;
  if (remaining == 0) {
    return Truncated(fmt::format("the log ends after {} frames ({} events) without a "
                                 "trailer: the run did not finish",
                                 status_.frames, status_.events));
  }
  if (remaining < kFrameHeaderSize) {
    return Truncated(fmt::format("the log is cut {} bytes into the frame header at offset {}",
                                 remaining, offset));
  }
  std::array<std::uint8_t, kFrameHeaderSize> bytes;
  if (!ReadAt(offset, bytes.data(), bytes.size())) return false;
  Result<FrameHeader> parsed = ParseFrameHeader(bytes, newer_minor());
  if (!parsed.ok()) return Corrupt(offset, parsed.error());
  if (remaining < parsed->frame_size()) {
    return Truncated(fmt::format("the log is cut inside the frame at offset {} ({} of its {} "
                                 "bytes are present)",
                                 offset, remaining, parsed->frame_size()));
  }
  *frame = *parsed;
  return true;
}

bool LogReader::ReadPayload(const FrameHeader& frame) {
  compressed_.resize(frame.compressed_length);
  if (!ReadAt(pos_ + kFrameHeaderSize, compressed_.data(), compressed_.size())) return false;
  Result<Ok> checked = CheckPayloadChecksum(frame, compressed_);
  if (!checked.ok()) return Corrupt(pos_, checked.error());
  return true;
}

bool LogReader::Decompress(const FrameHeader& frame) {
  Result<Ok> done = DecompressPayload(decompressor_->dctx, frame, compressed_, &message_);
  if (!done.ok()) return Corrupt(pos_, done.error());
  return true;
}

bool LogReader::ReadTrailer(const FrameHeader& frame) {
  if (!Decompress(frame)) return false;
  Result<TrailerCounts> counts = DecodeTrailerPayload(message_);
  if (!counts.ok()) return Corrupt(pos_, counts.error());
  if (counts->events != status_.events || counts->frames != status_.frames) {
    return Corrupt(pos_, fmt::format("the trailer counts {} events in {} frames, the log holds "
                                     "{} in {}",
                                     counts->events, counts->frames, status_.events,
                                     status_.frames));
  }
  pos_ += frame.frame_size();
  if (pos_ != file_size_) {
    return Corrupt(pos_, fmt::format("{} unexpected bytes after the trailer", file_size_ - pos_));
  }
  status_.end = LogEnd::kComplete;
  status_.offset = pos_;
  status_.message =
      fmt::format("complete: {} events in {} frames", status_.events, status_.frames);
  return false;
}

bool LogReader::ReadAt(std::uint64_t offset, void* data, std::size_t size) {
  Result<std::size_t> got = ReadFully(*source_, offset, data, size);
  if (!got.ok()) return ReadFailed(offset, got.error());
  if (*got < size) {
    return Truncated(fmt::format("the file shrank to {} bytes while being read", offset + *got));
  }
  return true;
}

bool LogReader::Truncated(std::string message) {
  status_.end = LogEnd::kTruncated;
  status_.offset = pos_;
  status_.message = fmt::format("{}: truncated at offset {}: {}", path_, pos_, message);
  return false;
}

bool LogReader::Corrupt(std::uint64_t frame_offset, std::string message) {
  status_.end = LogEnd::kCorrupt;
  status_.offset = frame_offset;
  status_.message =
      fmt::format("{}: corrupt frame at offset {}: {}", path_, frame_offset, message);
  return false;
}

bool LogReader::ReadFailed(std::uint64_t offset, const std::string& error) {
  status_.end = LogEnd::kCorrupt;
  status_.offset = pos_;
  status_.message = fmt::format("{}: read error at offset {}: {}: the file could not be read "
                                "there (not damage found in the log)",
                                path_, offset, error);
  return false;
}

Result<LogContents> ReadLog(const std::string& path) {
  auto reader = LogReader::Open(path);
  if (!reader.ok()) return Error{reader.error()};
  LogContents contents;
  contents.header = (*reader)->header();
  Event event;
  while ((*reader)->Next(&event)) contents.events.push_back(std::move(event));
  contents.status = (*reader)->status();
  return contents;
}

Result<LogIndex> IndexLog(const std::string& path) {
  auto reader = LogReader::Open(path);
  if (!reader.ok()) return Error{reader.error()};
  LogIndex index;
  index.header = (*reader)->header();
  FrameInfo frame;
  while ((*reader)->SkipFrame(&frame)) index.frames.push_back(frame);
  index.status = (*reader)->status();
  index.snapshots = (*reader)->snapshots();
  return index;
}

FrameInfo FrameAfter(const LogIndex& index, const SnapshotInfo& snapshot) {
  if (snapshot.frames_before < index.frames.size()) return index.frames[snapshot.frames_before];
  FrameInfo end;
  end.offset = snapshot.offset + snapshot.size;
  end.index = snapshot.frames_before;
  end.first_event = snapshot.events_before;
  end.first_time = snapshot.time;
  end.last_time = snapshot.time;
  return end;
}

}  // namespace medea
