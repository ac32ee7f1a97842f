// Writes the generated seed corpora of the fuzz targets at build time (never committed):
//   fuzz_seeds udp DIR                 UDP protocol v1 datagrams as the HAL and the robot send
//                                      them: state request, commands and states for 12 and 24
//                                      joints, and a few with non-finite values
//   fuzz_seeds operator DIR SCENARIO…  the operator-command scripts of the shipped scenarios,
//                                      as operator_input_fuzz records (twist, mode, time)

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "skate/config/scenario_config.h"
#include "skate/hal/udp_protocol.h"

namespace {

using namespace skate::hal;

bool Write(const std::string& path, const void* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  const bool ok = f != nullptr && std::fwrite(data, 1, size, f) == size;
  if (f != nullptr && std::fclose(f) != 0) return false;
  if (!ok) std::fprintf(stderr, "fuzz_seeds: cannot write %s\n", path.c_str());
  return ok;
}

bool Udp(const std::string& dir) {
  bool ok = true;
  udp::Buffer b{};
  udp::Header h;
  h.sequence = 7;
  h.session = 0x5eed;
  h.step = 41;
  ok &= Write(dir + "/state_request", b.data(), udp::EncodeStateRequest(h, &b));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int n : {12, 24, 1}) {
    skate::JointCommand c;
    c.SizeFor(n);
    skate::SensorFrame s;
    s.SizeFor(n);
    s.step = 42;
    s.time = 0.105;
    for (int j = 0; j < n; ++j) {
      c.mode[j] = static_cast<skate::JointMode>(j % 4);
      c.tau_ff[j] = 0.5 * j;
      c.q_d[j] = -0.8 + 0.1 * j;
      c.qd_d[j] = 0.01 * j;
      c.kp[j] = 80.0;
      c.kd[j] = 2.0;
      s.q[j] = 0.4 - 0.05 * j;
      s.qd[j] = 0.2;
      s.tau[j] = -3.0 + j;
    }
    s.imu.w_IB_B = Eigen::Vector3d(0.01, -0.02, 0.0);
    s.imu.a_IB_B = Eigen::Vector3d(0.0, 0.0, 9.81);
    const std::string suffix = std::string("_").append(std::to_string(n));  // see config_error.cc
    ok &= Write(dir + "/command" + suffix, b.data(), udp::EncodeCommand(h, c, &b));
    h.flags = udp::kFlagWatchdogDamping;
    ok &= Write(dir + "/state" + suffix, b.data(), udp::EncodeState(h, s, &b));
    h.flags = 0;
    c.tau_ff[0] = nan;
    s.qd[n - 1] = std::numeric_limits<double>::infinity();
    ok &= Write(dir + "/command_nan" + suffix, b.data(), udp::EncodeCommand(h, c, &b));
    ok &= Write(dir + "/state_inf" + suffix, b.data(), udp::EncodeState(h, s, &b));
  }
  return ok;
}

// The record layout of operator_input_fuzz.cc.
void Append(std::vector<std::uint8_t>* out, const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}

bool Operator(const std::string& dir, int argc, char** argv) {
  bool ok = true;
  for (int i = 0; i < argc; ++i) {
    const skate::ScenarioConfig s = skate::LoadScenario(argv[i]);
    std::vector<std::uint8_t> records;
    double time = 0.0;
    for (const skate::TimedCommand& c : s.commands) {
      const double dt = c.time - time;
      time = c.time;
      records.push_back(2);
      Append(&records, &dt, sizeof dt);
      const double twist[6] = {c.command.v_forward, c.command.v_lateral, 0, 0, 0,
                               c.command.yaw_rate};
      records.push_back(0);
      Append(&records, twist, sizeof twist);
      const std::uint8_t mode = static_cast<std::uint8_t>(c.command.mode);
      const std::uint32_t seq = static_cast<std::uint32_t>(records.size());
      records.push_back(1);
      Append(&records, &mode, sizeof mode);
      Append(&records, &seq, sizeof seq);
      records.push_back(3);
    }
    ok &= Write(dir + "/" + s.name, records.data(), records.size());
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && std::strcmp(argv[1], "udp") == 0) return Udp(argv[2]) ? 0 : 1;
  if (argc >= 4 && std::strcmp(argv[1], "operator") == 0) {
    return Operator(argv[2], argc - 3, argv + 3) ? 0 : 1;
  }
  std::fprintf(stderr, "usage: fuzz_seeds udp DIR | fuzz_seeds operator DIR SCENARIO...\n");
  return 2;
}
