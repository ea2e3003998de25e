#include "tls_context.hpp"

#include <stdexcept>

#include <openssl/ssl.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

namespace rapteam::net::tcp_detail {

namespace ssl = boost::asio::ssl;

std::unique_ptr<ssl::context> make_tls_context(const TlsConfig& config, const RapId& local) {
  auto context = std::make_unique<ssl::context>(ssl::context::tls);
  context->set_options(ssl::context::default_workarounds | ssl::context::no_sslv2 |
                       ssl::context::no_sslv3 | ssl::context::no_tlsv1 | ssl::context::no_tlsv1_1);
  const TlsIdentity identity = config.identity_of(local);
  const auto load = [&](const std::filesystem::path& file, const char* what, auto&& how) {
    boost::system::error_code error;
    how(error);
    if (error) {
      throw std::runtime_error("cannot load the " + std::string(what) + " of proxy '" + local +
                               "' from " + file.string() + ": " + error.message());
    }
  };
  // The team CA is the only trust anchor: no system certificates.
  load(config.ca_certificate, "team CA certificate",
       [&](auto& e) { context->load_verify_file(config.ca_certificate.string(), e); });
  load(identity.certificate, "certificate",
       [&](auto& e) { context->use_certificate_chain_file(identity.certificate.string(), e); });
  load(identity.private_key, "private key", [&](auto& e) {
    context->use_private_key_file(identity.private_key.string(), ssl::context::pem, e);
  });
  if (SSL_CTX_check_private_key(context->native_handle()) != 1) {
    throw std::runtime_error("the private key " + identity.private_key.string() + " of proxy '" +
                             local + "' is not the key of its certificate " +
                             identity.certificate.string());
  }
  context->set_verify_mode(ssl::verify_peer | ssl::verify_fail_if_no_peer_cert);
  return context;
}

std::optional<std::string> peer_proxy_name(SSL* ssl, std::string& why_not) {
  X509* cert = SSL_get1_peer_certificate(ssl);
  if (cert == nullptr) {
    why_not = "it presented no certificate";
    return std::nullopt;
  }
  std::optional<std::string> name;
  if (X509_check_ca(cert) != 0) {
    why_not = "it presented a CA's certificate, not a proxy's";
  } else if (SSL_get_verify_result(ssl) != X509_V_OK) {
    why_not = "its certificate did not verify";
  } else {
    X509_NAME* subject = X509_get_subject_name(cert);
    const int index = X509_NAME_get_index_by_NID(subject, NID_commonName, -1);
    // One CN only: a certificate naming two proxies would let one claim to be either.
    if (index < 0 || X509_NAME_get_index_by_NID(subject, NID_commonName, index) >= 0) {
      why_not = "its certificate names no proxy (one subject CN)";
    } else {
      const ASN1_STRING* data = X509_NAME_ENTRY_get_data(X509_NAME_get_entry(subject, index));
      unsigned char* utf8 = nullptr;
      const int length = ASN1_STRING_to_UTF8(&utf8, data);
      if (length < 0) {
        why_not = "its certificate's CN is not text";
      } else {
        name.emplace(reinterpret_cast<const char*>(utf8), static_cast<std::size_t>(length));
        OPENSSL_free(utf8);
      }
    }
  }
  X509_free(cert);
  return name;
}

std::string handshake_failure(const boost::system::error_code& error, SSL* ssl) {
  std::string text = error.message();
  if (ssl != nullptr) {
    const long verify = SSL_get_verify_result(ssl);
    if (verify != X509_V_OK)
      text += std::string(" (") + X509_verify_cert_error_string(verify) + ")";
  }
  return text;
}

}  // namespace rapteam::net::tcp_detail
