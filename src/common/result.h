// Result<T>: a value or a message for the user. Two error channels: bad input comes back as a
// clear error naming the file, the key or line, and what was expected; our own bugs assert.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace medea {

struct Error {
  std::string message;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit on purpose
  Result(Error error) : error_(std::move(error.message)) {}  // NOLINT

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const std::string& error() const { return error_; }
  T& value() & { return *value_; }
  const T& value() const& { return *value_; }
  T&& value() && { return std::move(*value_); }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }
  T& operator*() { return *value_; }
  const T& operator*() const { return *value_; }

 private:
  std::optional<T> value_;
  std::string error_;
};

// For operations with no value.
struct Ok {};

}  // namespace medea
