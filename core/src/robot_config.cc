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

// mount_xyz / mount_rpy of <legs> or <leg>: three finite numbers each, on top of `base`.
SkateMount ReadMount(const std::string& file, const tinyxml2::XMLElement& e, SkateMount base) {
  auto three = [&](const char* attribute, Eigen::Vector3d* out) {
    if (e.Attribute(attribute) == nullptr) return false;
    const Eigen::VectorXd v = ParseNumbers(file, e, attribute);
    if (v.size() != 3) {
      xml::Fail(
          file, e,
          std::string("attribute '") + attribute + "': expected 3 numbers (" +
              (std::string(attribute) == "mount_xyz" ? "x y z in m" : "roll pitch yaw in rad") +
              "), got " + std::to_string(v.size()));
    }
    *out = v;
    return true;
  };
  three("mount_xyz", &base.p_FM_F);
  if (base.p_FM_F.norm() > 1.0) {
    xml::Fail(file, e, "attribute 'mount_xyz': expected an offset within 1 m of the foot frame");
  }
  if (three("mount_rpy", &base.rpy_FM)) base.level = false;
  return base;
}

// <payload mass="M" xyz="X Y Z" size="S"/>: mass and position required, the edge optional.
PayloadSpec ReadPayload(const std::string& file, const tinyxml2::XMLElement& e) {
  xml::CheckAttributes(file, e, {"mass", "xyz", "size"});
  xml::CheckChildren(file, e, {});
  PayloadSpec p;
  p.line = e.GetLineNum();
  p.mass = xml::RequiredDouble(file, e, "mass", 0.0, 1000.0);
  if (!(p.mass > 0.0)) xml::Fail(file, e, "attribute 'mass': expected a mass > 0 kg");
  const Eigen::VectorXd xyz = ParseNumbers(file, e, "xyz");
  if (xyz.size() != 3) {
    xml::Fail(file, e,
              "attribute 'xyz': expected 3 numbers (the payload's centre in the base frame, m), "
              "got " +
                  std::to_string(xyz.size()));
  }
  p.p_BP_B = xyz;
  if (p.p_BP_B.norm() > 2.0) {
    xml::Fail(file, e, "attribute 'xyz': expected a centre within 2 m of the base frame");
  }
  p.size = xml::OptionalDouble(file, e, "size", 0.2, 0.0, 2.0);
  return p;
}

// One optional numeric attribute of a spec element: its name, where it goes, its range.
struct SpecField {
  const char* attribute;
  double* value;
  double min, max;
};
struct IntSpecField {
  const char* attribute;
  int* value;
  int min, max;
};

bool ReadBool(const std::string& file, const tinyxml2::XMLElement& e, const char* attribute,
              bool default_value) {
  const char* v = e.Attribute(attribute);
  if (v == nullptr) return default_value;
  const std::string text = v;
  if (text == "true") return true;
  if (text == "false") return false;
  xml::Fail(
      file, e,
      std::string("attribute '") + attribute + "': expected true or false, got \"" + text + "\"");
}

void ReadTeleop(const std::string& file, const tinyxml2::XMLElement& e, TeleopSpec* t) {
  xml::CheckAttributes(
      file, e,
      {"mode", "auto_start_speed", "auto_stop_speed", "auto_turn_yaw_rate", "auto_idle_time"});
  xml::CheckChildren(file, e, {});
  const std::string mode = xml::OptionalString(e, "mode", "auto");
  if (mode != "auto" && mode != "explicit") {
    xml::Fail(file, e, "attribute 'mode': expected \"auto\" or \"explicit\", got \"" + mode + "\"");
  }
  t->auto_mode = mode == "auto";
  t->auto_start_speed =
      xml::OptionalDouble(file, e, "auto_start_speed", t->auto_start_speed, 0.001, 2.0);
  t->auto_stop_speed =
      xml::OptionalDouble(file, e, "auto_stop_speed", t->auto_stop_speed, 0.0, 2.0);
  t->auto_turn_yaw_rate =
      xml::OptionalDouble(file, e, "auto_turn_yaw_rate", t->auto_turn_yaw_rate, 0.001, 5.0);
  t->auto_idle_time = xml::OptionalDouble(file, e, "auto_idle_time", t->auto_idle_time, 0.0, 60.0);
  if (t->auto_stop_speed >= t->auto_start_speed) {
    xml::Fail(file, e,
              "expected auto_stop_speed below auto_start_speed (the hysteresis that keeps the "
              "mode from chattering)");
  }
  t->line = e.GetLineNum();
}

void ReadRos2(const std::string& file, const tinyxml2::XMLElement& e, Ros2Spec* r) {
  xml::CheckAttributes(file, e,
                       {"publish", "odom_hz", "joint_states_hz", "tf_hz", "imu_hz", "odom_frame"});
  xml::CheckChildren(file, e, {});
  r->publish = ReadBool(file, e, "publish", r->publish);
  r->odom_hz = xml::OptionalDouble(file, e, "odom_hz", r->odom_hz, 1.0, 1000.0);
  r->joint_states_hz =
      xml::OptionalDouble(file, e, "joint_states_hz", r->joint_states_hz, 1.0, 1000.0);
  r->tf_hz = xml::OptionalDouble(file, e, "tf_hz", r->tf_hz, 1.0, 1000.0);
  r->imu_hz = xml::OptionalDouble(file, e, "imu_hz", r->imu_hz, 1.0, 1000.0);
  r->odom_frame = xml::OptionalString(e, "odom_frame", r->odom_frame);
  if (r->odom_frame.empty()) xml::Fail(file, e, "attribute 'odom_frame': expected a frame name");
  r->line = e.GetLineNum();
}

void ReadSpec(const std::string& file, const tinyxml2::XMLElement& e,
              std::initializer_list<SpecField> fields,
              std::initializer_list<IntSpecField> ints = {}) {
  std::vector<const char*> allowed;
  for (const SpecField& f : fields) allowed.push_back(f.attribute);
  for (const IntSpecField& f : ints) allowed.push_back(f.attribute);
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    bool known = false;
    for (const char* name : allowed) known = known || std::string(name) == a->Name();
    if (!known) {
      std::string list;
      for (const char* name : allowed) list += std::string(list.empty() ? "" : ", ") + name;
      xml::Fail(file, e,
                std::string("unknown attribute '") + a->Name() + "' (expected: " + list + ")");
    }
  }
  xml::CheckChildren(file, e, {});
  for (const SpecField& f : fields) {
    *f.value = xml::OptionalDouble(file, e, f.attribute, *f.value, f.min, f.max);
  }
  for (const IntSpecField& f : ints) {
    const char* text = e.Attribute(f.attribute);
    if (text == nullptr) continue;
    const auto v = internal::ParseInteger(text);
    if (!v || *v < f.min || *v > f.max) {
      xml::Fail(file, e,
                std::string("attribute '") + f.attribute + "': expected an integer in [" +
                    std::to_string(f.min) + ", " + std::to_string(f.max) + "], got '" + text + "'");
    }
    *f.value = static_cast<int>(*v);
  }
}

void ReadSensors(const std::string& file, const tinyxml2::XMLElement& e, SensorSpec* s) {
  xml::CheckAttributes(file, e, {});
  xml::CheckChildren(file, e, {"imu", "joint_encoders", "wheel_encoders"});
  if (const tinyxml2::XMLElement* imu = xml::Child(file, e, "imu", false)) {
    ImuSpec& i = s->imu;
    ReadSpec(file, *imu,
             {{"gyro_noise_density", &i.gyro_noise_density, 0.0, 1.0},
              {"gyro_bias_walk", &i.gyro_bias_walk, 0.0, 1.0},
              {"gyro_turn_on_bias", &i.gyro_turn_on_bias, 0.0, 1.0},
              {"accel_noise_density", &i.accel_noise_density, 0.0, 10.0},
              {"accel_bias_walk", &i.accel_bias_walk, 0.0, 10.0},
              {"accel_turn_on_bias", &i.accel_turn_on_bias, 0.0, 10.0},
              {"ahrs_tilt_time_constant", &i.ahrs_tilt_time_constant, 0.01, 1000.0},
              {"ahrs_yaw_drift", &i.ahrs_yaw_drift, 0.0, 1.0}},
             {{"latency_steps", &i.latency_steps, 0, 64}});
  }
  if (const tinyxml2::XMLElement* j = xml::Child(file, e, "joint_encoders", false)) {
    JointSensorSpec& js = s->joints;
    ReadSpec(file, *j,
             {{"position_resolution", &js.position_resolution, 0.0, 0.1},
              {"position_noise", &js.position_noise, 0.0, 0.1},
              {"velocity_resolution", &js.velocity_resolution, 0.0, 0.1},
              {"torque_noise", &js.torque_noise, 0.0, 100.0},
              {"torque_offset", &js.torque_offset, 0.0, 100.0}},
             {{"latency_steps", &js.latency_steps, 0, 64}});
  }
  if (const tinyxml2::XMLElement* w = xml::Child(file, e, "wheel_encoders", false)) {
    WheelEncoderSpec& ws = s->wheel_encoders;
    ws.present = true;
    ReadSpec(file, *w, {{"noise", &ws.noise, 0.0, 1.0}},
             {{"counts_per_revolution", &ws.counts_per_revolution, 4, 1 << 24}});
  }
}

void ReadActuators(const std::string& file, const tinyxml2::XMLElement& e, ActuatorSpec* a) {
  ReadSpec(file, e,
           {{"torque_time_constant", &a->torque_time_constant, 0.0, 1.0},
            {"coulomb_friction", &a->coulomb_friction, 0.0, 100.0},
            {"friction_velocity", &a->friction_velocity, 1e-6, 100.0}},
           {{"command_latency_steps", &a->command_latency_steps, 0, 64}});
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
  xml::CheckChildren(file, root,
                     {"urdf", "legs", "rates", "dds", "sensors", "actuators", "setup_check",
                      "teleop", "ros2", "payload", "skate", "estimator", "planner", "controller"});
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
  xml::CheckAttributes(file, *legs, {"mount_xyz", "mount_rpy"});
  xml::CheckChildren(file, *legs, {"leg"});
  const SkateMount every_leg = ReadMount(file, *legs, SkateMount{});
  std::set<std::string> leg_names;
  for (const tinyxml2::XMLElement* leg = legs->FirstChildElement("leg"); leg != nullptr;
       leg = leg->NextSiblingElement("leg")) {
    xml::CheckAttributes(
        file, *leg, {"name", "foot_frame", "nominal_joint_positions", "mount_xyz", "mount_rpy"});
    xml::CheckChildren(file, *leg, {});
    LegConfig l{xml::RequiredString(file, *leg, "name"),
                xml::RequiredString(file, *leg, "foot_frame"),
                ParseNumbers(file, *leg, "nominal_joint_positions"), leg->GetLineNum(),
                ReadMount(file, *leg, every_leg)};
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
    xml::CheckAttributes(file, *dds, {"domain", "profile", "insecure"});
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
    config.dds_insecure = ReadBool(file, *dds, "insecure", false);
  }
  if (const tinyxml2::XMLElement* teleop = xml::Child(file, root, "teleop", false)) {
    ReadTeleop(file, *teleop, &config.teleop);
  }
  if (const tinyxml2::XMLElement* ros2 = xml::Child(file, root, "ros2", false)) {
    ReadRos2(file, *ros2, &config.ros2);
  }

  if (const tinyxml2::XMLElement* sensors = xml::Child(file, root, "sensors", false)) {
    ReadSensors(file, *sensors, &config.sensors);
  }
  if (const tinyxml2::XMLElement* actuators = xml::Child(file, root, "actuators", false)) {
    ReadActuators(file, *actuators, &config.actuators);
  }

  if (const tinyxml2::XMLElement* check = xml::Child(file, root, "setup_check", false)) {
    SetupCheckSpec& c = config.setup_check;
    ReadSpec(file, *check,
             {{"claw_clearance", &c.claw_clearance, 0.0, 0.1},
              {"stance_tolerance", &c.stance_tolerance, 0.0, 0.1},
              {"collider_clearance", &c.collider_clearance, 0.0, 0.1},
              {"joint_limit_margin", &c.joint_limit_margin, 0.0, 0.5},
              {"min_reach_ratio", &c.min_reach_ratio, 0.0, 1.0},
              {"standing_effort_fraction", &c.standing_effort_fraction, 0.01, 1.0},
              {"push_effort_fraction", &c.push_effort_fraction, 0.01, 1.0}});
    c.line = check->GetLineNum();
  }

  // One rigid load (several are one: their total mass at their common centre).
  if (const tinyxml2::XMLElement* payload = xml::Child(file, root, "payload", false)) {
    config.payload = ReadPayload(file, *payload);
  }

  config.skate = ReadPlugin(file, root, "skate", "model");
  config.estimator = ReadPlugin(file, root, "estimator", "class");
  config.planner = ReadPlugin(file, root, "planner", "class");
  config.controller = ReadPlugin(file, root, "controller", "class");
  return config;
}

}  // namespace skate
