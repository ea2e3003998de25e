#include "limited_parse.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rapteam::wire::detail {
namespace {

using json = nlohmann::json;

// Builds the document from SAX events, refusing anything over the limits when it is announced:
// a container's declared size at its start (CBOR says how many items follow), depth at each start,
// a string's size when it arrives (its bytes are inside the frame, already within max_frame_bytes).
class LimitedBuilder {
 public:
  explicit LimitedBuilder(const Limits& limits) : limits_(limits) {}

  bool null() { return add(json(nullptr)); }
  bool boolean(bool b) { return add(json(b)); }
  bool number_integer(json::number_integer_t n) { return add(json(n)); }
  bool number_unsigned(json::number_unsigned_t n) { return add(json(n)); }
  bool number_float(json::number_float_t d, const json::string_t&) { return add(json(d)); }
  bool string(json::string_t& s) {
    if (!string_fits(s, "a string")) {
      return false;
    }
    return add(json(std::move(s)));
  }
  bool binary(json::binary_t&) { return fail("a byte string (the wire format has none)"); }

  bool start_object(std::size_t declared) { return open(json::object(), declared, "a map"); }
  bool key(json::string_t& k) {
    if (!string_fits(k, "a map key")) {
      return false;
    }
    if (stack_.back().node->contains(k)) {
      return fail("the map key \"" + k + "\" twice");
    }
    key_ = std::move(k);
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t declared) { return open(json::array(), declared, "an array"); }
  bool end_array() { return close(); }

  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    if (reason_.empty()) {
      // "[json.exception.parse_error.110] parse error at byte 3: ..." without the bracket.
      std::string what = e.what();
      auto bracket = what.find("] ");
      reason_ = "not CBOR: " + (bracket == std::string::npos ? what : what.substr(bracket + 2));
    }
    return false;
  }

  json& root() { return root_; }
  const std::string& reason() const { return reason_; }

 private:
  struct Open {
    json* node;
    std::size_t items = 0;
  };

  bool fail(std::string reason) {
    reason_ = std::move(reason);
    return false;
  }
  bool string_fits(const std::string& s, const char* what) {
    if (s.size() > limits_.max_string_bytes) {
      return fail(std::string(what) + " of " + std::to_string(s.size()) +
                  " bytes is over the limit of " + std::to_string(limits_.max_string_bytes));
    }
    return true;
  }
  // Counts an item of the innermost container (a map's item is a key and its value).
  bool count_item() {
    if (stack_.empty()) {
      return true;
    }
    Open& top = stack_.back();
    if (++top.items > limits_.max_items) {
      return fail("a container of more than " + std::to_string(limits_.max_items) +
                  " items (the limit)");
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
    if (!count_item()) {
      return false;
    }
    place(std::move(value));
    return true;
  }
  bool open(json empty, std::size_t declared, const char* what) {
    if (!count_item()) {
      return false;
    }
    if (stack_.size() + 1 > limits_.max_depth) {
      return fail("nesting deeper than " + std::to_string(limits_.max_depth) + " (the limit)");
    }
    // std::size_t(-1): an indefinite-length container, counted item by item instead.
    if (declared != static_cast<std::size_t>(-1) && declared > limits_.max_items) {
      return fail(std::string(what) + " of " + std::to_string(declared) +
                  " items is over the limit of " + std::to_string(limits_.max_items));
    }
    stack_.push_back(Open{place(std::move(empty))});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  const Limits& limits_;
  json root_;
  std::vector<Open> stack_;
  std::string key_;
  std::string reason_;
};

void check(const json& node, const Limits& limits, std::size_t depth) {
  auto over = [](const std::string& what) { throw DecodeError("cannot encode: " + what); };
  if (node.is_string() && node.get_ref<const std::string&>().size() > limits.max_string_bytes) {
    over("a string of " + std::to_string(node.get_ref<const std::string&>().size()) +
         " bytes is over the limit of " + std::to_string(limits.max_string_bytes));
  }
  if (!node.is_structured()) {
    return;
  }
  if (depth > limits.max_depth) {
    over("nesting deeper than " + std::to_string(limits.max_depth) + " (the limit)");
  }
  if (node.size() > limits.max_items) {
    over("a container of " + std::to_string(node.size()) + " items is over the limit of " +
         std::to_string(limits.max_items));
  }
  if (node.is_object()) {
    for (const auto& [key, value] : node.items()) {
      if (key.size() > limits.max_string_bytes) {
        over("a map key of " + std::to_string(key.size()) + " bytes is over the limit");
      }
      check(value, limits, depth + 1);
    }
  } else {
    for (const json& item : node) {
      check(item, limits, depth + 1);
    }
  }
}

}  // namespace

json parse_limited(std::string_view bytes, const Limits& limits) {
  if (bytes.size() > limits.max_frame_bytes) {
    throw DecodeError("a frame of " + std::to_string(bytes.size()) +
                      " bytes is over the limit of " + std::to_string(limits.max_frame_bytes));
  }
  if (bytes.empty()) {
    throw DecodeError("an empty frame");
  }
  LimitedBuilder builder(limits);
  const auto* first = reinterpret_cast<const std::uint8_t*>(bytes.data());
  bool ok = json::sax_parse(first, first + bytes.size(), &builder, json::input_format_t::cbor,
                            /*strict=*/true);
  if (!ok) {
    throw DecodeError(builder.reason().empty() ? std::string("not CBOR") : builder.reason());
  }
  return std::move(builder.root());
}

void check_limits(const json& doc, const Limits& limits) {
  check(doc, limits, 1);
}

}  // namespace rapteam::wire::detail
