#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/core/parameters.hpp>

namespace rapteam {

namespace {

std::optional<double> parse_number(std::string_view text) {
  double out = 0.0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(out)) {
    return std::nullopt;
  }
  return out;
}

std::optional<long long> parse_integer(std::string_view text) {
  long long out = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  if (text.empty() || ec != std::errc() || ptr != end) {
    return std::nullopt;
  }
  return out;
}

bool in_range(const ParameterSpec& p, double v) {
  return (p.low_open ? v > p.low : v >= p.low) && (p.high_open ? v < p.high : v <= p.high);
}

std::string join(const std::vector<std::string>& names) {
  return fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace

std::string_view to_string(ParameterType type) {
  switch (type) {
    case ParameterType::Text:
      return "text";
    case ParameterType::Number:
      return "number";
    case ParameterType::Integer:
      return "integer";
    case ParameterType::Words:
      return "words";
  }
  return "text";
}

std::string ParameterSpec::expectation() const {
  if (!expects.empty()) {
    return expects;
  }
  if (!choices.empty()) {
    return "one of " + join(choices);
  }
  switch (type) {
    case ParameterType::Text:
      return may_be_empty ? "any text" : "a non-empty text";
    case ParameterType::Words:
      return "names separated by white space";
    case ParameterType::Number:
    case ParameterType::Integer:
      break;
  }
  std::vector<std::string> bounds;
  if (std::isfinite(low)) {
    bounds.push_back(fmt::format("{} {}", low_open ? "greater than" : "at least", low));
  }
  if (std::isfinite(high)) {
    bounds.push_back(fmt::format("{} {}", high_open ? "less than" : "at most", high));
  }
  std::string out = type == ParameterType::Integer ? "a whole number" : "a number";
  if (!bounds.empty()) {
    out += " " + fmt::format("{}", fmt::join(bounds, " and "));
  }
  return out;
}

std::optional<std::string> ParameterSpec::check(std::string_view value) const {
  const auto wrong = [&] {
    return fmt::format("parameter '{}' must be {}; found '{}'", name, expectation(), value);
  };
  if (!choices.empty()) {
    if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
      return wrong();
    }
    return std::nullopt;
  }
  switch (type) {
    case ParameterType::Text:
    case ParameterType::Words:
      if (!may_be_empty && split_words(value).empty()) {
        return fmt::format("parameter '{}' must not be empty", name);
      }
      return std::nullopt;
    case ParameterType::Number: {
      auto v = parse_number(value);
      if (!v || !in_range(*this, *v)) {
        return wrong();
      }
      return std::nullopt;
    }
    case ParameterType::Integer: {
      auto v = parse_integer(value);
      if (!v || !in_range(*this, static_cast<double>(*v))) {
        return wrong();
      }
      return std::nullopt;
    }
  }
  return std::nullopt;
}

const ParameterSpec* AdapterManifest::find(std::string_view parameter) const {
  auto it = std::find_if(parameters.begin(), parameters.end(),
                         [&](const ParameterSpec& p) { return p.name == parameter; });
  return it == parameters.end() ? nullptr : &*it;
}

std::vector<std::string> AdapterManifest::parameter_names() const {
  std::vector<std::string> out;
  out.reserve(parameters.size());
  for (const auto& p : parameters) {
    out.push_back(p.name);
  }
  return out;
}

std::vector<ParameterProblem> check_parameters(const AdapterManifest& manifest,
                                               const ParameterValues& values,
                                               std::string_view what) {
  std::vector<ParameterProblem> out;
  for (const auto& [name, value] : values) {
    const ParameterSpec* spec = manifest.find(name);
    if (spec == nullptr) {
      const auto known = manifest.parameter_names();
      std::string message = "unknown parameter '" + name + "'";
      if (auto near = did_you_mean(name, known)) {
        message += "; did you mean '" + *near + "'?";
      } else if (known.empty()) {
        message += fmt::format("; {} takes no parameters", what);
      } else {
        message += fmt::format("; {} knows {}", what, join(known));
      }
      out.push_back({name, std::move(message)});
      continue;
    }
    if (auto why = spec->check(value)) {
      out.push_back({name, std::move(*why)});
    }
  }
  return out;
}

ParameterReader::ParameterReader(const AdapterManifest& manifest, const ParameterValues& values,
                                 SourceLocation where, std::string what, std::string id)
    : manifest_(manifest),
      values_(values),
      where_(std::move(where)),
      what_(std::move(what)),
      id_(std::move(id)) {
  auto problems = check_parameters(manifest_, values_, "a " + what_);
  if (!problems.empty()) {
    fail(problems.front().message);
  }
}

const ParameterSpec& ParameterReader::spec(std::string_view name, ParameterType type) const {
  const ParameterSpec* p = manifest_.find(name);
  if (p == nullptr || p->type != type) {
    throw std::logic_error(
        fmt::format("adapter '{}' reads parameter '{}' as {}, which its "
                    "manifest does not declare",
                    manifest_.name, name, to_string(type)));
  }
  return *p;
}

const std::string* ParameterReader::text(std::string_view name) const {
  if (manifest_.find(name) == nullptr) {
    throw std::logic_error(
        fmt::format("adapter '{}' reads parameter '{}', which its manifest "
                    "does not declare",
                    manifest_.name, name));
  }
  auto it = values_.find(name);
  return it == values_.end() ? nullptr : &it->second;
}

std::string ParameterReader::string(std::string_view name, std::string fallback) const {
  (void)spec(name, ParameterType::Text);
  const std::string* value = text(name);
  return value ? *value : fallback;
}

double ParameterReader::number(std::string_view name, double fallback) const {
  (void)spec(name, ParameterType::Number);
  const std::string* value = text(name);
  return value ? *parse_number(*value) : fallback;
}

int ParameterReader::integer(std::string_view name, int fallback) const {
  const ParameterSpec& p = spec(name, ParameterType::Integer);
  const std::string* value = text(name);
  if (value == nullptr) {
    return fallback;
  }
  const long long v = *parse_integer(*value);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    fail(fmt::format("parameter '{}' must be {}; found '{}'", p.name, p.expectation(), *value));
  }
  return static_cast<int>(v);
}

std::vector<std::string> ParameterReader::words(std::string_view name,
                                                std::vector<std::string> fallback) const {
  (void)spec(name, ParameterType::Words);
  const std::string* value = text(name);
  return value ? split_words(*value) : fallback;
}

void ParameterReader::fail(const std::string& message) const {
  throw std::invalid_argument(fmt::format("{}: {} '{}': {}", where_.str(), what_, id_, message));
}

std::vector<std::string> split_words(std::string_view text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
    }
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) {
      ++j;
    }
    if (j > i) {
      out.emplace_back(text.substr(i, j - i));
    }
    i = j;
  }
  return out;
}

}  // namespace rapteam
