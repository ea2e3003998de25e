#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include <rapteam/xml/attributes.hpp>

#include "explain.hpp"

namespace rapteam::xml {

namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// Whole numbers in full ("1000000000", not "1e+09"), others as short as they go.
std::string number(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    return fmt::format("{}", static_cast<long long>(v));
  }
  return fmt::format("{:g}", v);
}

// A finite number in decimal or exponent notation, with an optional sign; nothing else.
std::optional<double> parse_real(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  if (text.empty()) {
    return std::nullopt;
  }
  // from_chars would also take "inf" and "nan"; a plan never means those.
  if (text.find_first_not_of("0123456789.eE+-") != std::string_view::npos) {
    return std::nullopt;
  }
  double value = 0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  std::int64_t value = 0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

bool RealRange::contains(double v) const {
  const bool above = min_exclusive ? v > min : v >= min;
  const bool below = max_exclusive ? v < max : v <= max;
  return above && below;
}

std::string RealRange::describe() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max && !min_exclusive && !max_exclusive) {
    return fmt::format("a number from {} to {}", number(min), number(max));
  }
  std::string low =
      has_min ? (min_exclusive ? "greater than " : "of at least ") + number(min) : std::string();
  std::string high =
      has_max ? (max_exclusive ? "less than " : "at most ") + number(max) : std::string();
  if (!has_min && !has_max) {
    return "a number";
  }
  if (has_min && has_max) {
    return fmt::format("a number {} and {}", low, high);
  }
  if (has_max && !max_exclusive) {
    high = "of " + high;
  }
  return "a number " + (has_min ? low : high);
}

std::string IntegerRange::describe() const {
  const bool has_min = min != std::numeric_limits<std::int64_t>::min();
  const bool has_max = max != std::numeric_limits<std::int64_t>::max();
  if (has_min && has_max) {
    return fmt::format("a whole number from {} to {}", min, max);
  }
  if (has_min) {
    return fmt::format("a whole number of at least {}", min);
  }
  if (has_max) {
    return fmt::format("a whole number of at most {}", max);
  }
  return "a whole number";
}

AttributeReader::AttributeReader(const Element& element, std::vector<Diagnostic>& errors)
    : element_(element), errors_(errors), errors_before_(errors.size()) {}

const Attribute* AttributeReader::find(std::string_view name, Need need) {
  read_.emplace(name);
  const Attribute* a = element_.attribute(name);
  if (a == nullptr && need == Need::Required) {
    errors_.push_back({element_.where, fmt::format("<{}> is missing the required attribute '{}'",
                                                   element_.name, name)});
  }
  return a;
}

void AttributeReader::bad_value(const Attribute& attribute, std::string_view expected,
                                std::string_view hint) {
  errors_.push_back({attribute.value_where,
                     fmt::format("attribute '{}' of <{}> must be {}; found '{}'{}", attribute.name,
                                 element_.name, expected, attribute.value, hint)});
}

std::optional<std::string> AttributeReader::string(std::string_view name, Need need) {
  const Attribute* a = find(name, need);
  if (a == nullptr) {
    return std::nullopt;
  }
  if (need == Need::Required && trim(a->value).empty()) {
    errors_.push_back({a->value_where, fmt::format("attribute '{}' of <{}> must not be empty", name,
                                                   element_.name)});
    return std::nullopt;
  }
  return a->value;
}

std::optional<double> AttributeReader::real(std::string_view name, RealRange range, Need need) {
  const Attribute* a = find(name, need);
  if (a == nullptr) {
    return std::nullopt;
  }
  const auto value = parse_real(a->value);
  if (!value || !range.contains(*value)) {
    bad_value(*a, range.describe());
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> AttributeReader::integer(std::string_view name, IntegerRange range,
                                                     Need need) {
  const Attribute* a = find(name, need);
  if (a == nullptr) {
    return std::nullopt;
  }
  const auto value = parse_integer(a->value);
  if (!value || *value < range.min || *value > range.max) {
    bad_value(*a, range.describe());
    return std::nullopt;
  }
  return value;
}

std::optional<bool> AttributeReader::boolean(std::string_view name, Need need) {
  const Attribute* a = find(name, need);
  if (a == nullptr) {
    return std::nullopt;
  }
  const std::string v = lower(trim(a->value));
  if (v == "true" || v == "1") {
    return true;
  }
  if (v == "false" || v == "0") {
    return false;
  }
  bad_value(*a, "true or false");
  return std::nullopt;
}

std::optional<Duration> AttributeReader::seconds(std::string_view name, RealRange range,
                                                 Need need) {
  // The runtime counts microseconds in 64 bits; the range stops at what checked_seconds() takes.
  range.max = std::min(range.max, kMaxInputSeconds);
  range.min = std::max(range.min, -kMaxInputSeconds);
  const auto value = real(name, range, need);
  if (!value) {
    return std::nullopt;
  }
  const auto d = checked_seconds(*value);
  if (!d) {
    bad_value(*find(name, need), range.describe());
  }
  return d;
}

std::optional<std::size_t> AttributeReader::choice_index(std::string_view name,
                                                         const std::vector<std::string_view>& texts,
                                                         Need need) {
  const Attribute* a = find(name, need);
  if (a == nullptr) {
    return std::nullopt;
  }
  const std::string_view value = trim(a->value);
  for (std::size_t i = 0; i < texts.size(); ++i) {
    if (texts[i] == value) {
      return i;
    }
  }
  const std::vector<std::string> names(texts.begin(), texts.end());
  const auto best = rapteam::did_you_mean(std::string(value), names);
  bad_value(*a, detail::list_of(names),
            best ? fmt::format("; did you mean '{}'?", *best) : std::string());
  return std::nullopt;
}

void AttributeReader::reject_unread() {
  const std::vector<std::string> known(read_.begin(), read_.end());
  for (const auto& a : element_.attributes) {
    if (read_.count(a.name) != 0 || a.name.find(':') != std::string::npos) {
      continue;
    }
    const auto best = rapteam::did_you_mean(a.name, known);
    errors_.push_back(
        {a.where, fmt::format("unknown attribute '{}' on <{}>{}", a.name, element_.name,
                              best ? fmt::format("; did you mean '{}'?", *best) : std::string())});
  }
}

}  // namespace rapteam::xml
