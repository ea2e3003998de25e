#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <pwd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <rapteam/net/testing/mosquitto_broker.hpp>

namespace rapteam::net::testing {

namespace {

using Clock = std::chrono::steady_clock;
namespace asio = boost::asio;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out)
    throw BrokerError("cannot write " + path.string());
}

// A port nobody listens on now: bind port 0 on loopback and read back what the kernel chose. The
// broker binds it a moment later; start() tries another if someone took it in between.
std::uint16_t free_loopback_port() {
  asio::io_context io;
  asio::ip::tcp::acceptor acceptor(io, {asio::ip::address_v4::loopback(), 0});
  return acceptor.local_endpoint().port();
}

bool accepts_connections(std::uint16_t port) {
  asio::io_context io;
  asio::ip::tcp::socket socket(io);
  boost::system::error_code error;
  socket.connect({asio::ip::address_v4::loopback(), port}, error);
  return !error;
}

std::filesystem::path find_program(const std::filesystem::path& given) {
  if (!given.empty())
    return given;
  if (const char* path = std::getenv("PATH")) {
    std::istringstream dirs(path);
    for (std::string dir; std::getline(dirs, dir, ':');) {
      const auto candidate = std::filesystem::path(dir) / "mosquitto";
      if (!dir.empty() && ::access(candidate.c_str(), X_OK) == 0)
        return candidate;
    }
  }
  return "/usr/sbin/mosquitto";
}

// The broker drops its privileges to this user when started as root (by default to "mosquitto",
// which could not read the test's files): the user the test runs as.
std::string current_user() {
  const passwd* entry = ::getpwuid(::geteuid());
  return entry != nullptr ? entry->pw_name : "root";
}

std::string tail(const std::string& text, std::size_t lines) {
  std::size_t at = text.size();
  for (std::size_t n = 0; n <= lines && at > 0; ++n) {
    at = text.rfind('\n', at - 1);
    if (at == std::string::npos)
      return text;
  }
  return text.substr(at + 1);
}

}  // namespace

std::filesystem::path shipped_mosquitto_config_dir() {
  return RAPTEAM_MOSQUITTO_CONFIG_DIR;
}

std::string replace_directives(
    const std::string& text, const std::vector<std::pair<std::string, std::string>>& replacements) {
  std::map<std::string, const std::string*> wanted;
  for (const auto& [key, lines] : replacements)
    wanted.emplace(key, &lines);
  std::map<std::string, bool> done;
  std::ostringstream out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    const auto it = key.empty() || key.front() == '#' ? wanted.end() : wanted.find(key);
    if (it == wanted.end()) {
      out << line << '\n';
      continue;
    }
    if (!done[key])
      out << *it->second << '\n';
    done[key] = true;
  }
  for (const auto& [key, lines] : replacements)
    if (!done[key])
      out << lines << '\n';
  return out.str();
}

MosquittoBroker::MosquittoBroker(BrokerOptions options) : options_(std::move(options)) {
  std::string pattern = (std::filesystem::temp_directory_path() / "rapteam-mosquitto-XXXXXX");
  if (::mkdtemp(pattern.data()) == nullptr)
    throw BrokerError("cannot make a temporary folder for the broker");
  dir_ = pattern;

  const auto passwd = dir_ / "passwd";
  write_text(passwd, "");
  for (const auto& user : options_.users) {
    const int status =
        run_to_end({"mosquitto_passwd", "-b", passwd.string(), user.name, user.password});
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw BrokerError("mosquitto_passwd could not add user '" + user.name + "'");
  }

  // Someone may take the free port before the broker binds it: then try another, a few times.
  for (int attempt = 0;; ++attempt) {
    port_ = free_loopback_port();
    try {
      start();
      return;
    } catch (const BrokerError&) {
      if (attempt == 2 || log().find("Address already in use") == std::string::npos)
        throw;
    }
  }
}

MosquittoBroker::~MosquittoBroker() {
  stop();
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

std::string MosquittoBroker::log() const {
  return read_text(dir_ / "mosquitto.log");
}

void MosquittoBroker::start() {
  std::string listener = "listener " + std::to_string(port_) + " 127.0.0.1";
  if (const auto& tls = options_.tls) {
    listener += "\ncafile " + tls->ca_file.string() + "\ncertfile " + tls->cert_file.string() +
                "\nkeyfile " + tls->key_file.string();
    if (tls->require_certificate)
      listener += "\nrequire_certificate true";
  }
  const std::string config =
      replace_directives(read_text(options_.config),
                         {{"listener", listener},
                          {"password_file", "password_file " + (dir_ / "passwd").string()},
                          {"acl_file", "acl_file " + options_.acl.string()},
                          {"persistence_location", "persistence_location " + dir_.string() + "/"},
                          {"log_dest", "log_dest file " + (dir_ / "mosquitto.log").string()},
                          {"user", "user " + current_user()}});
  const auto conf = dir_ / "mosquitto.conf";
  write_text(conf, config);

  process_ = std::make_unique<ChildProcess>(
      std::vector<std::string>{find_program(options_.program).string(), "-c", conf.string()},
      ChildOutput::Discard);  // it logs to its file
  const auto deadline = Clock::now() + options_.start_timeout;
  while (!accepts_connections(port_)) {
    if (!process_->running() || Clock::now() >= deadline) {
      const bool ended = !process_->running();
      process_->stop(options_.stop_grace);
      process_.reset();
      throw BrokerError(std::string("mosquitto ") +
                        (ended ? "ended" : "did not accept connections in time") + " (port " +
                        std::to_string(port_) + "); its log ends:\n" + tail(log(), 20));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void MosquittoBroker::stop() {
  if (!process_)
    return;
  process_->stop(options_.stop_grace);
  process_.reset();
}

void MosquittoBroker::restart() {
  stop();
  start();
}

}  // namespace rapteam::net::testing
