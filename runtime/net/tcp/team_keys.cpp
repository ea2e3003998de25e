// The team CA and proxy certificates with OpenSSL's C API. Every OpenSSL object is owned by a
// unique_ptr with its free function, so that an error thrown halfway leaks nothing.
#include <cerrno>
#include <cstring>
#include <memory>
#include <set>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <rapteam/net/team_keys.hpp>
#include <rapteam/net/tls_config.hpp>

namespace rapteam::net {

namespace {

namespace fs = std::filesystem;

struct Free {
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
  void operator()(X509* p) const { X509_free(p); }
  void operator()(X509_EXTENSION* p) const { X509_EXTENSION_free(p); }
  void operator()(BIO* p) const { BIO_free_all(p); }
  void operator()(BIGNUM* p) const { BN_free(p); }
};
using Key = std::unique_ptr<EVP_PKEY, Free>;
using Cert = std::unique_ptr<X509, Free>;

// OpenSSL's own reason for the last failure (its error queue), emptied.
[[noreturn]] void fail(const std::string& what) {
  std::string reason;
  while (const unsigned long code = ERR_get_error()) {
    char text[256];
    ERR_error_string_n(code, text, sizeof text);
    reason += reason.empty() ? ": " : "; ";
    reason += text;
  }
  throw KeysError(what + reason);
}

void check(int ok, const char* what) {
  if (ok != 1)
    fail(what);
}

Key new_key() {
  Key key(EVP_EC_gen("P-256"));
  if (!key)
    fail("cannot make an EC P-256 key");
  return key;
}

void add_extension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  std::unique_ptr<X509_EXTENSION, Free> ext(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value));
  if (!ext)
    fail(std::string("cannot make the certificate extension ") + OBJ_nid2sn(nid));
  check(X509_add_ext(cert, ext.get(), -1), "cannot add a certificate extension");
}

// A certificate for `key` named `common_name`, signed by `issuer_key` (`issuer` null: self-signed).
Cert make_certificate(EVP_PKEY* key, const std::string& common_name, X509* issuer,
                      EVP_PKEY* issuer_key, bool ca, int days) {
  Cert cert(X509_new());
  if (!cert)
    fail("cannot make a certificate");
  check(X509_set_version(cert.get(), 2), "cannot set the certificate version");  // v3
  // A random 127-bit serial: certificates made at different times never share one.
  unsigned char serial_bytes[16];
  check(RAND_bytes(serial_bytes, sizeof serial_bytes), "cannot draw a serial number");
  serial_bytes[0] &= 0x7f;
  std::unique_ptr<BIGNUM, Free> serial(BN_bin2bn(serial_bytes, sizeof serial_bytes, nullptr));
  if (!serial || !BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(cert.get())))
    fail("cannot set the serial number");
  // Valid from a minute ago, so that a machine whose clock is slightly behind accepts it.
  if (!X509_gmtime_adj(X509_getm_notBefore(cert.get()), -60) ||
      !X509_gmtime_adj(X509_getm_notAfter(cert.get()), 60L * 60 * 24 * days))
    fail("cannot set the validity");
  X509_NAME* name = X509_get_subject_name(cert.get());
  check(X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>(common_name.c_str()),
                                   static_cast<int>(common_name.size()), -1, 0),
        "cannot set the subject name");
  X509* signer = issuer ? issuer : cert.get();
  check(X509_set_issuer_name(cert.get(), X509_get_subject_name(signer)),
        "cannot set the issuer name");
  check(X509_set_pubkey(cert.get(), key), "cannot set the public key");
  if (ca) {
    add_extension(cert.get(), signer, NID_basic_constraints, "critical,CA:TRUE,pathlen:0");
    add_extension(cert.get(), signer, NID_key_usage, "critical,keyCertSign,cRLSign");
  } else {
    // Every proxy is a TLS server to those who connect to it and a client of those it connects
    // to, so its certificate serves both.
    add_extension(cert.get(), signer, NID_basic_constraints, "critical,CA:FALSE");
    add_extension(cert.get(), signer, NID_key_usage, "critical,digitalSignature");
    add_extension(cert.get(), signer, NID_ext_key_usage, "serverAuth,clientAuth");
  }
  add_extension(cert.get(), signer, NID_subject_key_identifier, "hash");
  add_extension(cert.get(), signer, NID_authority_key_identifier, "keyid:always");
  if (X509_sign(cert.get(), issuer_key ? issuer_key : key, EVP_sha256()) <= 0)
    fail("cannot sign the certificate of '" + common_name + "'");
  return cert;
}

// Opens `path` for writing with `mode` (0600 for keys) whatever the umask, replacing a file only
// when `overwrite`.
std::unique_ptr<BIO, Free> open_for_writing(const fs::path& path, mode_t mode, bool overwrite) {
  const int flags = O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | (overwrite ? 0 : O_EXCL);
  const int fd = ::open(path.c_str(), flags, mode);
  if (fd < 0) {
    const int error = errno;
    throw KeysError(path.string() + ": " +
                    (error == EEXIST ? std::string("exists already (keys are never replaced "
                                                   "unless asked: --force)")
                                     : std::string(std::strerror(error))));
  }
  if (::fchmod(fd, mode) != 0) {  // an existing file keeps its mode through open()
    const int error = errno;
    ::close(fd);
    throw KeysError(path.string() + ": " + std::strerror(error));
  }
  std::unique_ptr<BIO, Free> bio(BIO_new_fd(fd, BIO_CLOSE));
  if (!bio) {
    ::close(fd);
    fail(path.string() + ": cannot write");
  }
  return bio;
}

void write_key(const fs::path& path, EVP_PKEY* key, bool overwrite) {
  auto bio = open_for_writing(path, 0600, overwrite);
  check(PEM_write_bio_PrivateKey(bio.get(), key, nullptr, nullptr, 0, nullptr, nullptr),
        (path.string() + ": cannot write the key").c_str());
}

void write_certificate(const fs::path& path, X509* cert, bool overwrite) {
  auto bio = open_for_writing(path, 0644, overwrite);
  check(PEM_write_bio_X509(bio.get(), cert), (path.string() + ": cannot write").c_str());
}

std::unique_ptr<BIO, Free> open_for_reading(const fs::path& path) {
  std::unique_ptr<BIO, Free> bio(BIO_new_file(path.c_str(), "r"));
  if (!bio)
    fail(path.string() + ": cannot read");
  return bio;
}

}  // namespace

TeamKeysResult make_team_keys(const fs::path& dir, const std::vector<RapId>& proxies,
                              const TeamKeysOptions& options) {
  if (options.days < 1)
    throw KeysError("a certificate must be valid for at least one day");
  for (const RapId& proxy : proxies) {
    if (proxy.empty())
      throw KeysError("a proxy's name is empty");
  }
  std::error_code ec;
  const bool made_dir = !fs::exists(dir, ec);
  fs::create_directories(dir / "proxies", ec);
  if (ec)
    throw KeysError((dir / "proxies").string() + ": " + ec.message());
  // The keys are 0600 whatever the folder's mode; a folder made here is private too.
  if (made_dir)
    fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace, ec);

  TeamKeysResult result;
  const fs::path ca_cert_path = dir / "ca.crt";
  const fs::path ca_key_path = dir / "ca.key";
  Key ca_key;
  Cert ca_cert;
  const bool have_cert = fs::exists(ca_cert_path);
  const bool have_key = fs::exists(ca_key_path);
  if (have_cert != have_key) {
    throw KeysError((have_cert ? ca_key_path : ca_cert_path).string() +
                    ": missing, while its pair exists (remove both to make a new CA)");
  }
  if (have_cert) {
    ca_cert.reset(
        PEM_read_bio_X509(open_for_reading(ca_cert_path).get(), nullptr, nullptr, nullptr));
    if (!ca_cert)
      fail(ca_cert_path.string() + ": not a PEM certificate");
    ca_key.reset(
        PEM_read_bio_PrivateKey(open_for_reading(ca_key_path).get(), nullptr, nullptr, nullptr));
    if (!ca_key)
      fail(ca_key_path.string() + ": not a PEM private key (or one with a password)");
    if (X509_check_private_key(ca_cert.get(), ca_key.get()) != 1)
      fail(ca_key_path.string() + ": not the key of " + ca_cert_path.string());
  } else {
    ca_key = new_key();
    ca_cert = make_certificate(ca_key.get(), options.team_name + " team CA", nullptr, nullptr,
                               /*ca=*/true, options.days);
    write_key(ca_key_path, ca_key.get(), false);
    result.written.push_back(ca_key_path);
    write_certificate(ca_cert_path, ca_cert.get(), false);
    result.written.push_back(ca_cert_path);
    result.made_ca = true;
  }

  std::set<RapId> done;
  for (const RapId& proxy : proxies) {
    if (!done.insert(proxy).second)
      continue;  // named twice: one certificate
    const TlsIdentity files = TlsConfig::from_directory(dir).identity_of(proxy);
    Key key = new_key();
    Cert cert =
        make_certificate(key.get(), proxy, ca_cert.get(), ca_key.get(), /*ca=*/false, options.days);
    write_key(files.private_key, key.get(), options.overwrite);
    result.written.push_back(files.private_key);
    write_certificate(files.certificate, cert.get(), options.overwrite);
    result.written.push_back(files.certificate);
  }
  return result;
}

}  // namespace rapteam::net
