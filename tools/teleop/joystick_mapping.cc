#include "joystick_mapping.h"

#include <charconv>
#include <fstream>
#include <stdexcept>

namespace skate::teleop {

namespace {

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

int ParseIndex(const std::string& key, const std::string& value) {
  int v = 0;
  const char* end = value.data() + value.size();
  const auto [ptr, error] = std::from_chars(value.data(), end, v);
  if (value.empty() || error != std::errc{} || ptr != end || v < -1 || v > 255) {
    throw std::invalid_argument("'" + key + "': expected an axis/button number 0-255 or -1, got '" +
                                value + "'");
  }
  return v;
}

double ParseReal(const std::string& key, const std::string& value, double lo, double hi) {
  double v = 0.0;
  const char* end = value.data() + value.size();
  const auto [ptr, error] = std::from_chars(value.data(), end, v);
  if (value.empty() || error != std::errc{} || ptr != end || !(v >= lo && v <= hi)) {
    throw std::invalid_argument("'" + key + "': expected a number in " + std::to_string(lo) + ".." +
                                std::to_string(hi) + ", got '" + value + "'");
  }
  return v;
}

}  // namespace

void SetJoystickKey(const std::string& key, const std::string& value, JoystickMapping* m) {
  struct IndexKey {
    const char* name;
    int JoystickMapping::*member;
  };
  struct RealKey {
    const char* name;
    double JoystickMapping::*member;
    double lo, hi;
  };
  static const IndexKey kIndex[] = {
      {"axis_forward", &JoystickMapping::axis_forward},
      {"axis_lateral", &JoystickMapping::axis_lateral},
      {"axis_yaw", &JoystickMapping::axis_yaw},
      {"button_enable", &JoystickMapping::button_enable},
      {"button_stand", &JoystickMapping::button_stand},
      {"button_skate_forward", &JoystickMapping::button_skate_forward},
      {"button_skate_backward", &JoystickMapping::button_skate_backward},
      {"button_walk", &JoystickMapping::button_walk}};
  static const RealKey kReal[] = {{"scale_forward", &JoystickMapping::scale_forward, -5.0, 5.0},
                                  {"scale_lateral", &JoystickMapping::scale_lateral, -5.0, 5.0},
                                  {"scale_yaw", &JoystickMapping::scale_yaw, -5.0, 5.0},
                                  {"deadzone", &JoystickMapping::deadzone, 0.0, 0.9}};
  for (const IndexKey& k : kIndex) {
    if (key == k.name) {
      m->*k.member = ParseIndex(key, value);
      return;
    }
  }
  for (const RealKey& k : kReal) {
    if (key == k.name) {
      m->*k.member = ParseReal(key, value, k.lo, k.hi);
      return;
    }
  }
  std::string known;
  for (const IndexKey& k : kIndex) known += std::string(known.empty() ? "" : ", ") + k.name;
  for (const RealKey& k : kReal) known += std::string(", ") + k.name;
  throw std::invalid_argument("unknown key '" + key + "' (expected one of " + known + ")");
}

void LoadJoystickMapping(const std::string& file, JoystickMapping* mapping) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open the joystick mapping");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    line = Trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    try {
      if (eq == std::string::npos) throw std::invalid_argument("expected 'key = value'");
      SetJoystickKey(Trim(line.substr(0, eq)), Trim(line.substr(eq + 1)), mapping);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(file + ":" + std::to_string(number) + ": " + e.what());
    }
  }
}

void ApplyJoystickFlags(const std::vector<std::string>& settings, JoystickMapping* mapping) {
  for (const std::string& s : settings) {
    const auto eq = s.find('=');
    try {
      if (eq == std::string::npos) throw std::invalid_argument("expected key=value");
      SetJoystickKey(Trim(s.substr(0, eq)), Trim(s.substr(eq + 1)), mapping);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("--joystick-set " + s + ": " + e.what());
    }
  }
}

}  // namespace skate::teleop
