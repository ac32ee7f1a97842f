#include "skate/config/robot_config.h"

#include <tinyxml2.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "parse_number.h"
#include "skate/config/xml_document.h"

namespace fs = std::filesystem;

// fs::exists throws on a name the OS refuses (too long, say): a config naming such a file gets
// the same clear "does not exist" error as any missing file (found by config_loader_fuzz).
[[maybe_unused]] static bool PathExists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

namespace skate {

std::string PluginConfig::Where() const {
  return "<" + element + "> at " + params.file() + ":" + std::to_string(params.line());
}

int RobotConfig::physics_steps_per_control() const {
  return static_cast<int>(std::lround(physics_hz / control_hz));
}

namespace {

PluginConfig ReadPlugin(const std::string& file, const tinyxml2::XMLElement& root,
                        const char* element, const char* class_attribute) {
  const tinyxml2::XMLElement* e = xml::Child(file, root, element, true);
  xml::CheckAttributes(file, *e, {class_attribute, "library"});
  PluginConfig p{element, xml::RequiredString(file, *e, class_attribute),
                 xml::OptionalString(*e, "library", ""),
                 xml::ReadParams(file, *e, xml::Describe(*e))};
  return p;
}

Eigen::VectorXd ParseNumbers(const std::string& file, const tinyxml2::XMLElement& e,
                             const char* attribute) {
  const std::string text = xml::RequiredString(file, e, attribute);
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    const auto v = internal::ParseFiniteDouble(token);
    if (!v) {
      xml::Fail(file, e,
                std::string("attribute '") + attribute +
                    "': expected whitespace-separated numbers, got '" + text + "'");
    }
    values.push_back(*v);
  }
  if (values.empty()) {
    xml::Fail(file, e, std::string("attribute '") + attribute + "': expected at least one number");
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace

RobotConfig LoadRobotConfig(const std::string& path) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  RobotConfig config;
  config.file = abs.string();
  config.directory = abs.parent_path().string();
  const std::string& file = path;  // messages name the file as the user gave it

  const XmlDocument doc = XmlDocument::Load(path);
  const tinyxml2::XMLElement& root = doc.Root("skate_robot");
  xml::CheckAttributes(file, root, {"name", "format"});
  xml::CheckChildren(
      file, root, {"urdf", "legs", "rates", "dds", "skate", "estimator", "planner", "controller"});
  config.name = xml::RequiredString(file, root, "name");
  const std::string format = xml::RequiredString(file, root, "format");
  if (format != "1")
    xml::Fail(file, root, "attribute 'format': expected \"1\", got \"" + format + "\"");

  const tinyxml2::XMLElement* urdf = xml::Child(file, root, "urdf", true);
  xml::CheckAttributes(file, *urdf, {"file"});
  xml::CheckChildren(file, *urdf, {});
  fs::path urdf_path = xml::RequiredString(file, *urdf, "file");
  if (urdf_path.is_relative()) urdf_path = abs.parent_path() / urdf_path;
  config.urdf_file = urdf_path.lexically_normal().string();
  if (!PathExists(config.urdf_file)) {
    xml::Fail(file, *urdf, "attribute 'file': no such file '" + config.urdf_file + "'");
  }

  const tinyxml2::XMLElement* legs = xml::Child(file, root, "legs", true);
  xml::CheckAttributes(file, *legs, {});
  xml::CheckChildren(file, *legs, {"leg"});
  std::set<std::string> leg_names;
  for (const tinyxml2::XMLElement* leg = legs->FirstChildElement("leg"); leg != nullptr;
       leg = leg->NextSiblingElement("leg")) {
    xml::CheckAttributes(file, *leg, {"name", "foot_frame", "nominal_joint_positions"});
    xml::CheckChildren(file, *leg, {});
    LegConfig l{xml::RequiredString(file, *leg, "name"),
                xml::RequiredString(file, *leg, "foot_frame"),
                ParseNumbers(file, *leg, "nominal_joint_positions"), leg->GetLineNum()};
    if (!leg_names.insert(l.name).second)
      xml::Fail(file, *leg, "duplicate leg name '" + l.name + "'");
    config.legs.push_back(std::move(l));
  }
  if (config.legs.empty()) xml::Fail(file, *legs, "expected at least one <leg>");

  if (const tinyxml2::XMLElement* rates = xml::Child(file, root, "rates", false)) {
    xml::CheckAttributes(file, *rates, {"control_hz", "physics_hz"});
    xml::CheckChildren(file, *rates, {});
    config.control_hz = xml::OptionalDouble(file, *rates, "control_hz", 400.0, 1.0, 10000.0);
    config.physics_hz = xml::OptionalDouble(file, *rates, "physics_hz", 1200.0, 1.0, 100000.0);
    const double ratio = config.physics_hz / config.control_hz;
    if (ratio < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-9) {
      xml::Fail(file, *rates,
                "expected physics_hz to be a whole multiple of control_hz (got " +
                    std::to_string(config.physics_hz) + " / " + std::to_string(config.control_hz) +
                    ")");
    }
  }

  if (const tinyxml2::XMLElement* dds = xml::Child(file, root, "dds", false)) {
    xml::CheckAttributes(file, *dds, {"domain", "profile"});
    xml::CheckChildren(file, *dds, {});
    config.dds_domain = static_cast<int>(xml::OptionalDouble(file, *dds, "domain", 0, 0, 232));
    if (const char* d = dds->Attribute("domain"); d != nullptr && !internal::ParseInteger(d)) {
      xml::Fail(
          file, *dds,
          std::string("attribute 'domain': expected an integer in [0, 232], got '") + d + "'");
    }
    config.dds_profile = xml::OptionalString(*dds, "profile", "loopback");
    if (config.dds_profile != "loopback" && config.dds_profile != "lan") {
      xml::Fail(file, *dds,
                "attribute 'profile': expected \"loopback\" or \"lan\", got \"" +
                    config.dds_profile + "\"");
    }
  }

  config.skate = ReadPlugin(file, root, "skate", "model");
  config.estimator = ReadPlugin(file, root, "estimator", "class");
  config.planner = ReadPlugin(file, root, "planner", "class");
  config.controller = ReadPlugin(file, root, "controller", "class");
  return config;
}

}  // namespace skate
