#include "events/log_writer.h"

#include <capnp/message.h>
#include <capnp/serialize.h>
#include <fmt/format.h>
#include <zstd.h>

#include <cstring>
#include <utility>

#include "common/check.h"
#include "common/coding.h"
#include "events/crc32c.h"
#include "events/event_codec.h"

namespace medea {
namespace {

// Serialises a built message (segment table + segments, capnp's standard framing) into *out.
void FlattenMessage(capnp::MessageBuilder& builder, std::vector<std::uint8_t>* out) {
  auto segments = builder.getSegmentsForOutput();
  out->resize(capnp::computeSerializedSizeInWords(segments) * sizeof(capnp::word));
  kj::ArrayOutputStream stream(kj::arrayPtr(reinterpret_cast<kj::byte*>(out->data()), out->size()));
  capnp::writeMessage(stream, segments);
}

}  // namespace

struct LogWriter::Compressor {
  Compressor() : cctx(ZSTD_createCCtx()) {}
  ~Compressor() { ZSTD_freeCCtx(cctx); }
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;
  ZSTD_CCtx* cctx;
};

Result<std::unique_ptr<LogWriter>> LogWriter::Create(const std::string& path,
                                                     const LogHeader& header,
                                                     const LogWriterOptions& options) {
  // Nothing is created for a header or options that cannot be written.
  Result<std::vector<std::uint8_t>> bytes = FileHeaderBytes(path, header, options);
  if (!bytes.ok()) return Error{bytes.error()};
  Result<std::unique_ptr<ByteSink>> sink = CreateFileSink(path);
  if (!sink.ok()) return Error{fmt::format("{}: cannot create log: {}", path, sink.error())};
  return Start(std::move(*sink), path, options, *bytes);
}

Result<std::unique_ptr<LogWriter>> LogWriter::Continue(const std::string& path,
                                                       std::uint64_t offset, std::uint64_t events,
                                                       std::uint64_t frames,
                                                       const LogWriterOptions& options) {
  Result<std::unique_ptr<ByteSink>> sink = OpenFileSinkAt(path, offset);
  if (!sink.ok()) return Error{fmt::format("{}: cannot continue log: {}", path, sink.error())};
  Result<std::unique_ptr<LogWriter>> writer = Start(std::move(*sink), path, options, {});
  if (!writer.ok()) return writer;
  (*writer)->events_written_ = events;
  (*writer)->events_recorded_ = events;
  (*writer)->frames_written_ = frames;
  (*writer)->bytes_written_ = offset;
  return writer;
}

void LogWriter::WriteSnapshot(Time time, std::uint32_t generation,
                              std::span<const std::uint8_t> state) {
  MEDEA_CHECK(!finished_ && pending_.empty());
  if (!ok()) return;
  {
    capnp::MallocMessageBuilder builder(state.size() / sizeof(capnp::word) + 16);
    auto snapshot = builder.initRoot<schema::Snapshot>();
    snapshot.setTime(time);
    snapshot.setGeneration(generation);
    snapshot.setState(kj::arrayPtr(state.data(), state.size()));
    FlattenMessage(builder, &message_);
  }
  if (message_.size() > kMaxFramePayloadBytes) {
    error_ = fmt::format("{}: a snapshot of {} bytes is more than a frame holds ({})", path_,
                         message_.size(), kMaxFramePayloadBytes);
    return;
  }
  WriteFrame(kFrameSnapshot, 0, time, time);
  if (ok()) ++snapshots_written_;
}

Result<std::unique_ptr<LogWriter>> LogWriter::Create(std::unique_ptr<ByteSink> sink,
                                                     const std::string& name,
                                                     const LogHeader& header,
                                                     const LogWriterOptions& options) {
  Result<std::vector<std::uint8_t>> bytes = FileHeaderBytes(name, header, options);
  if (!bytes.ok()) return Error{bytes.error()};
  return Start(std::move(sink), name, options, *bytes);
}

Result<std::vector<std::uint8_t>> LogWriter::FileHeaderBytes(const std::string& path,
                                                             const LogHeader& header,
                                                             const LogWriterOptions& options) {
  if (options.frame_events < 1 || options.frame_events > kMaxFrameEvents) {
    return Error{fmt::format("log writer: frame_events must be 1..{}, got {}", kMaxFrameEvents,
                             options.frame_events)};
  }
  if (options.zstd_level < ZSTD_minCLevel() || options.zstd_level > ZSTD_maxCLevel()) {
    return Error{fmt::format("log writer: zstd level must be {}..{}, got {}", ZSTD_minCLevel(),
                             ZSTD_maxCLevel(), options.zstd_level)};
  }

  std::vector<std::uint8_t> body;
  {
    capnp::MallocMessageBuilder builder;
    EncodeHeader(header, builder.initRoot<schema::Header>());
    FlattenMessage(builder, &body);
  }
  if (body.size() > kMaxHeaderBodyBytes) {
    return Error{fmt::format("{}: log header is {} bytes, more than the format's {} (is the "
                             "scenario text that large?)",
                             path, body.size(), kMaxHeaderBodyBytes)};
  }

  std::vector<std::uint8_t> bytes(kFileHeaderFixedSize + body.size());
  std::memcpy(bytes.data(), kMagic.data(), kMagicSize);
  EncodeFixed16(bytes.data() + 8, kFormatMajor);
  EncodeFixed16(bytes.data() + 10, kFormatMinor);
  EncodeFixed32(bytes.data() + 12, static_cast<std::uint32_t>(body.size()));
  std::memcpy(bytes.data() + kFileHeaderFixedSize, body.data(), body.size());
  std::uint32_t crc = Crc32c(bytes.data(), kHeaderCrcOffset);
  crc = Crc32cExtend(crc, body.data(), body.size());
  EncodeFixed32(bytes.data() + kHeaderCrcOffset, crc);
  return bytes;
}

Result<std::unique_ptr<LogWriter>> LogWriter::Start(std::unique_ptr<ByteSink> sink,
                                                    const std::string& path,
                                                    const LogWriterOptions& options,
                                                    const std::vector<std::uint8_t>& bytes) {
  std::unique_ptr<LogWriter> writer(new LogWriter(std::move(sink), path, options));
  writer->WriteAll(bytes.data(), bytes.size());
  if (!writer->ok()) {
    std::string message = writer->error();
    writer->Abandon();
    return Error{std::move(message)};
  }
  return writer;
}

LogWriter::LogWriter(std::unique_ptr<ByteSink> sink, std::string path,
                     const LogWriterOptions& options)
    : sink_(std::move(sink)),
      path_(std::move(path)),
      options_(options),
      compressor_(std::make_unique<Compressor>()) {
  pending_.reserve(options_.frame_events);
}

LogWriter::~LogWriter() {
  if (finished_) return;
  CloseFrame();
  CloseFile();
}

void LogWriter::Record(const Event& event) {
  MEDEA_CHECK(!finished_);
  ++events_recorded_;
  if (!ok()) return;
  const std::size_t words = EventWordsBound(event);
  if (const auto* birth = std::get_if<BirthEvent>(&event)) {
    MEDEA_CHECK(birth->weights.size() <= kMaxWeightsPerBirth);
  }
  pending_.push_back(event);
  pending_words_ += words;
  if (std::holds_alternative<CheckpointEvent>(event) || pending_.size() >= options_.frame_events ||
      pending_words_ * sizeof(capnp::word) >= kTargetFrameBytes) {
    CloseFrame();
  }
}

Result<Ok> LogWriter::Finish() {
  MEDEA_CHECK(!finished_);
  CloseFrame();
  if (ok()) {
    capnp::MallocMessageBuilder builder(16);
    auto trailer = builder.initRoot<schema::Trailer>();
    trailer.setEventCount(events_written_);
    trailer.setFrameCount(frames_written_);
    FlattenMessage(builder, &message_);
    WriteFrame(kFrameTrailer, 0, 0, 0);
  }
  CloseFile();
  if (!ok()) return Error{error_};
  return Ok{};
}

void LogWriter::Abandon() {
  pending_.clear();
  pending_words_ = 0;
  CloseFile();
}

void LogWriter::CloseFrame() {
  if (pending_.empty()) return;
  if (ok()) {
    const std::size_t words = kEventFrameOverheadWords + pending_words_;
    // The first segment is sized from an upper bound, so a frame is always one segment. (Were
    // the bound ever short, capnp would add a segment: still correct and still deterministic.)
    if (scratch_.size() < words) scratch_.assign(words, 0);
    {
      capnp::MallocMessageBuilder builder(
          kj::arrayPtr(reinterpret_cast<capnp::word*>(scratch_.data()), scratch_.size()));
      EncodeEventFrame(pending_, builder.initRoot<schema::EventFrame>());
      FlattenMessage(builder, &message_);
    }  // the builder re-zeroes the part of scratch_ it used
    MEDEA_CHECK(message_.size() <= kMaxFramePayloadBytes);
    const auto count = static_cast<std::uint32_t>(pending_.size());
    WriteFrame(kFrameEvents, count, EventTime(pending_.front()), EventTime(pending_.back()));
    if (ok()) {
      events_written_ += count;
      ++frames_written_;
    }
  }
  pending_.clear();
  pending_words_ = 0;
}

void LogWriter::WriteFrame(std::uint32_t tag, std::uint32_t event_count, Time first_time,
                           Time last_time) {
  const std::size_t bound = ZSTD_compressBound(message_.size());
  out_.resize(kFrameHeaderSize + bound);
  std::uint8_t* payload = out_.data() + kFrameHeaderSize;
  const std::size_t compressed = ZSTD_compressCCtx(compressor_->cctx, payload, bound,
                                                   message_.data(), message_.size(),
                                                   options_.zstd_level);
  if (ZSTD_isError(compressed)) {
    error_ = fmt::format("{}: zstd compression failed: {}", path_, ZSTD_getErrorName(compressed));
    return;
  }
  MEDEA_CHECK(compressed <= kMaxFrameCompressedBytes);
  std::uint8_t* h = out_.data();
  EncodeFixed32(h + 0, tag);
  EncodeFixed32(h + 4, static_cast<std::uint32_t>(compressed));
  EncodeFixed32(h + 8, static_cast<std::uint32_t>(message_.size()));
  EncodeFixed32(h + 12, event_count);
  EncodeFixed64(h + 16, static_cast<std::uint64_t>(first_time));
  EncodeFixed64(h + 24, static_cast<std::uint64_t>(last_time));
  EncodeFixed32(h + kFramePayloadCrcOffset, Crc32c(payload, compressed));
  EncodeFixed32(h + kFrameHeaderCrcOffset, Crc32c(h, kFrameHeaderCrcOffset));
  WriteAll(out_.data(), kFrameHeaderSize + compressed);
}

void LogWriter::WriteAll(const std::uint8_t* data, std::size_t size) {
  while (size > 0 && ok()) {
    Result<std::size_t> n = sink_->Write(data, size);
    if (!n.ok()) {
      error_ = fmt::format("{}: write failed: {}", path_, n.error());
      return;
    }
    data += *n;
    size -= *n;
    bytes_written_ += *n;
  }
}

void LogWriter::CloseFile() {
  finished_ = true;
  if (sink_ == nullptr) return;
  Result<Ok> closed = sink_->Close();
  if (!closed.ok() && ok()) error_ = fmt::format("{}: close failed: {}", path_, closed.error());
  sink_.reset();
}

}  // namespace medea
