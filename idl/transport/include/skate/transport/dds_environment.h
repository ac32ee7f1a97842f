#pragma once
// Where the DDS settings come from. Fast DDS 2.9 reads no domain variable of its own, so Skate
// defines one; precedence is always: a tool's command-line option, then the environment, then
// the robot config.
//
//   SKATE_DDS_DOMAIN    domain id 0..232 (UDP ports 7400 + 250 * id): overrides <dds domain>.
//   SKATE_DDS_PROFILES  path of the Fast DDS XML profiles file to use instead of the shipped
//                       configs/dds/skate_dds_profiles.xml.

#include <optional>
#include <string>
#include <vector>

namespace skate::transport {

inline constexpr const char* kDomainEnvVar = "SKATE_DDS_DOMAIN";
inline constexpr const char* kProfilesEnvVar = "SKATE_DDS_PROFILES";
inline constexpr const char* kProfilesFileName = "skate_dds_profiles.xml";
inline constexpr int kMaxDomainId = 232;  // the highest id whose UDP ports fit in 16 bits

// The domain id to use: `option` when set, else $SKATE_DDS_DOMAIN when set, else
// `config_domain`. Throws std::invalid_argument naming the source when a value is not an
// integer in 0..232.
int ResolveDomain(int config_domain, std::optional<int> option = std::nullopt);

// Parses a domain id ("42"); nullopt unless a whole integer in 0..232.
std::optional<int> ParseDomain(const std::string& text);

// The profiles file: $SKATE_DDS_PROFILES when set (it must exist), else the first existing of
// <dir of this executable>/../share/skate/configs/dds/skate_dds_profiles.xml (installed) and
// <source tree>/configs/dds/skate_dds_profiles.xml (build tree). Throws std::runtime_error
// listing every place searched when none exists.
std::string FindProfilesFile();

// The candidates FindProfilesFile looks at, in order (for error messages and tests).
std::vector<std::string> ProfilesSearchPath();

}  // namespace skate::transport
