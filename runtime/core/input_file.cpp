#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <rapteam/core/input_file.hpp>

namespace rapteam {

namespace {

// Appends the stream's bytes to `out` until it ends or holds more than max_bytes; true if the
// stream had more than max_bytes. Chunked, so that the string grows with what is really there.
bool read_bounded(std::streambuf& in, std::size_t max_bytes, std::string& out) {
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  std::size_t have = 0;
  while (true) {
    const std::size_t want = std::min(kChunk, max_bytes + 1 - have);
    out.resize(have + want);
    const std::streamsize got = in.sgetn(out.data() + have, static_cast<std::streamsize>(want));
    have += got > 0 ? static_cast<std::size_t>(got) : 0;
    out.resize(have);
    if (have > max_bytes) {
      return true;
    }
    if (got < static_cast<std::streamsize>(want)) {
      return false;
    }
  }
}

}  // namespace

std::string byte_count_text(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0) {
    return std::to_string(bytes >> 20) + " MiB";
  }
  if (bytes >= (std::size_t{1} << 10) && bytes % (std::size_t{1} << 10) == 0) {
    return std::to_string(bytes >> 10) + " KiB";
  }
  return std::to_string(bytes) + " bytes";
}

InputFile read_input_file(const std::string& path, std::size_t max_bytes) {
  InputFile out;
  const std::string name = path == "-" ? "standard input" : path;
  const auto too_large = [&] {
    out.status = InputFile::Status::too_large;
    out.text.clear();
    out.text.shrink_to_fit();
    out.error = name + ": larger than the input limit of " + byte_count_text(max_bytes);
  };
  try {
    if (path == "-") {
      if (read_bounded(*std::cin.rdbuf(), max_bytes, out.text)) {
        too_large();
      }
      return out;
    }
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      out.status = InputFile::Status::cannot_read;
      out.error = path + " is a directory, not a file";
      return out;
    }
    std::filebuf file;
    errno = 0;
    if (file.open(path, std::ios::in | std::ios::binary) == nullptr) {
      out.status = InputFile::Status::cannot_read;
      out.error = "cannot read " + path + " (cannot open it" +
                  (errno != 0 ? ": " + std::string(std::strerror(errno)) : "") + ")";
      return out;
    }
    if (read_bounded(file, max_bytes, out.text)) {
      too_large();
    }
    return out;
  } catch (const std::ios_base::failure& e) {
    // A read error (EIO, a file that vanished): the stream library reports it by throwing.
    out.status = InputFile::Status::cannot_read;
    out.text.clear();
    out.error = "cannot read " + name + ": " + e.what();
    return out;
  }
}

}  // namespace rapteam
