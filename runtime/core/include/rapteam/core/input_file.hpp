// Reading a command's whole input file (or standard input) with a size limit, so that a huge or
// endless input (/dev/zero, a mistaken path) is refused after max_bytes + 1 bytes instead of
// filling memory. Used by the JSON commands (`rapteam sdv`, `rapteam frame`); the XML loaders
// have their own limit (xml::ParseOptions::max_bytes).
#pragma once

#include <cstddef>
#include <string>

namespace rapteam {

/// What read_input_file() gives: the text, or why there is none.
struct InputFile {
  enum class Status { ok, cannot_read, too_large };
  Status status = Status::ok;
  std::string text;   ///< the whole input when ok
  std::string error;  ///< when not ok: "FILE is a directory, not a file", "FILE: larger than ..."

  [[nodiscard]] bool ok() const { return status == Status::ok; }
};

/// Reads `path` ("-": standard input) whole. Refuses a directory, a file that cannot be opened or
/// read (with the system's reason), and an input longer than `max_bytes` (reading stops at
/// max_bytes + 1 bytes, so memory stays bounded whatever the input). Never throws, short of
/// running out of memory for max_bytes.
[[nodiscard]] InputFile read_input_file(const std::string& path, std::size_t max_bytes);

/// "64 MiB", "4 KiB", "100 bytes": a byte count as people read it in a message.
[[nodiscard]] std::string byte_count_text(std::size_t bytes);

}  // namespace rapteam
