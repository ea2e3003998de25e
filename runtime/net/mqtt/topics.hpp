// The topic names of the MQTT link (rapteam/net/mqtt_link.hpp describes the scheme), in one
// place, so that sending, subscribing and parsing what arrives agree.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <rapteam/interfaces/message.hpp>

namespace rapteam::net::mqtt {

/// Whether `name` can be one topic level: not empty, and no '/', '+', '#' or NUL (a proxy id in a
/// topic must neither split into levels nor act as a wildcard).
bool is_topic_level(std::string_view name);

/// Whether `prefix` is one or more topic levels: not empty, no wildcard, no empty level.
bool is_topic_prefix(std::string_view prefix);

/// <prefix>/<to>/inbox/<from>: where `from` publishes its frames for `to`.
std::string inbox_topic(std::string_view prefix, std::string_view to, std::string_view from);
/// <prefix>/<local>/inbox/+: what `local` subscribes to for its frames.
std::string inbox_filter(std::string_view prefix, std::string_view local);
/// <prefix>/<proxy>/status: the proxy's retained status and its will.
std::string status_topic(std::string_view prefix, std::string_view proxy);
/// <prefix>/+/status: every teammate's status.
std::string status_filter(std::string_view prefix);

/// The statuses a proxy publishes on its status topic.
inline constexpr std::string_view kOnline = "online";
inline constexpr std::string_view kFailed =
    "failed";  // the will: set at connect, sent by the broker
inline constexpr std::string_view kLeft = "left";

/// What a topic received under `prefix` is.
struct Topic {
  enum class Kind { Inbox, Status };
  Kind kind = Kind::Inbox;
  RapId proxy;   ///< the inbox's owner, or whose status it is
  RapId sender;  ///< Inbox: the publisher (the last level)
};

/// The topic parsed, or nullopt for a topic that is neither an inbox nor a status under `prefix`.
std::optional<Topic> parse_topic(std::string_view prefix, std::string_view topic);

}  // namespace rapteam::net::mqtt
