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

// nlohmann's own DOM builder, with every object's keys checked on the way. A SAX handler rather
// than parse()'s callback: the callback parser costs about 18 times as much on a large request
// (14 s instead of 0.8 s for 200,000 votes), and both build the same document.
class CheckingDomBuilder {
 public:
  using Json = nlohmann::json;
  using Dom = nlohmann::detail::json_sax_dom_parser<Json>;

  explicit CheckingDomBuilder(Json& result) : dom_(result, true) {}

  bool null() { return value(dom_.null()); }
  bool boolean(bool v) { return value(dom_.boolean(v)); }
  bool number_integer(Json::number_integer_t v) { return value(dom_.number_integer(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return value(dom_.number_unsigned(v)); }
  bool number_float(Json::number_float_t v, const Json::string_t& s) {
    return value(dom_.number_float(v, s));
  }
  bool string(Json::string_t& v) { return value(dom_.string(v)); }
  bool binary(Json::binary_t& v) { return value(dom_.binary(v)); }
  bool start_object(std::size_t n) {
    keys_.emplace_back();
    // An object in an array is named after the array: "votes[]".
    names_.push_back(last_key_.empty() && !names_.empty() && !names_.back().empty()
                         ? names_.back() + "[]"
                         : last_key_);
    last_key_.clear();
    return dom_.start_object(n);
  }
  bool key(Json::string_t& k) {
    if (!keys_.back().insert(k).second) {
      throw DuplicateKey{k, names_.back()};
    }
    last_key_ = k;
    return dom_.key(k);
  }
  bool end_object() {
    keys_.pop_back();
    names_.pop_back();
    last_key_.clear();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) {
    names_.push_back(last_key_);
    last_key_.clear();
    return dom_.start_array(n);
  }
  bool end_array() {
    names_.pop_back();
    last_key_.clear();
    return dom_.end_array();
  }
  template <class Exception>
  bool parse_error(std::size_t at, const std::string& token, const Exception& e) {
    return dom_.parse_error(at, token, e);
  }

 private:
  bool value(bool ok) {
    last_key_.clear();
    return ok;
  }

  Dom dom_;
  std::vector<std::set<std::string>> keys_;  // the keys of every object being read, innermost last
  std::vector<std::string> names_;           // the key each open object or array is under
  std::string last_key_;
};

}  // namespace

nlohmann::json read(std::string_view text) {
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    throw ReadError(fmt::format("a NUL byte at {} (byte {}): JSON text cannot contain one",
                                place(text, nul), nul + 1));
  }
  try {
    nlohmann::json result;
    CheckingDomBuilder builder(result);
    nlohmann::json::sax_parse(text.begin(), text.end(), &builder);
    return result;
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
