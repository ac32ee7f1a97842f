#include "skate/hal/udp_protocol.h"

#include <bit>
#include <cstring>

namespace skate::hal::udp {

static_assert(std::endian::native == std::endian::little,
              "the wire format is little-endian; add byte swaps for a big-endian host");

const char* ToString(DecodeError error) {
  switch (error) {
    case DecodeError::kOk:
      return "ok";
    case DecodeError::kShort:
      return "short datagram";
    case DecodeError::kOversized:
      return "oversized datagram";
    case DecodeError::kBadMagic:
      return "bad magic";
    case DecodeError::kBadVersion:
      return "unsupported protocol version";
    case DecodeError::kBadLength:
      return "length mismatch";
    case DecodeError::kBadCrc:
      return "bad CRC";
    case DecodeError::kBadType:
      return "unknown message type";
    case DecodeError::kBadPayload:
      return "bad payload";
  }
  return "?";
}

namespace {

constexpr std::size_t ModeBytes(int n) { return (static_cast<std::size_t>(n) + 7) / 8 * 8; }

std::array<std::uint32_t, 256> MakeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}
const std::array<std::uint32_t, 256> kCrcTable = MakeCrcTable();

template <class T>
void Put(std::uint8_t* p, std::size_t* offset, T value) {
  std::memcpy(p + *offset, &value, sizeof(T));
  *offset += sizeof(T);
}
template <class T>
T Get(const std::uint8_t* p, std::size_t* offset) {
  T value;
  std::memcpy(&value, p + *offset, sizeof(T));
  *offset += sizeof(T);
  return value;
}

void PutHeader(const Header& h, std::uint8_t* p) {
  std::size_t o = 0;
  Put(p, &o, h.magic);
  Put(p, &o, h.version);
  Put(p, &o, h.type);
  Put(p, &o, h.sequence);
  Put(p, &o, h.payload_length);
  Put(p, &o, h.step);
  Put(p, &o, h.num_joints);
  Put(p, &o, h.flags);
  Put(p, &o, h.session);
}

std::size_t Finish(const Header& h, Buffer* out) {
  PutHeader(h, out->data());
  const std::size_t body = kHeaderSize + h.payload_length;
  std::size_t o = body;
  Put(out->data(), &o, Crc32(out->data(), body));
  return o;
}

void PutVector(std::uint8_t* p, std::size_t* o, const Eigen::VectorXd& v, int n) {
  for (int j = 0; j < n; ++j) Put(p, o, v[j]);
}
void GetVector(const std::uint8_t* p, std::size_t* o, Eigen::VectorXd* v, int n) {
  for (int j = 0; j < n; ++j) (*v)[j] = Get<double>(p, o);
}

}  // namespace

// Modes, the five arrays, then the wheel-lock mask and 4 zero bytes (8-byte aligned).
std::size_t CommandPayloadSize(int n) {
  return ModeBytes(n) + 5 * 8 * static_cast<std::size_t>(n) + 8;
}
// time, q, qd, tau, IMU (quaternion, gyro, accelerometer), wheel-encoder mask and angles.
std::size_t StatePayloadSize(int n) {
  return 8 + 3 * 8 * static_cast<std::size_t>(n) + 10 * 8 + 4 + 8 * kMaxLegs;
}
std::size_t PacketSize(MessageType type, int n) {
  switch (type) {
    case MessageType::kStateRequest:
    case MessageType::kMotorsOff:
      return kHeaderSize + kCrcSize;
    case MessageType::kCommand:
      return kHeaderSize + CommandPayloadSize(n) + kCrcSize;
    case MessageType::kState:
      return kHeaderSize + StatePayloadSize(n) + kCrcSize;
  }
  return 0;
}

std::uint32_t Crc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) c = kCrcTable[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::size_t EncodeStateRequest(Header h, Buffer* out) {
  h.type = static_cast<std::uint16_t>(MessageType::kStateRequest);
  h.payload_length = 0;
  return Finish(h, out);
}

std::size_t EncodeMotorsOff(Header h, Buffer* out) {
  h.type = static_cast<std::uint16_t>(MessageType::kMotorsOff);
  h.payload_length = 0;
  return Finish(h, out);
}

std::size_t EncodeCommand(Header h, const JointCommand& c, Buffer* out) {
  const int n = static_cast<int>(c.mode.size());
  if (n > kMaxJoints || c.tau_ff.size() != n || c.q_d.size() != n || c.qd_d.size() != n ||
      c.kp.size() != n || c.kd.size() != n) {
    return 0;
  }
  h.type = static_cast<std::uint16_t>(MessageType::kCommand);
  h.num_joints = static_cast<std::uint16_t>(n);
  h.payload_length = static_cast<std::uint32_t>(CommandPayloadSize(n));
  std::uint8_t* p = out->data();
  std::size_t o = kHeaderSize;
  for (int j = 0; j < n; ++j) Put(p, &o, static_cast<std::uint8_t>(c.mode[j]));
  while (o < kHeaderSize + ModeBytes(n)) Put(p, &o, std::uint8_t{0});
  PutVector(p, &o, c.tau_ff, n);
  PutVector(p, &o, c.q_d, n);
  PutVector(p, &o, c.qd_d, n);
  PutVector(p, &o, c.kp, n);
  PutVector(p, &o, c.kd, n);
  Put(p, &o, c.wheel_lock);
  Put(p, &o, std::uint32_t{0});
  return Finish(h, out);
}

std::size_t EncodeState(Header h, const SensorFrame& s, Buffer* out) {
  const int n = static_cast<int>(s.q.size());
  if (n > kMaxJoints || s.qd.size() != n || s.tau.size() != n) return 0;
  h.type = static_cast<std::uint16_t>(MessageType::kState);
  h.num_joints = static_cast<std::uint16_t>(n);
  h.payload_length = static_cast<std::uint32_t>(StatePayloadSize(n));
  h.step = s.step;
  std::uint8_t* p = out->data();
  std::size_t o = kHeaderSize;
  Put(p, &o, s.time);
  PutVector(p, &o, s.q, n);
  PutVector(p, &o, s.qd, n);
  PutVector(p, &o, s.tau, n);
  const ImuSample& imu = s.imu;
  for (double v : {imu.q_IB.w(), imu.q_IB.x(), imu.q_IB.y(), imu.q_IB.z()}) Put(p, &o, v);
  for (int i = 0; i < 3; ++i) Put(p, &o, imu.w_IB_B[i]);
  for (int i = 0; i < 3; ++i) Put(p, &o, imu.a_IB_B[i]);
  Put(p, &o, s.wheel_encoders.present);
  for (double a : s.wheel_encoders.angle) Put(p, &o, a);
  return Finish(h, out);
}

DecodeError DecodeHeader(const std::uint8_t* data, std::size_t size, Header* h) {
  if (size < kHeaderSize + kCrcSize) return DecodeError::kShort;
  if (size > kMaxPacketSize) return DecodeError::kOversized;
  std::size_t o = 0;
  h->magic = Get<std::uint32_t>(data, &o);
  if (h->magic != kMagic) return DecodeError::kBadMagic;
  h->version = Get<std::uint16_t>(data, &o);
  if (h->version != kVersion) return DecodeError::kBadVersion;
  h->type = Get<std::uint16_t>(data, &o);
  h->sequence = Get<std::uint32_t>(data, &o);
  h->payload_length = Get<std::uint32_t>(data, &o);
  h->step = Get<std::int64_t>(data, &o);
  h->num_joints = Get<std::uint16_t>(data, &o);
  h->flags = Get<std::uint16_t>(data, &o);
  h->session = Get<std::uint32_t>(data, &o);
  if (static_cast<std::size_t>(h->payload_length) + kHeaderSize + kCrcSize != size) {
    return DecodeError::kBadLength;
  }
  std::size_t crc_offset = kHeaderSize + h->payload_length;
  if (Get<std::uint32_t>(data, &crc_offset) != Crc32(data, kHeaderSize + h->payload_length)) {
    return DecodeError::kBadCrc;
  }
  const auto type = static_cast<MessageType>(h->type);
  if (type != MessageType::kStateRequest && type != MessageType::kCommand &&
      type != MessageType::kState && type != MessageType::kMotorsOff) {
    return DecodeError::kBadType;
  }
  if (h->num_joints > kMaxJoints || PacketSize(type, h->num_joints) != size) {
    return DecodeError::kBadLength;
  }
  return DecodeError::kOk;
}

DecodeError DecodeCommand(const std::uint8_t* data, const Header& h, JointCommand* c) {
  const int n = h.num_joints;
  if (static_cast<MessageType>(h.type) != MessageType::kCommand) return DecodeError::kBadType;
  if (static_cast<int>(c->mode.size()) != n || c->tau_ff.size() != n)
    return DecodeError::kBadLength;
  std::size_t o = kHeaderSize;
  for (int j = 0; j < n; ++j) {
    const auto mode = Get<std::uint8_t>(data, &o);
    if (mode > static_cast<std::uint8_t>(JointMode::kDamping)) return DecodeError::kBadPayload;
    c->mode[j] = static_cast<JointMode>(mode);
  }
  o = kHeaderSize + ModeBytes(n);
  GetVector(data, &o, &c->tau_ff, n);
  GetVector(data, &o, &c->q_d, n);
  GetVector(data, &o, &c->qd_d, n);
  GetVector(data, &o, &c->kp, n);
  GetVector(data, &o, &c->kd, n);
  const auto wheel_lock = Get<std::uint32_t>(data, &o);
  if ((wheel_lock >> kMaxLegs) != 0 || Get<std::uint32_t>(data, &o) != 0) {
    return DecodeError::kBadPayload;  // no such leg, or a reserved byte set
  }
  c->wheel_lock = wheel_lock;
  c->step = h.step;
  return DecodeError::kOk;
}

DecodeError DecodeState(const std::uint8_t* data, const Header& h, SensorFrame* s) {
  const int n = h.num_joints;
  if (static_cast<MessageType>(h.type) != MessageType::kState) return DecodeError::kBadType;
  if (s->q.size() != n || s->qd.size() != n || s->tau.size() != n) return DecodeError::kBadLength;
  std::size_t o = kHeaderSize;
  s->step = h.step;
  s->time = Get<double>(data, &o);
  GetVector(data, &o, &s->q, n);
  GetVector(data, &o, &s->qd, n);
  GetVector(data, &o, &s->tau, n);
  const double w = Get<double>(data, &o), x = Get<double>(data, &o), y = Get<double>(data, &o),
               z = Get<double>(data, &o);
  s->imu.q_IB = Eigen::Quaterniond(w, x, y, z);
  for (int i = 0; i < 3; ++i) s->imu.w_IB_B[i] = Get<double>(data, &o);
  for (int i = 0; i < 3; ++i) s->imu.a_IB_B[i] = Get<double>(data, &o);
  const auto present = Get<std::uint32_t>(data, &o);
  if ((present >> kMaxLegs) != 0) return DecodeError::kBadPayload;  // no such leg
  s->wheel_encoders.present = present;
  for (double& a : s->wheel_encoders.angle) a = Get<double>(data, &o);
  return DecodeError::kOk;
}

bool ReplayGuard::Accept(std::uint32_t session, std::uint32_t sequence) {
  if (!have_ || session != session_) {
    have_ = true;
    session_ = session;
    last_ = sequence;
    return true;
  }
  // Newer in serial-number arithmetic: 0 < (sequence - last) < 2^31.
  const std::uint32_t delta = sequence - last_;
  if (delta == 0 || delta >= 0x80000000u) return false;
  last_ = sequence;
  return true;
}

bool CountHeaderResult(DecodeError error, DriverHealth* health) {
  switch (error) {
    case DecodeError::kOk:
      return true;
    case DecodeError::kShort:
      ++health->rx_short;
      return false;
    case DecodeError::kOversized:
      ++health->rx_oversized;
      return false;
    case DecodeError::kBadMagic:
      ++health->rx_bad_magic;
      return false;
    case DecodeError::kBadVersion:
      ++health->rx_bad_version;
      return false;
    case DecodeError::kBadCrc:
      ++health->rx_bad_crc;
      return false;
    default:
      ++health->rx_bad_length;
      return false;
  }
}

}  // namespace skate::hal::udp
