// skate::hal::UdpDriver — the low-level UDP driver: speaks the Skate UDP protocol v1
// (skate/hal/udp_protocol.h, docs/hal.md) to a robot's low-level controller or to
// skate-robot-emulator on the loopback interface.
//
// Parameters (<driver class="skate::hal::UdpDriver"> <param …/>):
//   address             robot address, loopback only (default 127.0.0.1)
//   port                robot UDP port (required)
//   local_port          our port (default 0: ephemeral)
//   receive_timeout_ms  lockstep: one wait for the robot's reply (default 20)
//   retries             lockstep: resends before Read gives up (default 50, so ~1 s)

#include <unistd.h>

#include <cstdio>
#include <memory>

#include "skate/config/parameter_reader.h"
#include "skate/hal/hardware_driver.h"
#include "skate/hal/udp_protocol.h"
#include "skate/hal/udp_socket.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/plugin_abi.h"

namespace skate::hal {

class UdpDriver final : public HardwareDriver {
 public:
  void ConfigureDriver(const DriverContext& context) override {
    const ParameterReader empty;
    const ParameterReader& p = context.plugin.params ? *context.plugin.params : empty;
    const std::string address = p.GetString("address", "127.0.0.1");
    in_addr a{};
    if (!udp::ParseLoopback(address, &a)) {
      throw ConfigError(p.file(), p.line(), p.owner(),
                        "parameter 'address': expected a loopback IPv4 address (127.x.x.x), got '" +
                            address + "'");
    }
    if (!p.Has("port")) {
      throw ConfigError(p.file(), p.line(), p.owner(), "parameter 'port' is required");
    }
    const int port = p.GetInt("port", 0, 1, 65535);
    const int local_port = p.GetInt("local_port", 0, 0, 65535);
    timeout_ = std::chrono::milliseconds(p.GetInt("receive_timeout_ms", 20, 1, 10000));
    retries_ = p.GetInt("retries", 50, 0, 100000);
    lockstep_ = context.lockstep;
    num_joints_ = context.plugin.model ? context.plugin.model->num_joints() : 0;
    if (num_joints_ <= 0 || num_joints_ > udp::kMaxJoints) {
      throw ConfigError(p.file(), p.line(), p.owner(),
                        "the robot has " + std::to_string(num_joints_) +
                            " joints; the UDP protocol carries 1 to 24");
    }
    socket_ = std::make_unique<udp::Socket>(address, local_port);
    remote_ = udp::LoopbackAddress(a, port);
    session_ = static_cast<std::uint32_t>(getpid()) * 2654435761u ^
               static_cast<std::uint32_t>(socket_->port());
    last_command_.SizeFor(num_joints_);
    scratch_.SizeFor(num_joints_);
  }

  void Activate() override {
    expected_step_ = -1;
    have_command_ = false;
    have_state_ = false;
    guard_.Reset();
  }

  ReadStatus Read(SensorFrame* sensors) noexcept override {
    fault_reason_ = "";
    if (!lockstep_) return ReadNewest(sensors);
    if (!have_command_) SendRequest();
    const int max_packets = (retries_ + 1) * 16;
    int attempts = 0;
    for (int packets = 0; packets < max_packets;) {
      const long n = socket_->Receive(rx_.data(), rx_.size(), timeout_, nullptr);
      if (n == udp::Socket::kNothing) {
        ++health_.timeouts;
        if (++attempts > retries_) break;
        if (have_command_) {
          SendCommand(last_command_);
        } else {
          SendRequest();
        }
        continue;
      }
      if (n == udp::Socket::kError) {
        fault_reason_ = "UDP receive failed";
        return ReadStatus::kFault;
      }
      ++packets;
      udp::Header h;
      if (!Accept(n, &h)) continue;
      if (expected_step_ >= 0 && h.step != expected_step_) {
        ++health_.rx_unexpected;  // e.g. the answer to a resend we no longer need
        continue;
      }
      if (!DecodeInto(h, sensors)) continue;
      if (h.flags & udp::kFlagRobotFault) {
        fault_reason_ = "the robot reported a fault";
        return ReadStatus::kFault;
      }
      return ReadStatus::kOk;
    }
    fault_reason_ = "no reply from the robot (lockstep timeout)";
    return ReadStatus::kTimeout;
  }

  UpdateStatus Write(const JointCommand& command) noexcept override {
    if (static_cast<int>(command.mode.size()) != num_joints_) {
      return UpdateStatus::Fault("command size differs from the robot's joints");
    }
    for (int j = 0; j < num_joints_; ++j) last_command_.mode[j] = command.mode[j];
    last_command_.tau_ff = command.tau_ff;
    last_command_.q_d = command.q_d;
    last_command_.qd_d = command.qd_d;
    last_command_.kp = command.kp;
    last_command_.kd = command.kd;
    last_command_.wheel_lock = command.wheel_lock;
    last_command_.step = command.step;
    have_command_ = true;
    expected_step_ = command.step + 1;
    if (!SendCommand(last_command_)) return UpdateStatus::Fault("UDP send failed");
    return UpdateStatus::Ok();
  }

  bool MotorsOff() noexcept override {
    // Up to `retries` sends, each waiting receive_timeout_ms for the robot's confirmation.
    for (int attempt = 0; attempt <= retries_; ++attempt) {
      if (!Send(udp::EncodeMotorsOff(NextHeader(expected_step_), &tx_))) return false;
      const auto deadline = std::chrono::steady_clock::now() + timeout_;
      while (std::chrono::steady_clock::now() < deadline) {
        const long n = socket_->Receive(rx_.data(), rx_.size(), timeout_, nullptr);
        if (n == udp::Socket::kNothing || n == udp::Socket::kError) break;
        udp::Header h;
        if (Accept(n, &h) && (h.flags & udp::kFlagMotorsOff)) return true;
      }
      ++health_.timeouts;
    }
    fault_reason_ = "the robot did not confirm motors off";
    return false;
  }

  const DriverHealth& health() const noexcept override { return health_; }
  const char* fault_reason() const noexcept override { return fault_reason_; }

 private:
  ReadStatus ReadNewest(SensorFrame* sensors) {
    if (!have_state_) SendRequest();
    bool got = false;
    for (int i = 0; i < 64; ++i) {
      const long n = socket_->Receive(rx_.data(), rx_.size(), std::chrono::nanoseconds(0), nullptr);
      if (n == udp::Socket::kNothing) break;
      if (n == udp::Socket::kError) {
        fault_reason_ = "UDP receive failed";
        return ReadStatus::kFault;
      }
      udp::Header h;
      if (!Accept(n, &h) || !DecodeInto(h, sensors)) continue;
      got = true;
      have_state_ = true;
      if (h.flags & udp::kFlagRobotFault) {
        fault_reason_ = "the robot reported a fault";
        return ReadStatus::kFault;
      }
    }
    return got ? ReadStatus::kOk : ReadStatus::kNoData;
  }

  // Framing, CRC, type, joints and replay; counts every rejection by kind.
  bool Accept(long n, udp::Header* h) {
    const udp::DecodeError e = udp::DecodeHeader(rx_.data(), static_cast<std::size_t>(n), h);
    if (!udp::CountHeaderResult(e, &health_)) return false;
    if (static_cast<udp::MessageType>(h->type) != udp::MessageType::kState ||
        h->num_joints != num_joints_ || h->session != session_) {
      ++health_.rx_unexpected;
      return false;
    }
    if (!guard_.Accept(h->session, h->sequence)) {
      ++health_.rx_replayed;
      return false;
    }
    return true;
  }

  bool DecodeInto(const udp::Header& h, SensorFrame* sensors) {
    if (sensors->q.size() != num_joints_) sensors->SizeFor(num_joints_);  // once, at start
    if (udp::DecodeState(rx_.data(), h, sensors) != udp::DecodeError::kOk) {
      ++health_.rx_bad_length;
      return false;
    }
    ++health_.rx_packets;
    return true;
  }

  udp::Header NextHeader(std::int64_t step) {
    udp::Header h;
    h.sequence = ++tx_sequence_;
    h.session = session_;
    h.step = step;
    h.num_joints = static_cast<std::uint16_t>(num_joints_);
    return h;
  }

  bool Send(std::size_t size) {
    if (size == 0 || !socket_->SendTo(tx_.data(), size, remote_)) {
      ++health_.tx_errors;
      return false;
    }
    ++health_.tx_packets;
    return true;
  }
  bool SendRequest() { return Send(udp::EncodeStateRequest(NextHeader(expected_step_), &tx_)); }
  bool SendCommand(const JointCommand& c) {
    return Send(udp::EncodeCommand(NextHeader(c.step), c, &tx_));
  }

  std::unique_ptr<udp::Socket> socket_;
  sockaddr_in remote_{};
  std::chrono::nanoseconds timeout_{std::chrono::milliseconds(20)};
  int retries_{50};
  bool lockstep_{true};
  int num_joints_{0};
  std::uint32_t session_{0};
  std::uint32_t tx_sequence_{0};
  udp::ReplayGuard guard_;
  std::int64_t expected_step_{-1};
  bool have_command_{false};
  bool have_state_{false};
  JointCommand last_command_;
  SensorFrame scratch_;
  udp::Buffer tx_{};
  std::array<std::uint8_t, udp::kMaxPacketSize + 1> rx_{};
  DriverHealth health_;
  const char* fault_reason_{""};
};

}  // namespace skate::hal

SKATE_PLUGIN_LIBRARY("skate_hal_udp",
                     SKATE_PLUGIN_CLASS(skate::hal::UdpDriver, "skate::hal::UdpDriver"))
