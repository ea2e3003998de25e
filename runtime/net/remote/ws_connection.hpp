// The RAP protocol over WebSocket (browser clients): one message per text message, the same
// messages as over TCP. Boost.Beast stays inside ws_connection.cpp, the one file that compiles it.
#pragma once

#include <cstddef>
#include <memory>

#include <boost/asio/ip/tcp.hpp>

#include <rapteam/core/time.hpp>

#include "connection.hpp"

namespace rapteam::net::remote {

/// A connection that first completes the WebSocket opening handshake on `socket` (any request
/// target), then reads text messages of at most `max_message_bytes` each. A binary message, or
/// one over the limit, closes it (over the limit: close code 1009, else 1008, as Beast and the
/// RFC say); an opening or closing handshake that takes longer than `handshake_timeout` ends the
/// connection.
std::shared_ptr<Connection> make_ws_connection(boost::asio::ip::tcp::socket socket,
                                               std::size_t max_message_bytes,
                                               Duration handshake_timeout,
                                               Connection::Handler& handler);

}  // namespace rapteam::net::remote
