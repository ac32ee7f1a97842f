// libFuzzer target: the URDF load path of the SDK, skate::RobotModel::FromUrdf (tinyxml2 for
// the line of malformed XML, urdfdom, then the project's tree walk, leg chains and mass
// merging), with the legs of the default robot config, and forward kinematics of the model
// it builds. Every problem with the input must be a skate::ConfigError; anything else is a bug.
// FromUrdf takes a path: the input is written to a scratch file each run.

#include <console_bridge/console.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.h"
#include "skate/config/config_error.h"
#include "skate/config/robot_config.h"
#include "skate/model/robot_model.h"

namespace {

struct Fixture {
  std::string path;
  skate::RobotConfig config;
};

const Fixture& Get() {
  static const Fixture fixture = [] {
    // urdfdom reports through console_bridge on every rejected input: millions of lines.
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    Fixture f;
    f.path = skate::fuzz::ScratchConfigs() + "/robots/fuzz_input.urdf";
    f.config =
        skate::LoadRobotConfig(skate::fuzz::ScratchConfigs() + "/robots/anymal_b_wheels.xml");
    return f;
  }();
  return fixture;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Fixture& f = Get();
  skate::fuzz::WriteInput(f.path, data, size);
  try {
    const skate::RobotModel model = skate::RobotModel::FromUrdf(f.path, f.config.legs);
    // A model that loaded must be usable: kinematics at the nominal stance.
    skate::RobotData robot_data = model.MakeData();
    model.UpdateKinematics(Eigen::Isometry3d::Identity(), model.NominalJointPositions(),
                           &robot_data);
    const Eigen::Vector3d com = model.CenterOfMass(robot_data);
    // The loader promises a physically meaningful model: finite mass and COM.
    if (!std::isfinite(model.total_mass()) || model.total_mass() <= 0.0 || !com.allFinite()) {
      std::fprintf(stderr, "FromUrdf accepted a model with total mass %g, COM (%g %g %g)\n",
                   model.total_mass(), com.x(), com.y(), com.z());
      std::abort();
    }
  } catch (const skate::ConfigError&) {
    // Refused with the file and what is wrong: what it must do.
  }
  return 0;
}
