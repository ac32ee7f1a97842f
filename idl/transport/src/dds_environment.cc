#include "skate/transport/dds_environment.h"

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace skate::transport {

namespace internal {
namespace {

// The directory of the running executable; empty when /proc is unavailable.
std::filesystem::path ExecutableDir() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path{} : exe.parent_path();
}

}  // namespace
}  // namespace internal

std::optional<int> ParseDomain(const std::string& text) {
  int value = -1;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc{} || ptr != end || value < 0 || value > kMaxDomainId) {
    return std::nullopt;
  }
  return value;
}

int ResolveDomain(int config_domain, std::optional<int> option) {
  if (option) {
    if (*option < 0 || *option > kMaxDomainId) {
      throw std::invalid_argument("DDS domain option " + std::to_string(*option) +
                                  " is outside 0.." + std::to_string(kMaxDomainId));
    }
    return *option;
  }
  if (const char* env = std::getenv(kDomainEnvVar); env != nullptr && *env != '\0') {
    const auto value = ParseDomain(env);
    if (!value) {
      throw std::invalid_argument(std::string(kDomainEnvVar) + "=\"" + env +
                                  "\" is not a domain id in 0.." + std::to_string(kMaxDomainId));
    }
    return *value;
  }
  if (config_domain < 0 || config_domain > kMaxDomainId) {
    throw std::invalid_argument("robot config DDS domain " + std::to_string(config_domain) +
                                " is outside 0.." + std::to_string(kMaxDomainId));
  }
  return config_domain;
}

std::vector<std::string> ProfilesSearchPath() {
  std::vector<std::string> paths;
  if (const auto dir = internal::ExecutableDir(); !dir.empty()) {
    paths.push_back((dir / ".." / "share" / "skate" / "configs" / "dds" / kProfilesFileName)
                        .lexically_normal()
                        .string());
  }
#ifdef SKATE_DDS_SOURCE_PROFILES_DIR
  // Build tree only: the executables are not installed yet.
  paths.push_back(std::string(SKATE_DDS_SOURCE_PROFILES_DIR) + "/" + kProfilesFileName);
#endif
  return paths;
}

std::string FindProfilesFile() {
  if (const char* env = std::getenv(kProfilesEnvVar); env != nullptr && *env != '\0') {
    if (!std::filesystem::is_regular_file(env)) {
      throw std::runtime_error(std::string(kProfilesEnvVar) + "=\"" + env + "\": no such file");
    }
    return env;
  }
  const auto paths = ProfilesSearchPath();
  for (const auto& path : paths) {
    if (std::filesystem::is_regular_file(path)) return path;
  }
  std::string message = std::string("DDS profiles file ") + kProfilesFileName + " not found; set " +
                        kProfilesEnvVar + " or install it. Searched:";
  for (const auto& path : paths) message += "\n  " + path;
  throw std::runtime_error(message);
}

}  // namespace skate::transport
