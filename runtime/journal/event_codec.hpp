// An input of a proxy as the journal stores it: a JSON object (readable by `rapteam journal
// inspect`), its message in the wire format's terms (the CBOR of interfaces/wire-format.md read as
// JSON, so one codec defines what a message is). Internal to the journal.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <rapteam/proxy/event_journal.hpp>

namespace rapteam::journal {

/// The fields of `event` that its kind uses (not its kind or time: the journal's columns).
std::string encode_payload(const proxy::Event& event);
/// The event of `kind` at `at_us` from its payload. Throws std::runtime_error saying what is wrong.
proxy::Event decode_event(std::string_view kind, std::int64_t at_us, std::string_view payload);

std::string encode_messages(const std::vector<Message>& messages);
std::vector<Message> decode_messages(std::string_view text);

}  // namespace rapteam::journal
