// Reading a secret (a sign-in token, a RAP's key, a broker's user name and password) from the
// first line(s) of the file a roster names, the same way for every one of them.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace rapteam {

/// Why a secret file could not be read; what() names the file and the problem in a sentence
/// ("'keys/b1.key' cannot be read"), which callers may replace by their own words.
class SecretFileError : public std::runtime_error {
 public:
  enum class Problem {
    Unreadable,   ///< no such file, or not readable
    TooFewLines,  ///< the file ends before the line wanted (an empty file has no first line)
    EmptyLine,    ///< read_secret_line only: the first line is empty
    TooLong,      ///< a line over the byte limit
  };
  SecretFileError(Problem problem, std::size_t line, const std::string& what)
      : std::runtime_error(what), problem_(problem), line_(line) {}
  Problem problem() const { return problem_; }
  /// The line (from 1) the problem is on; 0 for Unreadable.
  std::size_t line() const { return line_; }

 private:
  Problem problem_;
  std::size_t line_;
};

/// The first `count` lines of the file at `path`, each without its line end ('\n', and a '\r'
/// before it: a file written on Windows). A line may be empty; the last one wanted need not end
/// with '\n'. A line of more than `max_bytes` bytes (without its line end) is an error found
/// before more than max_bytes + 2 bytes of it are in memory. Throws SecretFileError.
std::vector<std::string> read_secret_lines(const std::string& path, std::size_t count,
                                           std::size_t max_bytes);

/// The secret on the first line of `path`: 1 to `max_bytes` bytes. Throws SecretFileError.
std::string read_secret_line(const std::string& path, std::size_t max_bytes);

}  // namespace rapteam
