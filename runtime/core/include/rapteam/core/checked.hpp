// A value or the reason there is none: what a validating constructor or reader returns when bad
// input is a normal event (a user's polygon, a user's JSON request), so that callers must look
// before they use. The one such type outside file loading: camera::Checked and
// sdv::ParsedRequest are this.
//
// Why Loaded<T> (rapteam/core/diagnostic.hpp) is not this type: a loader reports every mistake of
// a file at once, each at its FILE:LINE:COL, and builds the result up in place (errors appended
// while the model is read, then moved out); Checked carries one message with no location, for
// input that has no lines (JSON from a program, numbers from an API). Folding both into one
// template would give every JSON reader a vector of located diagnostics it cannot fill, or every
// loader a single string; each would then convert at its edge. Two shapes, one of each.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace rapteam {

/// Thrown by Checked::value() when there is no value, and by library functions given input that
/// breaks their documented preconditions: a mistake the caller can fix.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Either a T or an error message (never both).
template <typename T>
class [[nodiscard]] Checked {
 public:
  Checked(T value) : value_(std::move(value)) {}  // NOLINT: implicit on purpose
  static Checked failure(std::string message) { return Checked(std::move(message), 0); }

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  /// The error message; empty when ok().
  const std::string& error() const { return error_; }
  /// The value; throws InputError carrying error() when there is none.
  const T& value() const& {
    if (!value_) {
      throw InputError(error_);
    }
    return *value_;
  }
  T&& value() && {
    if (!value_) {
      throw InputError(error_);
    }
    return std::move(*value_);
  }

 private:
  Checked(std::string message, int /*tag*/) : error_(std::move(message)) {}
  std::optional<T> value_;
  std::string error_;
};

}  // namespace rapteam
