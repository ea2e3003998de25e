#include "line_json.hpp"

#include <vector>

namespace rapteam::net::remote {
namespace {

using json = nlohmann::json;

// Builds the document from SAX events, stopping at the first thing over a limit, before it is
// stored: so that a hostile line costs at most its own length in memory.
class LimitedBuilder {
 public:
  explicit LimitedBuilder(const LineLimits& limits) : limits_(limits) {}

  bool null() { return add(json(nullptr)); }
  bool boolean(bool b) { return add(json(b)); }
  bool number_integer(json::number_integer_t n) { return add(json(n)); }
  bool number_unsigned(json::number_unsigned_t n) { return add(json(n)); }
  bool number_float(json::number_float_t d, const json::string_t&) { return add(json(d)); }
  bool string(json::string_t& s) { return fits(s, "a string") && add(json(std::move(s))); }
  bool binary(json::binary_t&) { return fail("binary data"); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool key(json::string_t& k) {
    if (!fits(k, "an object key")) {
      return false;
    }
    if (stack_.back().node->contains(k)) {
      return fail("the key \"" + k + "\" twice in one object");
    }
    key_ = std::move(k);
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    if (why_.empty()) {
      const std::string what = e.what();
      const auto bracket = what.find("] ");
      why_ = "not JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2));
    }
    return false;
  }

  json& root() { return root_; }
  const std::string& why() const { return why_; }

 private:
  struct Open {
    json* node;
    std::size_t items = 0;
  };
  bool fail(std::string why) {
    why_ = std::move(why);
    return false;
  }
  bool fits(const std::string& s, const char* what) {
    return s.size() <= limits_.max_string_bytes ||
           fail(std::string(what) + " of " + std::to_string(s.size()) + " bytes (the limit is " +
                std::to_string(limits_.max_string_bytes) + ")");
  }
  bool count() {
    if (!stack_.empty() && ++stack_.back().items > limits_.max_items) {
      return fail("more than " + std::to_string(limits_.max_items) + " items in one container");
    }
    return true;
  }
  json* place(json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    json& parent = *stack_.back().node;
    if (parent.is_array()) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    json& slot = parent[key_];
    slot = std::move(value);
    return &slot;
  }
  bool add(json value) {
    if (!count()) {
      return false;
    }
    place(std::move(value));
    return true;
  }
  bool open(json empty) {
    if (!count()) {
      return false;
    }
    if (stack_.size() + 1 > limits_.max_depth) {
      return fail("nesting deeper than " + std::to_string(limits_.max_depth) + " levels");
    }
    stack_.push_back(Open{place(std::move(empty))});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  const LineLimits& limits_;
  json root_;
  std::vector<Open> stack_;
  std::string key_;
  std::string why_;
};

// The parser's message may quote the bytes it stopped at, which need not be UTF-8 (nor
// printable): the reason goes into a JSON log line, so anything but printable ASCII becomes \xNN.
std::string printable(const std::string& text) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (byte >= 0x20 && byte < 0x7f) {
      out.push_back(ch);
    } else {
      out += "\\x";
      out.push_back(hex[byte >> 4]);
      out.push_back(hex[byte & 0xf]);
    }
  }
  return out;
}

}  // namespace

std::optional<json> parse_line(std::string_view line, const LineLimits& limits, std::string& why) {
  if (line.size() > limits.max_line_bytes) {
    why = "a line of " + std::to_string(line.size()) + " bytes (the limit is " +
          std::to_string(limits.max_line_bytes) + ")";
    return std::nullopt;
  }
  LimitedBuilder builder(limits);
  if (!json::sax_parse(line.begin(), line.end(), &builder, json::input_format_t::json,
                       /*strict=*/true)) {
    why = builder.why().empty() ? std::string("not JSON") : printable(builder.why());
    return std::nullopt;
  }
  if (!builder.root().is_object()) {
    why = "not a JSON object";
    return std::nullopt;
  }
  return std::move(builder.root());
}

}  // namespace rapteam::net::remote
