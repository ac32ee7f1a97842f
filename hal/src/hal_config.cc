#include "skate/hal/hal_config.h"

#include <tinyxml2.h>

#include <cmath>
#include <filesystem>

#include "skate/config/xml_document.h"

namespace fs = std::filesystem;

// fs::exists throws on a name the OS refuses (too long, say): a config naming such a file gets
// the same clear "does not exist" error as any missing file (found by config_loader_fuzz).
[[maybe_unused]] static bool PathExists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

namespace skate::hal {

HalConfig LoadHalConfig(const std::string& path) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  HalConfig config;
  config.file = abs.string();
  const std::string& file = path;
  const XmlDocument doc = XmlDocument::Load(path);
  const tinyxml2::XMLElement& root = doc.Root("skate_hal");
  xml::CheckAttributes(file, root, {"name", "format"});
  xml::CheckChildren(file, root, {"robot", "driver", "safety"});
  config.name = xml::RequiredString(file, root, "name");
  const std::string format = xml::RequiredString(file, root, "format");
  if (format != "1")
    xml::Fail(file, root, "attribute 'format': expected \"1\", got \"" + format + "\"");

  const tinyxml2::XMLElement* robot = xml::Child(file, root, "robot", true);
  xml::CheckAttributes(file, *robot, {"config"});
  xml::CheckChildren(file, *robot, {});
  fs::path robot_path = xml::RequiredString(file, *robot, "config");
  if (robot_path.is_relative()) robot_path = abs.parent_path() / robot_path;
  config.robot_config = robot_path.lexically_normal().string();
  if (!PathExists(config.robot_config)) {
    xml::Fail(file, *robot, "attribute 'config': no such file '" + config.robot_config + "'");
  }

  const tinyxml2::XMLElement* driver = xml::Child(file, root, "driver", true);
  xml::CheckAttributes(file, *driver, {"class", "library"});
  config.driver = PluginConfig{"driver", xml::RequiredString(file, *driver, "class"),
                               xml::OptionalString(*driver, "library", ""),
                               xml::ReadParams(file, *driver, xml::Describe(*driver))};
  if (!config.driver.library.empty() && fs::path(config.driver.library).is_relative()) {
    config.driver.library = (abs.parent_path() / config.driver.library).lexically_normal();
  }

  SafetyOptions& s = config.safety;
  if (const tinyxml2::XMLElement* safety = xml::Child(file, root, "safety", false)) {
    xml::CheckAttributes(file, *safety,
                         {"command_timeout_periods", "damping", "soft_start", "kp_max", "kd_max",
                          "position_margin", "overspeed_factor", "torque_scale"});
    xml::CheckChildren(file, *safety, {});
    config.command_timeout_periods =
        xml::OptionalDouble(file, *safety, "command_timeout_periods", 3, 1, 1000);
    if (config.command_timeout_periods != std::round(config.command_timeout_periods)) {
      xml::Fail(file, *safety, "attribute 'command_timeout_periods': expected a whole number");
    }
    s.damping_kd = xml::OptionalDouble(file, *safety, "damping", s.damping_kd, 0.0, 100.0);
    config.soft_start_seconds = xml::OptionalDouble(file, *safety, "soft_start", 0.5, 0.0, 10.0);
    s.kp_max = xml::OptionalDouble(file, *safety, "kp_max", s.kp_max, 0.0, 1e5);
    s.kd_max = xml::OptionalDouble(file, *safety, "kd_max", s.kd_max, 0.0, 1e4);
    s.position_margin =
        xml::OptionalDouble(file, *safety, "position_margin", s.position_margin, 0.0, 1.0);
    s.overspeed_factor =
        xml::OptionalDouble(file, *safety, "overspeed_factor", s.overspeed_factor, 1.0, 10.0);
    s.torque_scale = xml::OptionalDouble(file, *safety, "torque_scale", s.torque_scale, 0.0, 1.0);
  }
  return config;
}

SafetyOptions ResolveSafety(const HalConfig& config, double control_hz) {
  SafetyOptions s = config.safety;
  s.command_timeout_periods = static_cast<int>(config.command_timeout_periods);
  s.soft_start_periods = static_cast<int>(std::lround(config.soft_start_seconds * control_hz));
  return s;
}

}  // namespace skate::hal
