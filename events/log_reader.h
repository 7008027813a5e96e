// LogReader: streams the events of a log (events/log_format.h, docs/log_format.md) frame by
// frame, and says how the log ends.
//
// A log ends in one of three ways (truncated is not corrupt: docs/log_format.md,
// "How a reader ends"):
//   complete   the trailer was read and nothing follows it;
//   truncated  the file stops early (a crash, a full disk, a copy in progress): every complete
//              frame before the cut was read, and `offset` is where the incomplete tail starts;
//   corrupt    a frame failed a check (checksum, length, decompression, decoding, unknown tag,
//              a frame that starts before the frame ahead of it ends):
//              `offset` is where that frame starts and `message` says what was wrong. Reading
//              stops there; the events before it are good.
//              An I/O error while reading ends reading the same way (corrupt, at the frame being
//              read), with a message that says "read error" rather than naming a damaged frame:
//              not truncated, since the file may hold more, and a log that could not be read to
//              its end must not pass for the prefix of an unfinished run.
// A frame's events are decoded and checked in full before the first is returned, so a damaged
// frame never yields an event. Buffers are bounded by the format's limits whatever the file
// says. A file whose header is unreadable (not a log, cut inside the header, a newer major
// version) fails Open() instead.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/result.h"
#include "events/byte_io.h"
#include "events/event.h"
#include "events/log_format.h"

namespace medea {

struct FrameHeader;  // events/frame_reading.h

enum class LogEnd {
  kNotYet,     // still reading
  kComplete,
  kTruncated,
  kCorrupt,
};

struct LogStatus {
  LogEnd end = LogEnd::kNotYet;
  std::uint64_t frames = 0;  // events frames read (or skipped over with SkipFrame)
  std::uint64_t events = 0;  // events in those frames
  std::uint64_t skipped_unknown = 0;  // events of kinds this build does not know (newer minor)
  std::uint64_t offset = 0;  // truncated: end of the valid prefix; corrupt: the bad frame
  std::string message;       // empty while reading; a sentence for the user otherwise
};

// Where a frame sits and what it covers, from its (checksummed) frame header.
struct FrameInfo {
  std::uint64_t offset = 0;       // of the frame header in the file
  std::uint64_t size = 0;         // frame header + payload bytes
  std::uint64_t index = 0;        // 0 for the first events frame
  std::uint64_t first_event = 0;  // index in the log of the frame's first event
  std::uint32_t event_count = 0;
  Time first_time = 0;
  Time last_time = 0;
};

// Where a snapshot frame (since format 1.1) sits, from its checked frame header and payload
// checksum; its content is read by LogReader::ReadSnapshot.
struct SnapshotInfo {
  std::uint64_t offset = 0;  // of the frame header; the log up to here holds the events before it
  std::uint64_t size = 0;    // frame header + payload bytes
  Time time = 0;
  std::uint64_t frames_before = 0;  // events frames before it
  std::uint64_t events_before = 0;  // events before it
};

// A snapshot's content: the engine's state after `generation` checkpoints, at `time`.
struct SnapshotContents {
  Time time = 0;
  std::uint32_t generation = 0;
  std::vector<std::uint8_t> state;
};

class LogReader {
 public:
  // Opens `path` and reads its header. Errors name the file and say what is wrong: "not a
  // medea log (bad magic)", "log format 2.0 is newer than this medea reads (1.x); upgrade
  // medea", a header that is cut short or fails its checksum.
  static Result<std::unique_ptr<LogReader>> Open(const std::string& path);
  // The same over any source (tests inject short reads and errors); `name` stands for the path.
  static Result<std::unique_ptr<LogReader>> Open(std::unique_ptr<ByteSource> source,
                                                 const std::string& name);
  ~LogReader();

  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  const LogHeader& header() const { return header_; }
  std::uint64_t file_size() const { return file_size_; }
  // How reading ended so far; end == kNotYet until Next/ReadFrame/SkipFrame returns false.
  const LogStatus& status() const { return status_; }

  // The next event, in log order. False at the end of the log; then see status().
  bool Next(Event* event);

  // The next events frame as a whole (discarding whatever Next() had not yet returned of the
  // current one): replaces *events with its events. False at the end of the log.
  bool ReadFrame(FrameInfo* info, std::vector<Event>* events);

  // Like ReadFrame but checks only the framing and checksums, without decompressing: for
  // building an index fast. A payload that would not decode is found when it is read.
  bool SkipFrame(FrameInfo* info);

  // The snapshot frames stepped over so far (by Next, ReadFrame or SkipFrame), in log order.
  const std::vector<SnapshotInfo>& snapshots() const { return snapshots_; }
  // Reads, checks and decodes one of them. An error says what is wrong with the frame.
  Result<SnapshotContents> ReadSnapshot(const SnapshotInfo& snapshot);

  // Continues reading at a frame found earlier (by ReadFrame, SkipFrame or IndexLog on this
  // file); counts in status() continue from that frame. The frame is checked again when read.
  void Seek(const FrameInfo& frame);

 private:
  LogReader(std::unique_ptr<ByteSource> source, std::string path);
  Result<Ok> ReadHeader();
  Result<Ok> ReadHeaderBytes(std::uint64_t offset, void* data, std::size_t size);

  // Reads and checks the frame at pos_. Decodes it into *events unless events is null. The steps
  // below read the bytes of the frame at pos_ and check them with events/frame_reading.h; each
  // returns false once the log has ended there (then see status_).
  bool NextFrame(FrameInfo* info, std::vector<Event>* events);
  bool ReadFrameHeader(FrameHeader* frame);  // and that the whole frame is in the file
  bool ReadPayload(const FrameHeader& frame);  // into compressed_
  bool Decompress(const FrameHeader& frame);   // compressed_ into message_
  bool ReadTrailer(const FrameHeader& frame);  // always false: the log ends, complete or not
  void NoteSnapshot(const FrameHeader& frame);
  bool newer_minor() const { return header_.format_minor > kFormatMinor; }
  bool ReadAt(std::uint64_t offset, void* data, std::size_t size);
  bool Truncated(std::string message);
  bool Corrupt(std::uint64_t frame_offset, std::string message);
  bool ReadFailed(std::uint64_t offset, const std::string& error);

  std::unique_ptr<ByteSource> source_;
  const std::string path_;
  const std::uint64_t file_size_;
  LogHeader header_;
  LogStatus status_;
  std::uint64_t pos_ = 0;
  Time previous_last_time_ = 0;  // of the events frame read last (checked once one was read)

  std::vector<std::uint8_t> compressed_;
  std::vector<std::uint64_t> message_;  // 8-byte aligned, as Cap'n Proto requires
  std::vector<Event> current_;          // the frame Next() is returning
  std::size_t cursor_ = 0;
  std::vector<SnapshotInfo> snapshots_;

  struct Decompressor;
  std::unique_ptr<Decompressor> decompressor_;
};

// The whole log in memory. Fails only when Open() does; a truncated or corrupt log gives the
// events of its good prefix and says how it ended in `status`.
struct LogContents {
  LogHeader header;
  std::vector<Event> events;
  LogStatus status;
};
Result<LogContents> ReadLog(const std::string& path);

// Every frame's place and time span, without decompressing (see LogReader::SkipFrame). For
// diff, which compares checkpoints (each closes a frame) to skip ahead to the first divergence.
struct LogIndex {
  LogHeader header;
  std::vector<FrameInfo> frames;
  std::vector<SnapshotInfo> snapshots;
  LogStatus status;
};
Result<LogIndex> IndexLog(const std::string& path);

// The events frame right after a snapshot, to Seek to: the indexed one, or, when the log ends
// there (cut, or a snapshot last), where the next would start, so that reading on says how the
// log ends.
FrameInfo FrameAfter(const LogIndex& index, const SnapshotInfo& snapshot);

}  // namespace medea
