// The team's keys for mutual TLS (issue 12, item 3), made with OpenSSL's C API: a team
// certificate authority and, for each proxy, a certificate signed by it whose subject CN is the
// proxy's id, with its private key. `rapteam keys` is the command over this; tests make their
// fixtures with it at test time.
//
// Layout of the folder (what TlsConfig::from_directory reads):
//   ca.crt                 the team CA's certificate: copy it to every machine
//   ca.key                 the CA's private key (0600): keep it where keys are made, nowhere else
//   proxies/<stem>.crt     a proxy's certificate (stem: key_file_stem(id))
//   proxies/<stem>.key     its private key (0600): copy it to that proxy's machine only
// Keys are ECDSA P-256, certificates X.509 v3 signed with SHA-256.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <rapteam/interfaces/message.hpp>

namespace rapteam::net {

struct TeamKeysOptions {
  std::string team_name = "rapteam";  ///< the CA's subject: CN = "<team_name> team CA"
  int days = 365;                     ///< validity of every certificate made
  /// Replace a proxy's certificate and key that exist already (otherwise that is an error).
  bool overwrite = false;
};

/// Why keys could not be made (a file that exists, a folder that cannot be written, OpenSSL's
/// own reason). Never contains key material.
class KeysError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TeamKeysResult {
  bool made_ca = false;  ///< false: an existing ca.crt + ca.key signed the new certificates
  std::vector<std::filesystem::path> written;  ///< every file written, in order
};

/// Makes `dir` (and dir/proxies), the CA unless ca.crt and ca.key are there already (then it
/// signs with those, so that a proxy can be added to a team later), and a certificate and key
/// per proxy of `proxies`. Key files are created with permissions 0600. Throws KeysError.
TeamKeysResult make_team_keys(const std::filesystem::path& dir, const std::vector<RapId>& proxies,
                              const TeamKeysOptions& options = {});

}  // namespace rapteam::net
