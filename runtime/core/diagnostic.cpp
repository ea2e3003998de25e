#include <algorithm>
#include <cctype>
#include <numeric>

#include <fmt/format.h>

#include <rapteam/core/diagnostic.hpp>

namespace rapteam {

std::string Diagnostic::str() const {
  return fmt::format("{}: error: {}", where.str(), message);
}

namespace {

std::string join_first(const std::vector<Diagnostic>& diagnostics) {
  if (diagnostics.empty()) {
    return "load failed";
  }
  std::string text = diagnostics.front().str();
  if (diagnostics.size() > 1) {
    text += fmt::format(" (and {} more)", diagnostics.size() - 1);
  }
  return text;
}

// Edit distance with adjacent transpositions (optimal string alignment), case-insensitive: a
// swapped pair ("Nmae") is one typo, not two. Names are short, so the quadratic table is fine.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  auto same = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) ==
           std::tolower(static_cast<unsigned char>(y));
  };
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) {
    d[i][0] = i;
  }
  for (std::size_t j = 0; j <= b.size(); ++j) {
    d[0][j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (same(a[i - 1], b[j - 1]) ? 0 : 1)});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1])) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

LoadError::LoadError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_first(diagnostics)), diagnostics_(std::move(diagnostics)) {}

std::optional<std::string> did_you_mean(const std::string& word,
                                        const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    if (!best || d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  // A likely typo: at most a third of the word changed, and never the whole of a short word. A
  // difference in letter case alone ("and" for "AND") is a typo too.
  if (best && *best != word && best_distance <= std::max<std::size_t>(1, word.size() / 3)) {
    return best;
  }
  return std::nullopt;
}

}  // namespace rapteam
