#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <rapteam/core/json.hpp>

namespace rapteam::json {

namespace {

// nlohmann's messages start with "[json.exception.parse_error.101] "; people need what follows.
std::string without_prefix(const std::string& what) {
  const auto end = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2)
                                                                            : what;
}

// Line and column (1-based, in bytes) of a byte offset, as nlohmann counts them.
std::string place(std::string_view text, std::size_t offset) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return fmt::format("line {}, column {}", line, column);
}

struct DuplicateKey {
  std::string key;
  std::string object;  // the key of the object it is in, or "" for the top level
};

}  // namespace

nlohmann::json read(std::string_view text) {
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    throw ReadError(fmt::format("a NUL byte at {} (byte {}): JSON text cannot contain one",
                                place(text, nul), nul + 1));
  }
  // The keys of every object being read, innermost last, and the key each object is under.
  std::vector<std::set<std::string>> keys;
  std::vector<std::string> names;
  std::string last_key;
  auto check = [&](int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
        keys.emplace_back();
        // An object in an array is named after the array: "votes[]".
        names.push_back(last_key.empty() && !names.empty() && !names.back().empty()
                            ? names.back() + "[]"
                            : last_key);
        last_key.clear();
        break;
      case Event::object_end:
        keys.pop_back();
        names.pop_back();
        last_key.clear();
        break;
      case Event::key: {
        const std::string& key = parsed.get_ref<const std::string&>();
        if (!keys.back().insert(key).second) {
          throw DuplicateKey{key, names.back()};
        }
        last_key = key;
        break;
      }
      case Event::array_start:
        names.push_back(last_key);
        last_key.clear();
        break;
      case Event::array_end:
        names.pop_back();
        last_key.clear();
        break;
      case Event::value:
        break;
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), check);
  } catch (const DuplicateKey& d) {
    throw ReadError(d.object.empty()
                        ? fmt::format("key \"{}\" appears twice in the same object", d.key)
                        : fmt::format("key \"{}\" appears twice in the same object (in \"{}\")",
                                      d.key, d.object));
  } catch (const nlohmann::json::exception& e) {
    // Also a number beyond double's range ("1e999"), reported while parsing as out_of_range.
    throw ReadError(without_prefix(e.what()));
  }
}

}  // namespace rapteam::json
