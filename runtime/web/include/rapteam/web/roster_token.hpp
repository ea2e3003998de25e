// A person's sign-in token from the roster (issue 15, "each person signs in with a token from the
// roster"): <Web TokenFile="..."/> in their <Rap> names a file beside the roster whose first line
// is the token. The roster never holds the token itself, and the token is never logged.
#pragma once

#include <string>

#include <rapteam/top/roster_model.hpp>

namespace rapteam::web {

/// The token in `rap`'s <Web TokenFile>: the file's first line without its line end (a trailing
/// carriage return is dropped), 1 to 1024 bytes. Empty when the RAP names no <Web>. Throws
/// LoadError located at the <Web> element when the file cannot be read or holds no token; the
/// message names the file, never its contents.
std::string read_token_file(const top::RapSpec& rap);

}  // namespace rapteam::web
