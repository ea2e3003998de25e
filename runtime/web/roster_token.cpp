// Reading a person's sign-in token from the file their roster entry names.
#include <fstream>

#include <fmt/format.h>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/web/roster_token.hpp>

namespace rapteam::web {

namespace {
constexpr std::size_t kMaxTokenBytes = 1024;
}

std::string read_token_file(const top::RapSpec& rap) {
  if (rap.web_token_file.empty()) {
    return {};
  }
  auto error = [&](const std::string& why) {
    return LoadError({{rap.web_where, fmt::format("RAP '{}': its web token file '{}' {}", rap.id,
                                                  rap.web_token_file, why)}});
  };
  std::ifstream in(rap.web_token_file);
  if (!in) {
    throw error("cannot be read");
  }
  std::string token;
  std::getline(in, token);
  if (!token.empty() && token.back() == '\r') {
    token.pop_back();
  }
  if (token.empty() || token.size() > kMaxTokenBytes) {
    throw error(
        fmt::format("must hold the token (1 to {} bytes) on its first line", kMaxTokenBytes));
  }
  return token;
}

}  // namespace rapteam::web
