// LogWriter: an EventSink that writes the compressed event log (events/log_format.h,
// docs/log_format.md).
//
// Events are buffered in memory and written as one zstd frame each time a frame closes: at
// every CheckpointEvent, at options.frame_events events, or at ~kTargetFrameBytes. A closed
// frame goes to the file with write(2) at once, so a process killed at any moment (SIGKILL
// included) leaves a log whose every closed frame is readable; the reader calls such a log
// "truncated" and returns its events. Finish() writes the trailer that marks the log complete.
//
// Deterministic: the same header and events give the same bytes (no time, no host, no
// uninitialised bytes; zstd at a fixed level, single-threaded).
//
// Not thread-safe. Record() is on the simulator's hot path: it copies the event into a buffer
// and does the encoding work once per frame.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/result.h"
#include "events/byte_io.h"
#include "events/event_sink.h"
#include "events/log_format.h"

namespace medea {

struct LogWriterOptions {
  int zstd_level = kDefaultZstdLevel;
  std::uint32_t frame_events = kDefaultFrameEvents;  // 1 ..= kMaxFrameEvents
};

class LogWriter final : public EventSink {
 public:
  // Creates (or truncates) `path` and writes the file header. header.format_* are ignored.
  static Result<std::unique_ptr<LogWriter>> Create(const std::string& path,
                                                   const LogHeader& header,
                                                   const LogWriterOptions& options = {});
  // Goes on writing the log at `path` after its first `offset` bytes (cut there), which hold
  // the file header and whole frames with `events` events in `frames` events frames: a resumed
  // run, whose log then ends exactly as if it had never stopped.
  static Result<std::unique_ptr<LogWriter>> Continue(const std::string& path, std::uint64_t offset,
                                                     std::uint64_t events, std::uint64_t frames,
                                                     const LogWriterOptions& options = {});
  // The same over any sink (tests inject short writes and errors); `name` stands for the path.
  static Result<std::unique_ptr<LogWriter>> Create(std::unique_ptr<ByteSink> sink,
                                                   const std::string& name,
                                                   const LogHeader& header,
                                                   const LogWriterOptions& options = {});

  // Without Finish(), closes the pending frame and the file but writes no trailer: the log
  // reads as truncated, so an unfinished run is never mistaken for a complete one.
  ~LogWriter() override;

  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // REQUIRES: Finish() not called. After a write error, events are dropped (see error()).
  // A birth may carry at most kMaxWeightsPerBirth weights (checked: more is our bug).
  void Record(const Event& event) override;

  // Writes a snapshot frame: the engine's state (Simulation::SaveState) at `time`, after
  // `generation` checkpoints. REQUIRES: no event pending, that is right after a CheckpointEvent
  // closed its frame, so that snapshots never change where frames end.
  void WriteSnapshot(Time time, std::uint32_t generation, std::span<const std::uint8_t> state);
  std::uint64_t snapshots_written() const { return snapshots_written_; }

  // Closes the pending frame, writes the trailer and closes the file. Reports the first write
  // error of the writer's life, if any. REQUIRES: called at most once.
  Result<Ok> Finish();

  // Test hook, the in-process stand-in for a crash: closes the file at once, dropping pending
  // events, so the file holds exactly the frames closed so far. The writer is finished.
  void Abandon();

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  std::uint64_t events_recorded() const { return events_recorded_; }
  std::uint64_t frames_written() const { return frames_written_; }
  std::uint64_t bytes_written() const { return bytes_written_; }

 private:
  struct Compressor;  // the zstd context, kept out of this header

  LogWriter(std::unique_ptr<ByteSink> sink, std::string path, const LogWriterOptions& options);
  // The checked options and the file header's bytes; an error names `path`.
  static Result<std::vector<std::uint8_t>> FileHeaderBytes(const std::string& path,
                                                           const LogHeader& header,
                                                           const LogWriterOptions& options);
  static Result<std::unique_ptr<LogWriter>> Start(std::unique_ptr<ByteSink> sink,
                                                  const std::string& path,
                                                  const LogWriterOptions& options,
                                                  const std::vector<std::uint8_t>& bytes);

  void CloseFrame();
  // Compresses message_ (a flat Cap'n Proto message) and writes one frame.
  void WriteFrame(std::uint32_t tag, std::uint32_t event_count, Time first_time, Time last_time);
  // Writes all of it, a short write continuing where it stopped; on an error sets error_.
  void WriteAll(const std::uint8_t* data, std::size_t size);
  void CloseFile();

  std::unique_ptr<ByteSink> sink_;  // null once closed
  const std::string path_;
  const LogWriterOptions options_;
  std::unique_ptr<Compressor> compressor_;
  bool finished_ = false;
  std::string error_;

  std::vector<Event> pending_;
  std::size_t pending_words_ = 0;  // upper bound of the pending frame's message size

  // Reused across frames so that steady-state writing allocates nothing but event copies.
  std::vector<std::uint64_t> scratch_;  // zeroed first segment for the message builder
  std::vector<std::uint8_t> message_;   // the flat message of the frame being written
  std::vector<std::uint8_t> out_;       // frame header + compressed payload

  std::uint64_t events_recorded_ = 0;
  std::uint64_t events_written_ = 0;
  std::uint64_t frames_written_ = 0;
  std::uint64_t bytes_written_ = 0;
  std::uint64_t snapshots_written_ = 0;
};

}  // namespace medea
