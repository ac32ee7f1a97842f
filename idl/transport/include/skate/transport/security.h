#pragma once
// DDS-Security (Fast DDS 2.9 builtin plugins: PKI-DH authentication, Access-Permissions,
// AES-GCM-GMAC crypto) for a Skate participant. The files come from a directory made by
// `skate security init DIR`:
//
//   DIR/ca/ca.pem                   identity CA and permissions CA (one CA plays both roles)
//   DIR/governance.p7s              domain governance, S/MIME-signed by the CA
//   DIR/<identity>/cert.pem         the identity's certificate, signed by the CA
//   DIR/<identity>/key.pem          its private key
//   DIR/<identity>/permissions.p7s  its permissions (grants per topic), S/MIME-signed by the CA
//
// Identities: host, sim, hal, teleop, observer (reads status, may publish nothing).
//
//   SKATE_DDS_SECURITY  the directory, when a tool's option does not give one; unset or empty:
//                       security off.

#include <string>

namespace skate::transport {

inline constexpr const char* kSecurityEnvVar = "SKATE_DDS_SECURITY";

struct SecurityFiles {
  std::string identity_ca;
  std::string identity_certificate;
  std::string private_key;
  std::string permissions_ca;
  std::string governance;
  std::string permissions;
  bool enabled() const { return !identity_certificate.empty(); }
};

// The files of `identity` in `dir` (absolute paths). An empty `dir` gives disabled files.
SecurityFiles SecurityFilesIn(const std::string& dir, const std::string& identity);

// `option` when not empty, else $SKATE_DDS_SECURITY (possibly empty: security off).
std::string ResolveSecurityDir(const std::string& option);

// Checks what Fast DDS would otherwise only log (and then refuse to create the participant):
// every file exists and parses, the certificate verifies against the identity CA and matches
// the private key, governance and permissions carry a valid S/MIME signature of the
// permissions CA. Throws std::runtime_error naming the file and what is wrong.
void CheckSecurityFiles(const SecurityFiles& files);

}  // namespace skate::transport
