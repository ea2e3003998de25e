// Reading a person's sign-in token from the file their roster entry names.
#include <fmt/format.h>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/core/secret_file.hpp>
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
  try {
    return read_secret_line(rap.web_token_file, kMaxTokenBytes);
  } catch (const SecretFileError& e) {
    if (e.problem() == SecretFileError::Problem::Unreadable) {
      throw error("cannot be read");
    }
    throw error(
        fmt::format("must hold the token (1 to {} bytes) on its first line", kMaxTokenBytes));
  }
}

}  // namespace rapteam::web
