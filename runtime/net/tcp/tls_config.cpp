#include <cstdio>

#include <rapteam/net/tls_config.hpp>

namespace rapteam::net {

TlsIdentity TlsConfig::identity_of(const RapId& proxy) const {
  if (const auto it = identities.find(proxy); it != identities.end())
    return it->second;
  const std::string stem = key_file_stem(proxy);
  return {key_directory / "proxies" / (stem + ".crt"), key_directory / "proxies" / (stem + ".key")};
}

TlsConfig TlsConfig::from_directory(const std::filesystem::path& dir) {
  TlsConfig config;
  config.ca_certificate = dir / "ca.crt";
  config.key_directory = dir;
  return config;
}

std::string key_file_stem(std::string_view proxy) {
  std::string stem;
  for (std::size_t i = 0; i < proxy.size(); ++i) {
    const auto c = static_cast<unsigned char>(proxy[i]);
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '_' || (c == '.' && i > 0);
    if (plain) {
      stem += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      stem += hex;
    }
  }
  return stem;
}

}  // namespace rapteam::net
