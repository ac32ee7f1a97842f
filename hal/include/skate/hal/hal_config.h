#pragma once
// The HAL configuration file (format 1), configs/hal/*.xml, schema configs/schema/hal.xsd:
//
//   <skate_hal name="anymal_b_wheels_emulator" format="1">
//     <robot config="../robots/anymal_b_wheels.xml"/>      relative to this file
//     <driver class="skate::hal::UdpDriver" library="…">    library optional
//       <param name="port" value="17400"/> …                the driver's own parameters
//     </driver>
//     <safety command_timeout_periods="3" damping="2" soft_start="0.5" kp_max="1000"
//             kd_max="100" position_margin="0" overspeed_factor="1.5" torque_scale="1"/>
//   </skate_hal>
//
// Joint position, velocity and torque limits come from the robot's URDF; <safety> only scales
// and shrinks them. Every problem is a ConfigError naming file:line and the element.

#include <string>

#include "skate/config/robot_config.h"
#include "skate/hal/safety_layer.h"

namespace skate::hal {

struct HalConfig {
  std::string file;  // absolute
  std::string name;
  std::string robot_config;  // absolute
  PluginConfig driver;       // element "driver", class_name, library, params
  SafetyOptions safety;      // soft start still in seconds below; periods set by Resolve
  double soft_start_seconds{0.5};
  double command_timeout_periods{3};
};

HalConfig LoadHalConfig(const std::string& path);

// The safety options in periods for a control rate.
SafetyOptions ResolveSafety(const HalConfig& config, double control_hz);

}  // namespace skate::hal
