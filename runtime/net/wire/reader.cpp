#include "reader.hpp"

#include <limits>

#include <rapteam/core/did_you_mean.hpp>
#include <rapteam/wire/frame.hpp>

namespace rapteam::wire::detail {

std::string_view describe(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a bool";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "an integer";
    case json::value_t::number_float:
      return "a float";
    case json::value_t::string:
      return "text";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "a map";
    default:
      return "a value of no wire type";
  }
}

void fail_at(const std::string& path, const std::string& what) {
  throw DecodeError(path + ": " + what);
}

namespace {
[[noreturn]] void expected(const json& value, const std::string& path, std::string_view what) {
  fail_at(path, "expected " + std::string(what) + ", found " + std::string(describe(value)));
}
}  // namespace

std::string text_at(const json& value, const std::string& path) {
  if (!value.is_string()) {
    expected(value, path, "text");
  }
  return value.get_ref<const std::string&>();
}

std::uint64_t u64_at(const json& value, const std::string& path) {
  if (value.is_number_unsigned()) {
    return value.get<std::uint64_t>();
  }
  if (value.is_number_integer()) {
    fail_at(path,
            "expected an unsigned integer, found " + std::to_string(value.get<std::int64_t>()));
  }
  expected(value, path, "an unsigned integer");
}

std::uint32_t u32_at(const json& value, const std::string& path) {
  std::uint64_t n = u64_at(value, path);
  if (n > std::numeric_limits<std::uint32_t>::max()) {
    fail_at(path, std::to_string(n) + " is over the largest value of this field, 4294967295");
  }
  return static_cast<std::uint32_t>(n);
}

std::int64_t i64_at(const json& value, const std::string& path) {
  if (value.is_number_unsigned()) {
    std::uint64_t n = value.get<std::uint64_t>();
    if (n > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      fail_at(path, std::to_string(n) + " is over the largest signed 64-bit integer");
    }
    return static_cast<std::int64_t>(n);
  }
  if (value.is_number_integer()) {
    return value.get<std::int64_t>();
  }
  expected(value, path, "an integer");
}

double real_at(const json& value, const std::string& path) {
  if (value.is_number_float()) {
    return value.get<double>();
  }
  if (value.is_number_integer()) {  // another encoder may write 1.0 as 1
    return value.is_number_unsigned() ? static_cast<double>(value.get<std::uint64_t>())
                                      : static_cast<double>(value.get<std::int64_t>());
  }
  expected(value, path, "a number");
}

bool bool_at(const json& value, const std::string& path) {
  if (!value.is_boolean()) {
    expected(value, path, "a bool");
  }
  return value.get<bool>();
}

Value value_at(const json& value, const std::string& path) {
  switch (value.type()) {
    case json::value_t::boolean:
      return value.get<bool>();
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return i64_at(value, path);
    case json::value_t::number_float:
      return value.get<double>();
    case json::value_t::string:
      return value.get<std::string>();
    default:
      expected(value, path, "a bool, an integer, a float or text");
  }
}

Termination termination_at(const json& value, const std::string& path) {
  std::string name = text_at(value, path);
  auto how = parse_termination(name);
  if (!how) {
    fail_at(path, "unknown termination \"" + name +
                      "\" (expected \"achieved\", \"unachievable\" or \"irrelevant\")");
  }
  return *how;
}

const json::array_t& array_at(const json& value, const std::string& path) {
  if (!value.is_array()) {
    expected(value, path, "an array");
  }
  return value.get_ref<const json::array_t&>();
}

std::vector<std::string> texts_at(const json& value, const std::string& path) {
  const json::array_t& items = array_at(value, path);
  std::vector<std::string> out;
  out.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    out.push_back(text_at(items[i], path + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::vector<Field> fields_at(const json& value, const std::string& path) {
  const json::array_t& items = array_at(value, path);
  std::vector<Field> out;
  out.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::string at = path + "[" + std::to_string(i) + "]";
    if (!items[i].is_array() || items[i].size() != 2) {
      fail_at(at, "expected a [name, value] pair, found " + std::string(describe(items[i])) +
                      (items[i].is_array() ? " of " + std::to_string(items[i].size()) : ""));
    }
    out.push_back(Field{text_at(items[i][0], at + "[0]"), value_at(items[i][1], at + "[1]")});
  }
  return out;
}

MapReader::MapReader(const json& value, std::string path)
    : map_(value.is_object() ? value.get_ref<const json::object_t&>()
                             : (expected(value, path.empty() ? "frame" : path, "a map"),
                                value.get_ref<const json::object_t&>())),
      path_(std::move(path)) {}

const json& MapReader::required(std::string_view key) {
  const json* value = optional(key);
  if (value == nullptr) {
    fail_at(path_.empty() ? std::string("frame") : path_,
            "the required field \"" + std::string(key) + "\" is missing");
  }
  return *value;
}

const json* MapReader::optional(std::string_view key) {
  asked_.push_back(key);
  auto it = map_.find(std::string(key));
  if (it == map_.end()) {
    return nullptr;
  }
  ++read_;
  return &it->second;
}

std::string MapReader::path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void MapReader::done() const {
  if (read_ == map_.size()) {
    return;
  }
  // A key was not asked for: name the first such, with the likely intended one.
  for (const auto& [key, value] : map_) {
    bool known = false;
    for (std::string_view asked : asked_) {
      known = known || asked == key;
    }
    if (!known) {
      auto hint = did_you_mean(key, asked_);
      fail_at(path_.empty() ? std::string("frame") : path_,
              "unknown field \"" + key + "\"" +
                  (hint ? "; did you mean \"" + *hint + "\"?" : std::string()));
    }
  }
}

}  // namespace rapteam::wire::detail
