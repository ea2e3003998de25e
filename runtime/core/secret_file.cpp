#include <fstream>

#include <fmt/format.h>

#include <rapteam/core/secret_file.hpp>

namespace rapteam {

std::vector<std::string> read_secret_lines(const std::string& path, std::size_t count,
                                           std::size_t max_bytes) {
  using Problem = SecretFileError::Problem;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw SecretFileError(Problem::Unreadable, 0, fmt::format("'{}' cannot be read", path));
  }
  std::vector<std::string> lines;
  for (std::size_t n = 1; n <= count; ++n) {
    std::string line;
    bool ended = false;  // by '\n'
    char c = 0;
    // Character by character rather than std::getline, so that a huge file (a key file pointed at
    // the wrong thing) is refused after max_bytes + 2 bytes, not read whole.
    while (in.get(c)) {
      if (c == '\n') {
        ended = true;
        break;
      }
      line.push_back(c);
      if (line.size() > max_bytes + 1) {
        break;
      }
    }
    if (in.bad()) {
      throw SecretFileError(Problem::Unreadable, 0, fmt::format("'{}' cannot be read", path));
    }
    if (!ended && line.empty() && in.eof()) {
      throw SecretFileError(Problem::TooFewLines, n,
                            fmt::format("'{}' has no line {} (it has {})", path, n, n - 1));
    }
    if (!line.empty() && line.back() == '\r' && (ended || in.eof())) {
      line.pop_back();
    }
    if (line.size() > max_bytes) {
      throw SecretFileError(
          Problem::TooLong, n,
          fmt::format("'{}': line {} is longer than {} bytes", path, n, max_bytes));
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

std::string read_secret_line(const std::string& path, std::size_t max_bytes) {
  std::string line = std::move(read_secret_lines(path, 1, max_bytes).front());
  if (line.empty()) {
    throw SecretFileError(SecretFileError::Problem::EmptyLine, 1,
                          fmt::format("'{}' has an empty first line", path));
  }
  return line;
}

}  // namespace rapteam
