// fdphong/result.hpp: the error tier for environment problems.
//
// fdphong has two tiers of errors (after GLFW): programmer misuse is an assert; problems of the
// environment (no GL 4.0, a shader the driver rejects, a file that does not parse) come back as a
// Result, whose error text names the problem, and are also sent to the Context's log callback.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace fdphong {

/// A failure: one human-readable message naming what failed and why.
struct Error {
  std::string message;
};

/// Either a value or an Error. Move-only values are supported.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}
  Result(Error error) : error_(std::move(error.message)) {}

  explicit operator bool() const { return value_.has_value(); }
  bool ok() const { return value_.has_value(); }

  T& value() & {
    assert(ok());
    return *value_;
  }
  const T& value() const& {
    assert(ok());
    return *value_;
  }
  T&& value() && {
    assert(ok());
    return std::move(*value_);
  }
  T* operator->() {
    assert(ok());
    return &*value_;
  }
  const T* operator->() const {
    assert(ok());
    return &*value_;
  }
  T& operator*() & {
    assert(ok());
    return *value_;
  }

  /// The error text; empty when ok().
  const std::string& error() const { return error_; }

 private:
  std::optional<T> value_;
  std::string error_;
};

/// Result of an operation with no value.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : failed_(true), error_(std::move(error.message)) {}
  static Status success() { return Status(); }

  explicit operator bool() const { return !failed_; }
  bool ok() const { return !failed_; }
  const std::string& error() const { return error_; }

 private:
  bool failed_ = false;
  std::string error_;
};

}  // namespace fdphong
