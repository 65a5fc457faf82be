#pragma once
/// \file
/// Result<T>: the outcome of an operation on user input (Jolt's Result). Either a value or a
/// one-line error message meant for the user ("bunny.off: 12 boundary edges (mesh is open)").

#include <optional>
#include <string>
#include <utility>

#include "ssv/geometry/assert.h"

namespace ssv {

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT(implicit)
  static Result failure(std::string message) {
    Result r;
    r.error_ = std::move(message);
    return r;
  }
  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const std::string& error() const { return error_; }
  T& value() {
    SSV_ASSERT(ok());
    return *value_;
  }
  const T& value() const {
    SSV_ASSERT(ok());
    return *value_;
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }

 private:
  Result() = default;
  std::optional<T> value_;
  std::string error_;
};

/// A Result with no value: success, or an error message.
class [[nodiscard]] Status {
 public:
  Status() = default;
  static Status failure(std::string message) {
    Status s;
    s.error_ = std::move(message);
    s.failed_ = true;
    return s;
  }
  bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  const std::string& error() const { return error_; }

 private:
  std::string error_;
  bool failed_ = false;
};

}  // namespace ssv
