// What a component's subcommand of `rapteam` may rely on. Each component (sdv, camera, rescue)
// adds its own commands to the application through a function of its own; the program in
// runtime/apps/ only gathers them. A command reports failure by printing its own message to
// stderr and throwing CLI::RuntimeError with one of the exit statuses below. main.cpp turns every
// CLI11 parse error (an unknown option, a missing argument, a value out of range) into kExitUsage.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include <rapteam/core/diagnostic.hpp>

namespace rapteam::command {

/// Exit statuses, one convention for every command (README.md, `rapteam --help`).
inline constexpr int kExitOk = 0;      ///< success
inline constexpr int kExitFailed = 1;  ///< a check or a test failed, or the work could not be done
/// Bad usage: an unknown option, a missing argument, a value out of range, a file named on the
/// command line that does not exist.
inline constexpr int kExitUsage = 2;

/// The exit-status paragraph every command's --help ends with.
inline constexpr const char* kExitStatusHelp =
    "Exit status: 0 success, 1 a failed check or test (or the work could not be done), 2 bad "
    "usage (an unknown option, a value out of range, a missing file).";

/// Checks a 64-bit seed as written: a whole number from 0 to 18446744073709551615. CLI11 alone
/// reads "-1" and "99999999999999999999999" as 18446744073709551615 without a word.
inline CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (text.empty() || ec != std::errc() || ptr != end) {
          return "a seed is a whole number from 0 to 18446744073709551615; found '" + text + "'";
        }
        return {};
      },
      "SEED in [0 - 18446744073709551615]", "seed");
}

/// Every file of `files` that cannot be read (absent, or a directory) as
/// "FILE:1:1: error: cannot read the file: ..." on stderr, the message `rapteam validate` gives
/// for it, and then CLI::RuntimeError(kExitUsage): a file named on the command line that is not
/// there is bad usage. Returns when all of them can be read.
inline void require_readable_files(const std::vector<std::string>& files) {
  bool missing = false;
  for (const auto& file : files) {
    std::error_code ec;
    const bool directory = std::filesystem::is_directory(file, ec);
    const bool exists = !directory && std::filesystem::exists(file, ec);
    if (directory || !exists) {
      const std::string why = directory ? "is a directory, not a file"
                                        : "cannot read the file: No such file or directory";
      const Diagnostic d{SourceLocation{file, 1, 1}, why};
      std::fprintf(stderr, "%s\n", d.str().c_str());
      missing = true;
    }
  }
  if (missing) {
    throw CLI::RuntimeError(kExitUsage);
  }
}

/// A kind of document that a component loads and the runtime does not (the rescue component's
/// <Scenario>). `rapteam validate` hands it every file whose root element is `root_element`:
/// `check` appends every error to its second argument and returns how many files were valid.
struct DocumentType {
  std::string root_element;
  std::string one;   ///< "scenario": how the summary line names one such file
  std::string many;  ///< "scenarios"
  std::function<std::size_t(const std::vector<std::filesystem::path>&, std::vector<Diagnostic>&)>
      check;
};

}  // namespace rapteam::command
