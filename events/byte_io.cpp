#include "events/byte_io.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace medea {
namespace {

std::string ErrnoText() { return std::strerror(errno); }

class FileSource final : public ByteSource {
 public:
  FileSource(int fd, std::uint64_t size) : fd_(fd), size_(size) {}
  ~FileSource() override { ::close(fd_); }
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  std::uint64_t size() const override { return size_; }

  Result<std::size_t> ReadAt(std::uint64_t offset, void* data, std::size_t size) override {
    for (;;) {
      const ssize_t n = ::pread(fd_, data, size, static_cast<off_t>(offset));
      if (n >= 0) return static_cast<std::size_t>(n);
      if (errno != EINTR) return Error{ErrnoText()};
    }
  }

 private:
  const int fd_;
  const std::uint64_t size_;
};

class FileSink final : public ByteSink {
 public:
  explicit FileSink(int fd) : fd_(fd) {}
  ~FileSink() override {
    if (fd_ >= 0) ::close(fd_);
  }
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;

  Result<std::size_t> Write(const void* data, std::size_t size) override {
    for (;;) {
      const ssize_t n = ::write(fd_, data, size);
      if (n >= 0) return static_cast<std::size_t>(n);
      if (errno != EINTR) return Error{ErrnoText()};
    }
  }

  Result<Ok> Close() override {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) return Error{ErrnoText()};
    return Ok{};
  }

 private:
  int fd_;
};

}  // namespace

Result<std::size_t> ReadFully(ByteSource& source, std::uint64_t offset, void* data,
                              std::size_t size) {
  auto* p = static_cast<std::uint8_t*>(data);
  std::size_t done = 0;
  while (done < size) {
    Result<std::size_t> n = source.ReadAt(offset + done, p + done, size - done);
    if (!n.ok()) return Error{n.error()};
    if (*n == 0) break;
    done += *n;
  }
  return done;
}

Result<std::unique_ptr<ByteSource>> OpenFileSource(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error{fmt::format("cannot open: {}", ErrnoText())};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const std::string message = fmt::format("cannot stat: {}", ErrnoText());
    ::close(fd);
    return Error{message};
  }
  return std::unique_ptr<ByteSource>(
      std::make_unique<FileSource>(fd, static_cast<std::uint64_t>(st.st_size)));
}

Result<std::unique_ptr<ByteSink>> OpenFileSinkAt(const std::string& path, std::uint64_t offset) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return Error{ErrnoText()};
  const auto at = static_cast<off_t>(offset);
  if (::ftruncate(fd, at) != 0 || ::lseek(fd, at, SEEK_SET) != at) {
    const std::string message = ErrnoText();
    ::close(fd);
    return Error{message};
  }
  return std::unique_ptr<ByteSink>(std::make_unique<FileSink>(fd));
}

Result<std::unique_ptr<ByteSink>> CreateFileSink(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Error{ErrnoText()};
  return std::unique_ptr<ByteSink>(std::make_unique<FileSink>(fd));
}

}  // namespace medea
