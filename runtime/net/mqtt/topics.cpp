#include "topics.hpp"

#include <string_view>

namespace rapteam::net::mqtt {
namespace {

std::string join(std::string_view a, std::string_view b, std::string_view c) {
  std::string out;
  out.reserve(a.size() + b.size() + c.size() + 2);
  out.append(a).append("/").append(b).append("/").append(c);
  return out;
}

}  // namespace

bool is_topic_level(std::string_view name) {
  return !name.empty() &&
         name.find_first_of(std::string_view("/+#\0", 4)) == std::string_view::npos;
}

bool is_topic_prefix(std::string_view prefix) {
  if (prefix.empty())
    return false;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = prefix.find('/', start);
    if (!is_topic_level(prefix.substr(start, slash - start)))
      return false;
    if (slash == std::string_view::npos)
      return true;
    start = slash + 1;
  }
}

std::string inbox_topic(std::string_view prefix, std::string_view to, std::string_view from) {
  return join(prefix, to, "inbox/").append(from);
}

std::string inbox_filter(std::string_view prefix, std::string_view local) {
  return join(prefix, local, "inbox/+");
}

std::string status_topic(std::string_view prefix, std::string_view proxy) {
  return join(prefix, proxy, "status");
}

std::string status_filter(std::string_view prefix) {
  return join(prefix, "+", "status");
}

std::optional<Topic> parse_topic(std::string_view prefix, std::string_view topic) {
  if (topic.size() <= prefix.size() + 1 || topic.substr(0, prefix.size()) != prefix ||
      topic[prefix.size()] != '/')
    return std::nullopt;
  std::string_view rest = topic.substr(prefix.size() + 1);
  const std::size_t slash = rest.find('/');
  if (slash == std::string_view::npos)
    return std::nullopt;
  Topic parsed;
  parsed.proxy = std::string(rest.substr(0, slash));
  rest = rest.substr(slash + 1);
  if (rest == "status") {
    parsed.kind = Topic::Kind::Status;
  } else if (rest.starts_with("inbox/") && is_topic_level(rest.substr(6))) {
    parsed.kind = Topic::Kind::Inbox;
    parsed.sender = std::string(rest.substr(6));
  } else {
    return std::nullopt;
  }
  if (!is_topic_level(parsed.proxy))
    return std::nullopt;
  return parsed;
}

}  // namespace rapteam::net::mqtt
