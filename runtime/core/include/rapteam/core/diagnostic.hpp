// Load errors in plans, rosters and scenarios: each names FILE:LINE:COL, what was found and what
// was expected. A file with any error is rejected whole.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <rapteam/core/did_you_mean.hpp>  // every reporter of diagnostics suggests names
#include <rapteam/core/source_location.hpp>

namespace rapteam {

struct Diagnostic {
  /// An error rejects the file; a warning (a roster capability no plan uses) is printed and
  /// changes nothing.
  enum class Severity { Error, Warning };

  SourceLocation where;
  std::string message;
  Severity severity = Severity::Error;

  /// "FILE:LINE:COL: error: MESSAGE" (or "warning:"), the one format every tool prints.
  std::string str() const;
};

/// The result of loading a file: the model, or every error found (never both).
template <typename T>
struct [[nodiscard]] Loaded {
  std::optional<T> value;
  std::vector<Diagnostic> errors;

  bool ok() const { return value.has_value() && errors.empty(); }
  explicit operator bool() const { return ok(); }
  /// The model; throws LoadError with the diagnostics when loading failed.
  T& get();
};

/// Thrown by Loaded::get() and by APIs that cannot return a Loaded: a mistake in a file the user
/// must fix (as opposed to a run-time fault).
class LoadError : public std::runtime_error {
 public:
  explicit LoadError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

template <typename T>
T& Loaded<T>::get() {
  if (!ok()) {
    throw LoadError(errors);
  }
  return *value;
}

/// Orders diagnostics as every tool prints them: by file in the order of `file_order` (files not
/// in it after those, in no order among themselves), then by line and column; diagnostics at the
/// same place keep their order. With no `file_order`, by line and column alone.
void sort_diagnostics(std::vector<Diagnostic>& diagnostics,
                      const std::vector<std::string>& file_order = {});

}  // namespace rapteam
