#pragma once
// The Skate low-level UDP protocol, version 2 (docs/hal.md): skate-hal's UDP driver <-> a
// robot's low-level controller or skate-robot-emulator. One datagram = one message:
//
//   header (32 bytes) | payload (payload_length bytes) | CRC-32 (4 bytes)
//
// All fields little-endian; doubles are IEEE-754 binary64 (bit-exact round trip). The CRC is
// CRC-32/ISO-HDLC (zlib's crc32, reflected 0xEDB88320) over header and payload.
//
// Encode and Decode allocate nothing and never throw: Decode validates in a fixed order and
// says why it refused (DecodeError), so every rejection is counted by kind.

#include <array>
#include <cstddef>
#include <cstdint>

#include "skate/hal/hardware_driver.h"
#include "skate/types.h"

namespace skate::hal::udp {

inline constexpr std::uint32_t kMagic = 0x4c484b53u;  // bytes "SKHL" on the wire
// 2: the state carries the passive-wheel encoders (a mask and kMaxLegs angles).
// 3: the command carries the wheel locks (a mask and 4 zero bytes).
inline constexpr std::uint16_t kVersion = 3;
using skate::kMaxJoints;  // skate/capacities.h
using skate::kMaxLegs;
inline constexpr std::size_t kHeaderSize = 32;
inline constexpr std::size_t kCrcSize = 4;
// Larger datagrams are refused before they are parsed (fits one Ethernet frame).
inline constexpr std::size_t kMaxPacketSize = 1400;

enum class MessageType : std::uint16_t {
  kStateRequest = 1,  // HAL -> robot: send the current state (no step taken)
  kCommand = 2,       // HAL -> robot: command of `step`; lockstep: step, then send the state
  kState = 3,         // robot -> HAL: sensors of `step`
  kMotorsOff = 4,     // HAL -> robot: every drive off (no torque) until the next session;
                      // answered by a kState with kFlagMotorsOff, no step taken
};

struct Header {
  std::uint32_t magic{kMagic};
  std::uint16_t version{kVersion};
  std::uint16_t type{0};
  std::uint32_t sequence{0};  // per sender and session, strictly increasing
  std::uint32_t payload_length{0};
  std::int64_t step{0};  // control step k the message belongs to
  std::uint16_t num_joints{0};
  std::uint16_t flags{0};
  std::uint32_t session{0};  // chosen by the HAL at start; the robot echoes it
};

// Flags of a kState message (robot -> HAL).
inline constexpr std::uint16_t kFlagWatchdogDamping = 1u << 0;  // robot's own watchdog acted
inline constexpr std::uint16_t kFlagRobotFault = 1u << 1;
inline constexpr std::uint16_t kFlagMotorsOff = 1u << 2;  // the drives are off (kMotorsOff)

enum class DecodeError : std::uint8_t {
  kOk = 0,
  kShort,
  kOversized,
  kBadMagic,
  kBadVersion,
  kBadLength,  // length field disagrees with the datagram size or with the type/joint count
  kBadCrc,
  kBadType,
  kBadPayload,  // e.g. an unknown joint mode
};
const char* ToString(DecodeError error);

// Sizes of the payloads for n joints.
std::size_t CommandPayloadSize(int num_joints);
std::size_t StatePayloadSize(int num_joints);
std::size_t PacketSize(MessageType type, int num_joints);

std::uint32_t Crc32(const std::uint8_t* data, std::size_t size);

using Buffer = std::array<std::uint8_t, kMaxPacketSize>;

// Each returns the datagram size, or 0 when the value does not fit (too many joints, sizes
// inconsistent). `header.type`, `payload_length` and `num_joints` are set by the encoder.
std::size_t EncodeStateRequest(Header header, Buffer* out);
std::size_t EncodeMotorsOff(Header header, Buffer* out);
std::size_t EncodeCommand(Header header, const JointCommand& command, Buffer* out);
std::size_t EncodeState(Header header, const SensorFrame& sensors, Buffer* out);

// Checks framing, magic, version, length and CRC, then fills `*header`. Payload not read.
DecodeError DecodeHeader(const std::uint8_t* data, std::size_t size, Header* header);
// Counts a header rejection by kind in `health` (both ends of the link keep the same counters);
// true when `error` is kOk.
bool CountHeaderResult(DecodeError error, DriverHealth* health);
// The payload of a message whose header DecodeHeader accepted. `*out` must be sized for
// header.num_joints (SizeFor), else kBadLength.
DecodeError DecodeCommand(const std::uint8_t* data, const Header& header, JointCommand* out);
DecodeError DecodeState(const std::uint8_t* data, const Header& header, SensorFrame* out);

// Replay protection: accepts a (session, sequence) only when the sequence is newer than the
// last accepted one of that session (serial-number arithmetic, RFC 1982, so it survives wrap).
// A new session is accepted and restarts the count.
class ReplayGuard {
 public:
  bool Accept(std::uint32_t session, std::uint32_t sequence);
  void Reset() { have_ = false; }

 private:
  bool have_{false};
  std::uint32_t session_{0};
  std::uint32_t last_{0};
};

}  // namespace skate::hal::udp
