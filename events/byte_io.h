// The file under the log writer and reader: ByteSink takes the writer's bytes in order,
// ByteSource gives the reader bytes at any offset. The real ones are files (OpenFileSource,
// CreateFileSink); tests put their own underneath to inject short reads, short writes and I/O
// errors. Errors are the system's sentence ("Input/output error"); the log says which file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "common/result.h"

namespace medea {

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // The size the source had when opened: the reader reads up to it, not past.
  virtual std::uint64_t size() const = 0;
  // Reads up to `size` bytes at `offset` into data: how many were read, which may be fewer
  // (a short read), and is 0 only at the end of the source.
  virtual Result<std::size_t> ReadAt(std::uint64_t offset, void* data, std::size_t size) = 0;
};

class ByteSink {
 public:
  virtual ~ByteSink() = default;
  // Appends up to `size` (> 0) bytes: how many were written, at least 1 unless an error.
  virtual Result<std::size_t> Write(const void* data, std::size_t size) = 0;
  // Called once, last.
  virtual Result<Ok> Close() = 0;
};

// Reads until `size` bytes or the end of the source: how many were read (fewer only at the end).
Result<std::size_t> ReadFully(ByteSource& source, std::uint64_t offset, void* data,
                              std::size_t size);

// Errors say "cannot open: ..." or "cannot stat: ..." (the caller names the file).
Result<std::unique_ptr<ByteSource>> OpenFileSource(const std::string& path);
// Creates or truncates `path`. The error is the system's sentence alone.
Result<std::unique_ptr<ByteSink>> CreateFileSink(const std::string& path);
// Opens an existing file for writing, cut to its first `offset` bytes, writing from there.
Result<std::unique_ptr<ByteSink>> OpenFileSinkAt(const std::string& path, std::uint64_t offset);

}  // namespace medea
