#include "skate/config/scenario_config.h"

#include <tinyxml2.h>

#include <cmath>
#include <filesystem>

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

const char* ToString(SkateMode mode) {
  switch (mode) {
    case SkateMode::kStand:
      return "stand";
    case SkateMode::kSkateForward:
      return "skate_forward";
    case SkateMode::kSkateBackward:
      return "skate_backward";
    case SkateMode::kWalk:
      return "walk";
  }
  return "unknown";
}

bool ParseSkateMode(const std::string& text, SkateMode* mode) {
  for (SkateMode m :
       {SkateMode::kStand, SkateMode::kSkateForward, SkateMode::kSkateBackward, SkateMode::kWalk}) {
    if (text == ToString(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

OperatorCommand ScenarioConfig::CommandAt(std::int64_t step, double control_hz) const {
  OperatorCommand current;
  for (const TimedCommand& c : commands) {
    if (std::llround(c.time * control_hz) > step) break;
    current = c.command;
  }
  return current;
}

namespace {
std::string Resolve(const fs::path& dir, const std::string& file) {
  fs::path p(file);
  if (p.is_relative()) p = dir / p;
  return p.lexically_normal().string();
}
}  // namespace

ScenarioConfig LoadScenario(const std::string& path) {
  const std::string& file = path;
  const fs::path dir = fs::absolute(path).parent_path();
  const XmlDocument doc = XmlDocument::Load(path);
  const tinyxml2::XMLElement& root = doc.Root("skate_scenario");
  xml::CheckAttributes(file, root, {"name", "format"});
  xml::CheckChildren(file, root, {"robot", "world", "run", "commands", "criteria"});
  ScenarioConfig s;
  s.file = fs::absolute(path).string();
  s.name = xml::RequiredString(file, root, "name");
  if (xml::RequiredString(file, root, "format") != "1") {
    xml::Fail(file, root, "attribute 'format': expected \"1\"");
  }
  const tinyxml2::XMLElement* robot = xml::Child(file, root, "robot", true);
  xml::CheckAttributes(file, *robot, {"config"});
  s.robot_config = Resolve(dir, xml::RequiredString(file, *robot, "config"));
  if (!PathExists(s.robot_config)) {
    xml::Fail(file, *robot, "attribute 'config': no such file '" + s.robot_config + "'");
  }
  const tinyxml2::XMLElement* world = xml::Child(file, root, "world", true);
  xml::CheckAttributes(file, *world, {"file"});
  s.world_file = Resolve(dir, xml::RequiredString(file, *world, "file"));
  if (!PathExists(s.world_file)) {
    xml::Fail(file, *world, "attribute 'file': no such file '" + s.world_file + "'");
  }
  const tinyxml2::XMLElement* run = xml::Child(file, root, "run", true);
  xml::CheckAttributes(file, *run, {"duration", "seed"});
  s.duration = xml::RequiredDouble(file, *run, "duration", 0.01, 3600.0);
  const std::string seed = xml::OptionalString(*run, "seed", "1");
  const auto seed_value = internal::ParseInteger(seed);
  if (!seed_value || *seed_value < 0) {
    xml::Fail(file, *run, "attribute 'seed': expected a non-negative integer, got '" + seed + "'");
  }
  s.seed = static_cast<std::uint64_t>(*seed_value);

  if (const tinyxml2::XMLElement* commands = xml::Child(file, root, "commands", false)) {
    xml::CheckAttributes(file, *commands, {});
    xml::CheckChildren(file, *commands, {"at"});
    for (const tinyxml2::XMLElement* at = commands->FirstChildElement("at"); at != nullptr;
         at = at->NextSiblingElement("at")) {
      xml::CheckAttributes(file, *at, {"t", "forward", "lateral", "yaw_rate", "mode"});
      TimedCommand c;
      c.line = at->GetLineNum();
      c.time = xml::RequiredDouble(file, *at, "t", 0.0, 3600.0);
      c.command.v_forward = xml::OptionalDouble(file, *at, "forward", 0.0, -5.0, 5.0);
      c.command.v_lateral = xml::OptionalDouble(file, *at, "lateral", 0.0, -5.0, 5.0);
      c.command.yaw_rate = xml::OptionalDouble(file, *at, "yaw_rate", 0.0, -5.0, 5.0);
      const std::string mode = xml::RequiredString(file, *at, "mode");
      if (mode == "stop") {
        // A stop: to standing from whatever the robot does, through the planner's own way of
        // stopping (the skating planner brakes on its claws while rolling). It is the stand
        // command with no motion, so a velocity beside it would be a contradiction.
        for (const char* v : {"forward", "lateral", "yaw_rate"}) {
          if (at->Attribute(v) != nullptr) {
            xml::Fail(file, *at,
                      std::string("attribute '") + v +
                          "': mode 'stop' comes to rest and takes no velocity; use mode "
                          "'stand' with yaw_rate to turn in place");
          }
        }
        c.command.mode = SkateMode::kStand;
      } else if (!ParseSkateMode(mode, &c.command.mode)) {
        xml::Fail(file, *at,
                  "attribute 'mode': expected stand, stop, skate_forward, skate_backward or "
                  "walk, got '" +
                      mode + "'");
      }
      if (!s.commands.empty() && c.time <= s.commands.back().time) {
        xml::Fail(file, *at, "attribute 't': times must increase");
      }
      s.commands.push_back(c);
    }
  }
  if (const tinyxml2::XMLElement* criteria = xml::Child(file, root, "criteria", false)) {
    xml::CheckAttributes(file, *criteria, {});
    xml::CheckChildren(file, *criteria, {"criterion"});
    for (const tinyxml2::XMLElement* c = criteria->FirstChildElement("criterion"); c != nullptr;
         c = c->NextSiblingElement("criterion")) {
      xml::CheckAttributes(file, *c, {"name", "value", "without_wheel_encoders"});
      Criterion criterion;
      criterion.name = xml::RequiredString(file, *c, "name");
      criterion.value = xml::RequiredDouble(file, *c, "value", -1e9, 1e9);
      if (c->Attribute("without_wheel_encoders") != nullptr) {
        criterion.value_without_wheel_encoders =
            xml::RequiredDouble(file, *c, "without_wheel_encoders", -1e9, 1e9);
      }
      criterion.line = c->GetLineNum();
      s.criteria.push_back(criterion);
    }
  }
  return s;
}

}  // namespace skate
