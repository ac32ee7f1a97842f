#pragma once
// The hardware driver plugin kind of skate-hal: what talks to the robot's actuators and
// sensors (a fieldbus master, a UDP low-level controller, an emulator). skate-hal owns the loop
// and the safety layer; a driver only moves data:
//
//   Configure (parse parameters, open sockets/devices, allocate; may throw ConfigError)
//   -> Activate -> { Read -> (safety) -> Write } per control period ... -> MotorsOff
//   -> Deactivate
//
// skate-hal calls MotorsOff and then Deactivate on every way out of its loop: the end of the
// run, a lost host, a driver fault, SIGINT/SIGTERM.
//
// Read and Write are real time: no heap allocation, no exceptions, no locks; their I/O is
// bounded (non-blocking, or blocking with the driver's configured timeout in lockstep). Faults
// come back as values (ReadStatus, UpdateStatus) and as counters (DriverHealth), never as
// exceptions. Drivers are loaded by the core PluginLoader: a driver library exports
// SKATE_PLUGIN_LIBRARY(..., SKATE_PLUGIN_CLASS(MyDriver, "my::Driver")).

#include <cstdint>

#include "skate/plugin/plugin.h"
#include "skate/plugin/update_status.h"
#include "skate/types.h"

namespace skate::hal {

// What a driver may use while it configures, beyond the common plugin context.
struct DriverContext {
  PluginContext plugin;  // params (the <driver> element), robot model, control period
  // Lockstep: every Write(command of step k) is followed by a Read that waits (bounded) for
  // the sensors of step k + 1, so the robot (an emulator) advances one step per command and
  // every timeout counts robot time. Off: real time, Read returns the newest frame.
  bool lockstep{true};
};

enum class ReadStatus : std::uint8_t {
  kOk = 0,   // a new frame was written to *sensors
  kNoData,   // real time: nothing new since the last Read (*sensors untouched)
  kTimeout,  // lockstep: the expected frame did not come in time (after the retries)
  kFault,    // the robot reported a fault or the link is unusable; see fault_reason()
};
const char* ToString(ReadStatus status);

// Counters a driver keeps about its link; the HAL reports them (status topic, summary).
struct DriverHealth {
  std::uint64_t rx_packets{0};    // accepted
  std::uint64_t rx_short{0};      // shorter than a header + CRC
  std::uint64_t rx_oversized{0};  // larger than the protocol's maximum
  std::uint64_t rx_bad_magic{0};  // not our protocol
  std::uint64_t rx_bad_version{0};
  std::uint64_t rx_bad_length{0};  // length field disagrees with the datagram, or bad payload
  std::uint64_t rx_bad_crc{0};
  std::uint64_t rx_replayed{0};    // sequence number not newer than the last accepted one
  std::uint64_t rx_unexpected{0};  // valid but not what was asked for (type, step, joints)
  std::uint64_t tx_packets{0};
  std::uint64_t tx_errors{0};
  std::uint64_t timeouts{0};  // receive waits that expired (each retry counts)
  std::uint64_t Rejected() const {
    return rx_short + rx_oversized + rx_bad_magic + rx_bad_version + rx_bad_length + rx_bad_crc +
           rx_replayed + rx_unexpected;
  }
};

class HardwareDriver : public Plugin {
 public:
  static constexpr const char* kInterfaceName = "skate::hal::HardwareDriver";
  // 2: MotorsOff. 3: JointCommand::wheel_lock (JointCommand laid out differently).
  static constexpr unsigned kInterfaceVersion = 3;
  ~HardwareDriver() override = default;

  // The plugin lifecycle's Configure, with the defaults of DriverContext (lockstep).
  void Configure(const PluginContext& context) final {
    DriverContext driver_context;
    driver_context.plugin = context;
    ConfigureDriver(driver_context);
  }
  // Parse parameters, open the link, allocate. Throws ConfigError (or std::runtime_error for
  // an OS failure, with the reason).
  virtual void ConfigureDriver(const DriverContext& context) = 0;

  // Sensors of the robot. `sensors` is sized for the model's joints (SizeFor) by the caller.
  virtual ReadStatus Read(SensorFrame* sensors) noexcept = 0;
  // Actuator commands. The HAL calls it once per period with the safety layer's output; a
  // driver never sees an unfiltered command.
  virtual UpdateStatus Write(const JointCommand& command) noexcept = 0;
  // Turns every drive off (no torque at all, not even damping): the robot's power stage, as a
  // driver can reach it. Bounded in time; true when the robot confirmed it. Called once at
  // shutdown, after the last Write.
  virtual bool MotorsOff() noexcept = 0;

  virtual const DriverHealth& health() const noexcept = 0;
  // Why the last Read/Write failed (a string literal), "" when healthy.
  virtual const char* fault_reason() const noexcept = 0;
};

}  // namespace skate::hal
