// A Mosquitto broker of a test's own, on a free loopback port, running the configuration that
// ships in examples/deployment/mosquitto/ (mosquitto.conf and acl) with only what must differ per
// run replaced: the listener's port, the password file (made with mosquitto_passwd from `users`),
// the persistence folder and the log (in a temporary folder), and the user it runs as. For tests
// and benchmarks only.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rapteam/net/testing/child_process.hpp>

namespace rapteam::net::testing {

/// examples/deployment/mosquitto/ of the source tree this was built from.
std::filesystem::path shipped_mosquitto_config_dir();

struct BrokerUser {
  std::string name;
  std::string password;
};

/// The broker's side of TLS: its certificate and key, and the CA it trusts for client
/// certificates (require_certificate asks every client for one).
struct BrokerTls {
  std::filesystem::path ca_file;
  std::filesystem::path cert_file;
  std::filesystem::path key_file;
  bool require_certificate = false;
};

struct BrokerOptions {
  std::filesystem::path config = shipped_mosquitto_config_dir() / "mosquitto.conf";
  std::filesystem::path acl = shipped_mosquitto_config_dir() / "acl";
  std::vector<BrokerUser> users;
  std::optional<BrokerTls> tls;  ///< set: the one listener speaks TLS only
  /// The broker program; empty: "mosquitto" on PATH, else /usr/sbin/mosquitto.
  std::filesystem::path program;
  std::chrono::milliseconds start_timeout{15000};  ///< until it accepts connections
  std::chrono::milliseconds stop_grace{5000};      ///< after SIGTERM, before SIGKILL
};

/// Why a broker did not start; what() has the reason and the end of the broker's log.
class BrokerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class MosquittoBroker {
 public:
  /// Starts the broker and returns once it accepts connections. Throws BrokerError.
  explicit MosquittoBroker(BrokerOptions options);
  /// stop()s it and removes its temporary folder.
  ~MosquittoBroker();
  MosquittoBroker(const MosquittoBroker&) = delete;
  MosquittoBroker& operator=(const MosquittoBroker&) = delete;

  std::uint16_t port() const { return port_; }
  /// The temporary folder: the generated mosquitto.conf, passwd, the log, the persistence file.
  const std::filesystem::path& dir() const { return dir_; }
  /// The broker's log so far.
  std::string log() const;

  /// SIGTERM, then SIGKILL after the grace (it saves its persistence file on SIGTERM).
  void stop();
  /// Starts it again on the same port with the same files (its persistent sessions back).
  void restart();
  bool running() const { return process_ != nullptr; }
  /// The broker's process id while it runs (-1 otherwise), e.g. to read its CPU time.
  pid_t pid() const { return process_ ? process_->pid() : -1; }

 private:
  void start();

  BrokerOptions options_;
  std::filesystem::path dir_;
  std::uint16_t port_ = 0;
  std::unique_ptr<ChildProcess> process_;
};

/// Replaces the directives of a Mosquitto configuration whose names are keys of `replacements`:
/// the first occurrence becomes the replacement's lines, later occurrences are dropped, and keys
/// absent from `text` are appended. Comments and other directives are kept as they are.
std::string replace_directives(
    const std::string& text, const std::vector<std::pair<std::string, std::string>>& replacements);

}  // namespace rapteam::net::testing
