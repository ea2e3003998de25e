// A Message's body as a wire document and back (interfaces/wire-format.md, "Messages"): a map
// whose "type" is the message type's wire name (to_string(MessageType)) and whose other keys are
// the struct's fields. The message's `from` and `to` are the frame's and are not repeated.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <rapteam/interfaces/message.hpp>

namespace rapteam::wire::detail {

nlohmann::json message_to_json(const MessageBody& body);

/// Throws DecodeError naming the path (under `path`) of what is wrong.
MessageBody message_from_json(const nlohmann::json& doc, const std::string& path);

}  // namespace rapteam::wire::detail
