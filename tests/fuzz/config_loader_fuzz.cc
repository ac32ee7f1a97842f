// libFuzzer target: the strict XML config loaders (robot, scenario, world, HAL) on arbitrary
// bytes. Every problem with the input must be a skate::ConfigError (file:line and what was
// expected); any other exception, a crash or a sanitizer report is a bug.
//
// The loaders take paths, so the input is written into a scratch copy of configs/ beside the
// shipped files: a mutated robot config still finds anymal_b.urdf, a scenario its robot and
// world, a world its heights file, and the fuzzer gets past the references into the checks.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "skate/config/config_error.h"
#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/hal/hal_config.h"
#include "skate/sim/world_description.h"

namespace {

template <class Load>
void Expect(Load load, const std::string& path) {
  try {
    load(path);
  } catch (const skate::ConfigError&) {
    // The loader refused the input with file:line: what it must do.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using skate::fuzz::Contains;
  const std::string& dir = skate::fuzz::ScratchConfigs();
  // The root element picks the loader; input naming none goes to the robot loader (malformed
  // XML and wrong roots are its checks too).
  bool any = false;
  if (Contains(data, size, "skate_scenario")) {
    const std::string path = dir + "/scenarios/fuzz_input.xml";
    skate::fuzz::WriteInput(path, data, size);
    Expect(skate::LoadScenario, path);
    any = true;
  }
  if (Contains(data, size, "skate_world")) {
    const std::string path = dir + "/worlds/fuzz_input.xml";
    skate::fuzz::WriteInput(path, data, size);
    Expect(skate::sim::LoadWorld, path);
    any = true;
  }
  if (Contains(data, size, "skate_hal")) {
    const std::string path = dir + "/hal/fuzz_input.xml";
    skate::fuzz::WriteInput(path, data, size);
    Expect(skate::hal::LoadHalConfig, path);
    any = true;
  }
  if (!any || Contains(data, size, "skate_robot")) {
    const std::string path = dir + "/robots/fuzz_input.xml";
    skate::fuzz::WriteInput(path, data, size);
    Expect(skate::LoadRobotConfig, path);
  }
  return 0;
}
