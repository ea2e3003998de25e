// The team's keys: a CA, and per proxy a certificate naming it, signed by the CA; key files
// readable by their owner only; an existing CA reused to add proxies; nothing replaced unasked.
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>

#include <rapteam/net/team_keys.hpp>
#include <rapteam/net/tls_config.hpp>

#include "tcp_fixture.hpp"

namespace rapteam::net::tcp_test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

unsigned mode_of(const fs::path& file) {
  struct stat info {};
  EXPECT_EQ(::stat(file.c_str(), &info), 0) << file;
  return info.st_mode & 0777;
}

X509* read_certificate(const fs::path& file) {
  FILE* f = std::fopen(file.c_str(), "r");
  EXPECT_NE(f, nullptr) << file;
  if (f == nullptr)
    return nullptr;
  X509* cert = PEM_read_X509(f, nullptr, nullptr, nullptr);
  std::fclose(f);
  return cert;
}

std::string common_name(X509* cert) {
  char name[256] = {};
  X509_NAME_get_text_by_NID(X509_get_subject_name(cert), NID_commonName, name, sizeof name);
  return name;
}

// Verifies `leaf` against `ca` alone, as a TLS peer does.
bool signed_by(X509* leaf, X509* ca) {
  X509_STORE* store = X509_STORE_new();
  X509_STORE_add_cert(store, ca);
  X509_STORE_CTX* ctx = X509_STORE_CTX_new();
  X509_STORE_CTX_init(ctx, store, leaf, nullptr);
  const bool ok = X509_verify_cert(ctx) == 1;
  X509_STORE_CTX_free(ctx);
  X509_STORE_free(store);
  return ok;
}

TEST(TeamKeys, EveryProxyGetsACertificateNamingItSignedByTheTeamCa) {
  TempDir dir("keys_sign");
  const auto result = make_team_keys(dir.path(), {"chief", "fire brigade 1"});
  EXPECT_TRUE(result.made_ca);
  const TlsConfig tls = TlsConfig::from_directory(dir.path());
  X509* ca = read_certificate(tls.ca_certificate);
  ASSERT_NE(ca, nullptr);
  EXPECT_EQ(common_name(ca), "rapteam team CA");
  for (const char* proxy : {"chief", "fire brigade 1"}) {
    X509* cert = read_certificate(tls.identity_of(proxy).certificate);
    ASSERT_NE(cert, nullptr) << proxy;
    EXPECT_EQ(common_name(cert), proxy);
    EXPECT_TRUE(signed_by(cert, ca)) << proxy;
    EXPECT_EQ(X509_check_ca(cert), 0) << proxy << " must not be able to sign certificates";
    X509_free(cert);
  }
  X509_free(ca);
  EXPECT_EQ(result.written.size(), 6u);
}

TEST(TeamKeys, KeyFilesAreReadableByTheirOwnerOnly) {
  TempDir dir("keys_mode");
  const mode_t old = ::umask(0);  // even a permissive umask makes private keys
  make_team_keys(dir.path(), {"a"});
  ::umask(old);
  EXPECT_EQ(mode_of(dir.path() / "ca.key"), 0600u);
  EXPECT_EQ(mode_of(TlsConfig::from_directory(dir.path()).identity_of("a").private_key), 0600u);
  EXPECT_EQ(mode_of(dir.path() / "ca.crt"), 0644u);
}

TEST(TeamKeys, AFolderWithACaSignsNewProxiesWithItSoATeamCanGrow) {
  TempDir dir("keys_grow");
  make_team_keys(dir.path(), {"a"});
  const auto second = make_team_keys(dir.path(), {"b"});
  EXPECT_FALSE(second.made_ca);
  const TlsConfig tls = TlsConfig::from_directory(dir.path());
  X509* ca = read_certificate(tls.ca_certificate);
  X509* a = read_certificate(tls.identity_of("a").certificate);
  X509* b = read_certificate(tls.identity_of("b").certificate);
  ASSERT_TRUE(ca && a && b);
  EXPECT_TRUE(signed_by(a, ca));
  EXPECT_TRUE(signed_by(b, ca));
  X509_free(ca);
  X509_free(a);
  X509_free(b);
}

TEST(TeamKeys, AProxysExistingKeysAreNotReplacedUnlessAsked) {
  TempDir dir("keys_keep");
  make_team_keys(dir.path(), {"a"});
  try {
    make_team_keys(dir.path(), {"a"});
    FAIL() << "replaced a key";
  } catch (const KeysError& error) {
    EXPECT_THAT(error.what(), HasSubstr("a.key: exists already"));
  }
  TeamKeysOptions force;
  force.overwrite = true;
  EXPECT_NO_THROW(make_team_keys(dir.path(), {"a"}, force));
}

TEST(TeamKeys, ACaCertificateWithoutItsKeyIsAnErrorNotANewCa) {
  TempDir dir("keys_half");
  make_team_keys(dir.path(), {"a"});
  fs::remove(dir.path() / "ca.key");
  EXPECT_THROW(make_team_keys(dir.path(), {"b"}), KeysError);
}

}  // namespace
}  // namespace rapteam::net::tcp_test
