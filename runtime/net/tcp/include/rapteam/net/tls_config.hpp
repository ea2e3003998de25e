// Mutual TLS between proxies: which team certificate authority a link trusts and which
// certificate and key each proxy opened on it presents. `rapteam keys` (team_keys.hpp) writes
// the files in the layout TlsConfig::from_directory reads. Only paths live here: a key is read by
// OpenSSL when a proxy is opened, and never logged.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include <rapteam/interfaces/message.hpp>

namespace rapteam::net {

/// One proxy's certificate (PEM, signed by the team CA, subject CN = the proxy's id) and its
/// private key (PEM, unencrypted, readable by its owner only).
struct TlsIdentity {
  std::filesystem::path certificate;
  std::filesystem::path private_key;
};

struct TlsConfig {
  /// The team CA's certificate (PEM): the only issuer a peer's certificate is accepted from.
  std::filesystem::path ca_certificate;
  /// Explicit identities, by proxy id; a proxy opened without one here is looked up in
  /// `key_directory` (identity_of).
  std::map<RapId, TlsIdentity> identities;
  /// The folder `rapteam keys` wrote: proxies/<stem>.crt and proxies/<stem>.key per proxy.
  std::filesystem::path key_directory;

  /// identities[proxy] if present, else the files under key_directory.
  TlsIdentity identity_of(const RapId& proxy) const;

  /// The layout of `rapteam keys --out DIR`: DIR/ca.crt, DIR/proxies/<stem>.{crt,key}.
  static TlsConfig from_directory(const std::filesystem::path& dir);
};

/// The file name stem of a proxy's certificate and key: the id with every character other than
/// A-Z a-z 0-9 '-' '_' '.' written as %XX (hex of the byte), and a leading '.' too, so that any
/// id names a file inside the folder ("fire chief" -> "fire%20chief", "../x" -> "%2E.%2Fx").
std::string key_file_stem(std::string_view proxy);

}  // namespace rapteam::net
