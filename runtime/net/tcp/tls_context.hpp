// The OpenSSL side of a TcpLink (internal): the TLS context a proxy presents and checks peers
// with, the identity a peer's certificate names, and why a handshake failed, in words for a log.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <boost/asio/ssl/context.hpp>
#include <boost/system/error_code.hpp>

#include <rapteam/net/tls_config.hpp>

namespace rapteam::net::tcp_detail {

/// A context for `local`: TLS 1.2 or later, its certificate and key from `config`, peers
/// verified against the team CA alone, and a peer without a certificate refused. Throws
/// std::runtime_error naming the file that could not be loaded (never its content).
std::unique_ptr<boost::asio::ssl::context> make_tls_context(const TlsConfig& config,
                                                            const RapId& local);

/// The subject CN of the certificate the peer presented on `ssl` (verified during the
/// handshake); empty when there is none, or it is a CA's (a proxy's certificate never is).
std::optional<std::string> peer_proxy_name(SSL* ssl, std::string& why_not);

/// Why a handshake on `ssl` failed: the error, and the verification result when that is why.
std::string handshake_failure(const boost::system::error_code& error, SSL* ssl);

}  // namespace rapteam::net::tcp_detail
