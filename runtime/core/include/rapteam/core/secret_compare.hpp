// Comparing a secret a peer presents (a sign-in token, a RAP's key) with the one expected.
#pragma once

#include <string_view>

namespace rapteam {

/// Whether `given` equals `expected`, in time that depends on the lengths only, never on where the
/// two differ: a peer guessing a secret learns nothing from how long a refusal takes.
bool secrets_equal(std::string_view given, std::string_view expected);

}  // namespace rapteam
