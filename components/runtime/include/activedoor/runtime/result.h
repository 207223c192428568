// Errors as values: Status for operations without a result, Expected<T> for those with one.
// Used at every boundary where failure is normal (bad config, a port that cannot be created).
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace activedoor::runtime {

struct Error {
  std::string message;  // what failed, where and why, ready to show to a user
};

class Status {
 public:
  Status() = default;
  Status(Error error)
      : error_(std::move(error.message)), ok_(false) {}  // NOLINT: implicit by design

  static Status Ok() { return {}; }
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const std::string& message() const { return error_; }

 private:
  std::string error_;
  bool ok_ = true;
};

template <class T>
class Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}      // NOLINT: implicit by design
  Expected(Error error) : value_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(value_); }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<T>(value_); }
  const T& value() const { return std::get<T>(value_); }
  T& operator*() { return value(); }
  T* operator->() { return &value(); }
  const std::string& message() const { return std::get<Error>(value_).message; }
  Status status() const { return ok() ? Status::Ok() : Status(std::get<Error>(value_)); }

 private:
  std::variant<T, Error> value_;
};

}  // namespace activedoor::runtime
