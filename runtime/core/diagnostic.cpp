#include <algorithm>
#include <map>
#include <string_view>
#include <tuple>

#include <fmt/format.h>

#include <rapteam/core/diagnostic.hpp>

namespace rapteam {

std::string Diagnostic::str() const {
  return fmt::format("{}: {}: {}", where.str(), severity == Severity::Warning ? "warning" : "error",
                     message);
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

}  // namespace

LoadError::LoadError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_first(diagnostics)), diagnostics_(std::move(diagnostics)) {}

void sort_diagnostics(std::vector<Diagnostic>& diagnostics,
                      const std::vector<std::string>& file_order) {
  std::map<std::string_view, std::size_t> order;
  for (std::size_t i = 0; i < file_order.size(); ++i) {
    order.emplace(file_order[i], i);
  }
  auto rank = [&](const Diagnostic& d) {
    const auto it = order.find(d.where.file);
    return std::make_tuple(it == order.end() ? file_order.size() : it->second, d.where.line,
                           d.where.column);
  };
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [&](const Diagnostic& a, const Diagnostic& b) { return rank(a) < rank(b); });
}

}  // namespace rapteam
