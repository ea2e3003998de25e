// Reading a decoded document into frames and messages: typed accessors that name the path of what
// is wrong ("message.plan.binding[2]: expected text, found an integer"), so that a DecodeError
// tells the sender's author exactly which field to fix.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <rapteam/core/belief.hpp>
#include <rapteam/core/termination.hpp>
#include <rapteam/core/time.hpp>

namespace rapteam::wire::detail {

using json = nlohmann::json;

/// "an integer", "text", "a map", ...: what a value is, for error messages.
std::string_view describe(const json& value);

/// Throws DecodeError "PATH: WHAT".
[[noreturn]] void fail_at(const std::string& path, const std::string& what);

// Scalars at `path`.
std::string text_at(const json& value, const std::string& path);
std::uint64_t u64_at(const json& value, const std::string& path);
std::uint32_t u32_at(const json& value, const std::string& path);
std::int64_t i64_at(const json& value, const std::string& path);
double real_at(const json& value, const std::string& path);  ///< a float or an integer
bool bool_at(const json& value, const std::string& path);
Value value_at(const json& value, const std::string& path);  ///< bool, integer, float or text
Termination termination_at(const json& value, const std::string& path);
/// The items of the array at `path`.
const json::array_t& array_at(const json& value, const std::string& path);
std::vector<std::string> texts_at(const json& value, const std::string& path);
/// An array of [name, value] pairs.
std::vector<Field> fields_at(const json& value, const std::string& path);

/// A map being read: every key must be read (required or optional) before done(), which refuses
/// any key left over as unknown, so a misspelt field is an error rather than a silent default.
class MapReader {
 public:
  MapReader(const json& value, std::string path);

  const json& required(std::string_view key);
  /// nullptr when absent.
  const json* optional(std::string_view key);
  /// The path of `key` in this map, for the accessors above.
  std::string path(std::string_view key) const;

  std::string text(std::string_view key) { return text_at(required(key), path(key)); }
  std::uint64_t u64(std::string_view key) { return u64_at(required(key), path(key)); }
  std::uint32_t u32(std::string_view key) { return u32_at(required(key), path(key)); }
  TimePoint time(std::string_view key) {
    return TimePoint(Duration(i64_at(required(key), path(key))));
  }
  double real(std::string_view key) { return real_at(required(key), path(key)); }
  bool boolean(std::string_view key) { return bool_at(required(key), path(key)); }
  std::vector<std::string> texts(std::string_view key) {
    return texts_at(required(key), path(key));
  }
  std::vector<Field> fields(std::string_view key) { return fields_at(required(key), path(key)); }

  void done() const;

 private:
  const json::object_t& map_;
  std::string path_;
  std::size_t read_ = 0;                 // keys asked for and present
  std::vector<std::string_view> asked_;  // every key asked for (literals), for did-you-mean
};

}  // namespace rapteam::wire::detail
