// Status and Result<T>: how the runtime reports failure. The runtime API never throws.
#pragma once

#include <cassert>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <variant>

namespace breakwave {

enum class StatusCode {
  ok = 0,
  invalid_argument,  // a setting or parameter out of range
  io_error,          // a file could not be opened, read or written
  corrupt_data,      // an asset failed validation (bad magic, checksum, bounds)
  unsupported,       // a future format version or a feature not built in
  out_of_memory,
  internal,
};

// A status is ok, or a code with a message that names what failed (file, key, offset).
class Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  static Status Ok() { return {}; }

  bool ok() const { return code_ == StatusCode::ok; }
  explicit operator bool() const { return ok(); }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::ok;
  std::string message_;
};

// A value or the status that explains why there is none.
template <typename T>
class Result {
 public:
  Result(T value) : data_(std::move(value)) {}         // NOLINT(implicit)
  Result(Status status) : data_(std::move(status)) {}  // NOLINT(implicit)
  Result(StatusCode code, std::string message) : data_(Status(code, std::move(message))) {}

  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }
  const Status& status() const {
    static_assert(sizeof(T) > 0);
    return ok() ? ok_status() : std::get<Status>(data_);
  }
  // value() of an error is a programming error: an assertion in debug builds, and in release
  // a message on stderr and std::abort() (never an exception across the API).
  T& value() & { return *checked(); }
  const T& value() const& { return *checked(); }
  T&& value() && { return std::move(*checked()); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  T* checked() const {
    T* v = std::get_if<T>(const_cast<std::variant<T, Status>*>(&data_));
    if (v == nullptr) {
      std::fprintf(stderr, "breakwave: Result::value() of an error: %s\n",
                   std::get<Status>(data_).message().c_str());
      assert(!"Result::value() of an error");
      std::abort();
    }
    return v;
  }
  static const Status& ok_status() {
    static const Status s;  // immutable, so not a mutable global
    return s;
  }
  std::variant<T, Status> data_;
};

}  // namespace breakwave
