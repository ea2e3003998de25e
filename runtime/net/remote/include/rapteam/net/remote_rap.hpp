// The remote-RAP adapter: a RapAdapter whose RAP is a program of its own, connected to the proxy
// over the RAP protocol (interfaces/rap-protocol.md: line-delimited JSON over TCP, or one JSON
// message per WebSocket text message). It listens on the addresses of the RAP's <RemoteRap>
// roster element, closes connections that do not say hello within the hello deadline (and any
// over the cap on connections awaiting hello), checks the key of each hello against the key
// file's, serves one connection at a time (a silent one gives way to a hello with the right key),
// and holds the RAP's roles for the grace period after a disconnection before giving them back to
// allocation.
#pragma once

#include <memory>

#include <boost/asio/io_context.hpp>

#include <rapteam/interfaces/log_sink.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::net {

/// The adapter for `spec` (which must have a <RemoteRap>). It reads the key file now and throws
/// std::runtime_error if the file cannot be read or its first line is empty or longer than the
/// protocol allows; it listens once attached (attach() throws std::runtime_error if the address
/// cannot be listened on). Every socket operation runs on `io`, the io_context the proxy's
/// executor runs on (one thread), so that the adapter calls its RapContext on the proxy's thread.
/// `log` outlives the adapter; the key never goes into it. The hello deadline (HelloDeadline) runs
/// on `connection_clock` when one is given (it outlives the adapter), else on the proxy's
/// executor: a proxy whose clock runs faster than the real one (`rapteam proxy --time-scale`)
/// passes the real clock, since how long a connection may take to say hello is a matter of the
/// network, not of the team's time.
std::unique_ptr<RapAdapter> make_remote_rap(const top::RapSpec& spec, boost::asio::io_context& io,
                                            LogSink& log, Executor* connection_clock = nullptr);

}  // namespace rapteam::net
