// skate teleop's inputs without a device: key decoding, the joystick mapping file and flags
// (errors name file:line / the flag), the command from js_event records, and the script
// timeline.

#include <linux/joystick.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "joystick_mapping.h"
#include "joystick_source.h"
#include "keyboard_source.h"
#include "script_source.h"

namespace skate::teleop {
namespace {

using ::testing::HasSubstr;

TEST(KeyDecoder, ArrowsWasdAndControls) {
  KeyDecoder d;
  auto feed = [&d](const std::string& bytes) {
    Key last = Key::kNone;
    for (unsigned char c : bytes) last = d.Feed(c);
    return last;
  };
  EXPECT_EQ(feed("\x1b[A"), Key::kForward);
  EXPECT_EQ(feed("\x1b[B"), Key::kBackward);
  EXPECT_EQ(feed("\x1b[C"), Key::kRight);
  EXPECT_EQ(feed("\x1b[D"), Key::kLeft);
  EXPECT_EQ(feed("w"), Key::kForward);
  EXPECT_EQ(feed("a"), Key::kLeft);
  EXPECT_EQ(feed(" "), Key::kStop);
  EXPECT_EQ(feed("2"), Key::kSkateForward);
  EXPECT_EQ(feed("q"), Key::kQuit);
  EXPECT_EQ(feed("\x1bx"), Key::kNone);  // an unknown escape is dropped
  EXPECT_EQ(feed("w"), Key::kForward);   // and the next key is read normally
}

TEST(ApplyKey, StepsBoundsAndStop) {
  KeyboardSteps s;
  s.speed_step = 0.1;
  s.max_speed = 0.25;
  OperatorCommand c;
  for (int i = 0; i < 5; ++i) ApplyKey(Key::kForward, s, &c);
  EXPECT_DOUBLE_EQ(c.v_forward, 0.25);
  ApplyKey(Key::kLeft, s, &c);
  EXPECT_GT(c.yaw_rate, 0.0);  // left is positive yaw
  EXPECT_TRUE(ApplyKey(Key::kStop, s, &c));
  EXPECT_EQ(c.v_forward, 0.0);
  EXPECT_EQ(c.yaw_rate, 0.0);
  ApplyKey(Key::kForward, s, &c);
  EXPECT_FALSE(ApplyKey(Key::kQuit, s, &c));
  EXPECT_EQ(c.v_forward, 0.0);  // quitting sends a stop
}

std::string WriteFile(const std::string& text) {
  char path[] = "/tmp/skate-joymap-XXXXXX";
  const int fd = mkstemp(path);
  close(fd);
  std::ofstream(path) << text;
  return path;
}

TEST(JoystickMapping, FileAndFlags) {
  const std::string file = WriteFile("# pad\naxis_forward = 4\n\nscale_yaw = 0.8  # ccw\n");
  JoystickMapping m;
  LoadJoystickMapping(file, &m);
  EXPECT_EQ(m.axis_forward, 4);
  EXPECT_DOUBLE_EQ(m.scale_yaw, 0.8);
  ApplyJoystickFlags({"axis_yaw=3", "button_enable = 5"}, &m);
  EXPECT_EQ(m.axis_yaw, 3);
  EXPECT_EQ(m.button_enable, 5);
  std::remove(file.c_str());
}

TEST(JoystickMapping, ErrorsNameTheLineOrTheFlag) {
  const std::string file = WriteFile("axis_forward = 1\naxis_yaw = 300\n");
  JoystickMapping m;
  try {
    LoadJoystickMapping(file, &m);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(file + ":2: 'axis_yaw': expected an axis/button number"));
  }
  std::ofstream(file) << "axis_forward 1\n";
  EXPECT_THROW(
      {
        try {
          LoadJoystickMapping(file, &m);
        } catch (const std::runtime_error& e) {
          EXPECT_THAT(e.what(), HasSubstr(file + ":1: expected 'key = value'"));
          throw;
        }
      },
      std::runtime_error);
  std::ofstream(file) << "axes_forward = 1\n";
  EXPECT_THROW(
      {
        try {
          LoadJoystickMapping(file, &m);
        } catch (const std::runtime_error& e) {
          EXPECT_THAT(e.what(), HasSubstr(":1: unknown key 'axes_forward' (expected one of"));
          throw;
        }
      },
      std::runtime_error);
  std::remove(file.c_str());
  EXPECT_THROW(LoadJoystickMapping("/nonexistent/pad.ini", &m), std::runtime_error);
  try {
    ApplyJoystickFlags({"deadzone=2"}, &m);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("--joystick-set deadzone=2: 'deadzone': expected a number"));
  }
}

js_event Event(std::uint8_t type, std::uint8_t number, std::int16_t value) {
  js_event e{};
  e.type = type;
  e.number = number;
  e.value = value;
  return e;
}

TEST(JoystickState, AxesButtonsDeadzoneEnable) {
  JoystickMapping m;  // forward axis 1 (-0.5 scale), yaw axis 0 (-0.5), deadzone 0.1
  m.button_enable = 5;
  JoystickState s(m);
  OperatorCommand c;
  s.Apply(Event(JS_EVENT_AXIS | JS_EVENT_INIT, 1, 0));
  s.Apply(Event(JS_EVENT_AXIS, 1, -32767));  // stick fully up
  s.Apply(Event(JS_EVENT_AXIS, 0, 1000));    // inside the dead zone
  s.Command(&c);
  EXPECT_EQ(c.v_forward, 0.0) << "not enabled";
  s.Apply(Event(JS_EVENT_BUTTON, 5, 1));
  s.Apply(Event(JS_EVENT_BUTTON, 1, 1));  // skate forward
  s.Command(&c);
  EXPECT_NEAR(c.v_forward, 0.5, 1e-9);
  EXPECT_EQ(c.yaw_rate, 0.0);
  EXPECT_EQ(c.mode, SkateMode::kSkateForward);
  s.Apply(Event(JS_EVENT_BUTTON, 1, 0));
  s.Apply(Event(JS_EVENT_BUTTON, 0, 1));  // stand
  s.Command(&c);
  EXPECT_EQ(c.mode, SkateMode::kStand);
  s.Apply(Event(JS_EVENT_BUTTON, 5, 0));  // enable released: stop
  s.Command(&c);
  EXPECT_EQ(c.v_forward, 0.0);
}

TEST(JoystickSource, MissingDeviceNamesIt) {
  try {
    JoystickSource source("/dev/input/js_none", JoystickMapping{});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("--joystick /dev/input/js_none: cannot open"));
  }
}

TEST(ScriptCommandAt, LastCommandAtOrBefore) {
  ScenarioConfig s;
  s.duration = 10;
  TimedCommand a, b;
  a.time = 1;
  a.command.v_forward = 0.3;
  a.command.mode = SkateMode::kSkateForward;
  b.time = 5;
  b.command.v_forward = 0;
  s.commands = {a, b};
  EXPECT_EQ(ScriptCommandAt(s, 0.5).mode, SkateMode::kStand);
  EXPECT_DOUBLE_EQ(ScriptCommandAt(s, 1.0).v_forward, 0.3);
  EXPECT_DOUBLE_EQ(ScriptCommandAt(s, 4.99).v_forward, 0.3);
  EXPECT_DOUBLE_EQ(ScriptCommandAt(s, 5.0).v_forward, 0.0);
}

}  // namespace
}  // namespace skate::teleop
