// MqttLink over TLS to the broker, with certificates the test makes with the openssl command (as
// examples/deployment/mosquitto/README.md does): a CA, and a broker certificate it signs for
// 127.0.0.1.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "mqtt_test_support.hpp"

namespace rapteam::net::mqtt_test {
namespace {

using testing::BrokerOptions;
using testing::BrokerTls;
using testing::MosquittoBroker;
using State = MqttConnection::State;

void openssl(std::vector<std::string> args) {
  args.insert(args.begin(), "openssl");
  const std::string what = ::testing::PrintToString(args);
  const int status = testing::run_to_end(std::move(args));
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << what;
}

// A CA (<name>.crt, <name>.key) in `dir`.
void make_ca(const std::filesystem::path& dir, const std::string& name) {
  openssl({"req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes",
           "-keyout", (dir / (name + ".key")).string(), "-out", (dir / (name + ".crt")).string(),
           "-days", "2", "-subj", "/CN=" + name, "-addext", "basicConstraints=critical,CA:TRUE",
           "-addext", "keyUsage=critical,keyCertSign,cRLSign"});
}

// broker.crt and broker.key in `dir`, signed by the CA `ca`, for the address 127.0.0.1.
void make_broker_certificate(const std::filesystem::path& dir, const std::string& ca) {
  const auto ext = dir / "broker.ext";
  std::ofstream(ext) << "subjectAltName=IP:127.0.0.1\nextendedKeyUsage=serverAuth\n";
  openssl({"req", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes", "-keyout",
           (dir / "broker.key").string(), "-out", (dir / "broker.csr").string(), "-subj",
           "/CN=rapteam-broker"});
  openssl({"x509", "-req", "-in", (dir / "broker.csr").string(), "-CA",
           (dir / (ca + ".crt")).string(), "-CAkey", (dir / (ca + ".key")).string(),
           "-CAcreateserial", "-out", (dir / "broker.crt").string(), "-days", "2", "-extfile",
           ext.string()});
}

class MqttTlsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = std::filesystem::temp_directory_path() / "rapteam-mqtt-tls-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    keys_ = pattern;
    ASSERT_NO_FATAL_FAILURE(make_ca(keys_, "team-ca"));
    ASSERT_NO_FATAL_FAILURE(make_ca(keys_, "other-ca"));
    ASSERT_NO_FATAL_FAILURE(make_broker_certificate(keys_, "team-ca"));
    BrokerOptions options;
    options.users = team_users();
    options.tls = BrokerTls{keys_ / "team-ca.crt", keys_ / "broker.crt", keys_ / "broker.key"};
    broker_ = std::make_unique<MosquittoBroker>(std::move(options));
  }
  void TearDown() override {
    broker_.reset();
    std::error_code ignored;
    std::filesystem::remove_all(keys_, ignored);
  }

  MqttConfig config(const std::string& ca) const {
    MqttConfig config = team_config(broker_->port());
    config.tls = MqttTls{(keys_ / (ca + ".crt")).string()};
    return config;
  }

  boost::asio::io_context io_;
  RecordingLog log_;
  std::filesystem::path keys_;
  std::unique_ptr<MosquittoBroker> broker_;
};

TEST_F(MqttTlsTest, FramesFlowOverTlsToTheBroker) {
  MqttLink alpha_link(io_, config("team-ca"), log_);
  MqttLink bravo_link(io_, config("team-ca"), log_);
  std::vector<wire::Frame> at_bravo;
  alpha_link.open("alpha", {}, {});
  bravo_link.open("bravo", [&](wire::Frame f) { at_bravo.push_back(std::move(f)); }, {});
  ASSERT_TRUE(run_until(io_, [&] {
    return alpha_link.connection("alpha").state == State::Connected &&
           bravo_link.connection("bravo").state == State::Connected;
  })) << log_.all();
  for (std::uint64_t seq = 1; seq <= 3; ++seq)
    alpha_link.send(data_frame("alpha", "bravo", seq));
  ASSERT_TRUE(run_until(io_, [&] { return at_bravo.size() >= 3; })) << log_.all();
  for (std::uint64_t seq = 1; seq <= 3; ++seq)
    EXPECT_EQ(summary(at_bravo[seq - 1]), summary(data_frame("alpha", "bravo", seq)));
}

TEST_F(MqttTlsTest, ABrokerWhoseCertificateTheTeamsCaDidNotSignIsNotTrusted) {
  MqttLink link(io_, config("other-ca"), log_);
  link.open("alpha", {}, {});
  ASSERT_TRUE(run_until(io_, [&] { return link.connection("alpha").state == State::Refused; }))
      << log_.all();
  EXPECT_NE(link.connection("alpha").reason.find("certificate verify failed"), std::string::npos)
      << link.connection("alpha").reason;
}

TEST_F(MqttTlsTest, APlainConnectionToTheTlsListenerIsNotAccepted) {
  MqttLink link(io_, team_config(broker_->port()), log_);
  link.open("alpha", {}, {});
  // The broker answers a plain CONNECT by closing the connection; the link keeps trying and says
  // why, and never gets to Connected.
  ASSERT_TRUE(run_until(io_, [&] { return !link.connection("alpha").reason.empty(); }))
      << log_.all();
  EXPECT_NE(link.connection("alpha").state, State::Connected);
}

TEST_F(MqttTlsTest, ACaFileThatCannotBeReadIsRefusedAtOpen) {
  MqttConfig missing = config("team-ca");
  missing.tls->ca_file = (keys_ / "no-such-ca.crt").string();
  MqttLink link(io_, missing, log_);
  EXPECT_THROW(link.open("alpha", {}, {}), std::runtime_error);
}

}  // namespace
}  // namespace rapteam::net::mqtt_test
