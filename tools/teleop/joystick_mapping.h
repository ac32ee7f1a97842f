#pragma once
// How joystick axes and buttons map to the operator command. Set from a small ini file
// (`key = value` lines, `#` comments) and/or repeated `--joystick-set key=value` flags; a
// bad line or flag is an error naming file:line or the flag. Keys:
//
//   axis_forward, axis_lateral, axis_yaw       axis number 0-255, or -1 for none
//   scale_forward, scale_lateral               m/s at full deflection (negative: invert; a
//   scale_yaw                                  stick pushed up reads negative on most pads)
//   deadzone                                   0-0.9 of full deflection
//   button_enable                              held to move (like ROS teleop_twist_joy's
//                                              enable_button); -1: always enabled
//   button_stand, button_skate_forward,        mode buttons, -1 for none
//   button_skate_backward, button_walk

#include <string>
#include <vector>

namespace skate::teleop {

struct JoystickMapping {
  int axis_forward{1};
  int axis_lateral{-1};
  int axis_yaw{0};
  double scale_forward{-0.5};
  double scale_lateral{-0.3};
  double scale_yaw{-0.5};
  double deadzone{0.1};
  int button_enable{-1};
  int button_stand{0};
  int button_skate_forward{1};
  int button_skate_backward{2};
  int button_walk{3};
};

// Applies one `key = value` setting; throws std::invalid_argument("what is wrong") without a
// location (the caller adds file:line or the flag).
void SetJoystickKey(const std::string& key, const std::string& value, JoystickMapping* mapping);
// Reads an ini file into `*mapping` (keys not in the file keep their values). Throws
// std::runtime_error "FILE:LINE: ..." on a bad line, "FILE: cannot open" when missing.
void LoadJoystickMapping(const std::string& file, JoystickMapping* mapping);
// Applies `key=value` flags; throws std::runtime_error naming the flag.
void ApplyJoystickFlags(const std::vector<std::string>& settings, JoystickMapping* mapping);

}  // namespace skate::teleop
