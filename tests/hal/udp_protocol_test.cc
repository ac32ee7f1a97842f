// The Skate UDP protocol v1: framing, CRC, bit-exact round trips, every rejection by kind.
#include "skate/hal/udp_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "../support/allocation_counter.h"

namespace skate::hal::udp {
namespace {

constexpr int kJoints = 12;

SensorFrame RandomSensors(std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-100, 100);
  SensorFrame s;
  s.SizeFor(kJoints);
  s.step = 123456789012LL;
  s.time = u(*rng);
  for (int j = 0; j < kJoints; ++j) {
    s.q[j] = u(*rng);
    s.qd[j] = u(*rng);
    s.tau[j] = u(*rng);
  }
  s.imu.q_IB = Eigen::Quaterniond(u(*rng), u(*rng), u(*rng), u(*rng));
  s.imu.w_IB_B = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  s.imu.a_IB_B = Eigen::Vector3d(u(*rng), -0.0, std::numeric_limits<double>::denorm_min());
  return s;
}

JointCommand RandomCommand(std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-100, 100);
  JointCommand c;
  c.SizeFor(kJoints);
  c.step = 42;
  for (int j = 0; j < kJoints; ++j) {
    c.mode[j] = static_cast<JointMode>(j % 4);
    c.tau_ff[j] = u(*rng);
    c.q_d[j] = u(*rng);
    c.qd_d[j] = u(*rng);
    c.kp[j] = u(*rng);
    c.kd[j] = u(*rng);
  }
  c.wheel_lock = static_cast<std::uint32_t>((*rng)() & ((1u << kMaxLegs) - 1u));
  return c;
}

bool BitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

TEST(UdpProtocol, Crc32IsTheStandardOne) {
  const char* check = "123456789";
  EXPECT_EQ(Crc32(reinterpret_cast<const std::uint8_t*>(check), 9), 0xCBF43926u);
}

TEST(UdpProtocol, HeaderIsLittleEndianWithTheMagicFirst) {
  Buffer b{};
  Header h;
  h.sequence = 0x01020304u;
  ASSERT_EQ(EncodeStateRequest(h, &b), kHeaderSize + kCrcSize);
  EXPECT_EQ(std::memcmp(b.data(), "SKHL", 4), 0);
  EXPECT_EQ(b[4], 3);  // version 3 (wheel locks in the command)
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[6], 1);  // type kStateRequest
  EXPECT_EQ(b[8], 0x04);
  EXPECT_EQ(b[11], 0x01);
}

TEST(UdpProtocol, StateAndCommandRoundTripBitExact) {
  std::mt19937_64 rng(7);
  Buffer b{};
  for (int trial = 0; trial < 100; ++trial) {
    const SensorFrame s = RandomSensors(&rng);
    Header h;
    h.sequence = trial;
    h.session = 99;
    const std::size_t size = EncodeState(h, s, &b);
    ASSERT_EQ(size, PacketSize(MessageType::kState, kJoints));
    Header got;
    ASSERT_EQ(DecodeHeader(b.data(), size, &got), DecodeError::kOk);
    EXPECT_EQ(got.session, 99u);
    EXPECT_EQ(got.step, s.step);
    SensorFrame out;
    out.SizeFor(kJoints);
    ASSERT_EQ(DecodeState(b.data(), got, &out), DecodeError::kOk);
    EXPECT_TRUE(BitEqual(out.time, s.time));
    for (int j = 0; j < kJoints; ++j) {
      EXPECT_TRUE(BitEqual(out.q[j], s.q[j]) && BitEqual(out.qd[j], s.qd[j]) &&
                  BitEqual(out.tau[j], s.tau[j]));
    }
    EXPECT_TRUE(BitEqual(out.imu.q_IB.w(), s.imu.q_IB.w()));
    EXPECT_TRUE(BitEqual(out.imu.q_IB.z(), s.imu.q_IB.z()));
    EXPECT_TRUE(BitEqual(out.imu.a_IB_B.y(), -0.0));
    EXPECT_TRUE(BitEqual(out.imu.a_IB_B.z(), s.imu.a_IB_B.z()));

    const JointCommand c = RandomCommand(&rng);
    const std::size_t cs = EncodeCommand(h, c, &b);
    ASSERT_EQ(cs, PacketSize(MessageType::kCommand, kJoints));
    ASSERT_EQ(DecodeHeader(b.data(), cs, &got), DecodeError::kOk);
    JointCommand co;
    co.SizeFor(kJoints);
    ASSERT_EQ(DecodeCommand(b.data(), got, &co), DecodeError::kOk);
    for (int j = 0; j < kJoints; ++j) {
      EXPECT_EQ(co.mode[j], c.mode[j]);
      EXPECT_TRUE(BitEqual(co.tau_ff[j], c.tau_ff[j]) && BitEqual(co.q_d[j], c.q_d[j]) &&
                  BitEqual(co.qd_d[j], c.qd_d[j]) && BitEqual(co.kp[j], c.kp[j]) &&
                  BitEqual(co.kd[j], c.kd[j]));
    }
    EXPECT_EQ(co.wheel_lock, c.wheel_lock);
  }
}

TEST(UdpProtocol, ACommandLockingALegNoRobotHasIsABadPayload) {
  // The wheel-lock mask has a bit per leg up to kMaxLegs, then 4 reserved zero bytes.
  std::mt19937_64 rng(3);
  Buffer b{};
  JointCommand c = RandomCommand(&rng);
  c.wheel_lock = 0x5u;
  const std::size_t lock_offset = kHeaderSize + CommandPayloadSize(kJoints) - 8;
  for (const auto& [offset, value] : std::vector<std::pair<std::size_t, std::uint8_t>>{
           {lock_offset + 1, 0x01},     // bit 8: leg 8, beyond kMaxLegs
           {lock_offset + 4, 0x01}}) {  // a reserved byte
    ASSERT_EQ(EncodeCommand(Header{}, c, &b), PacketSize(MessageType::kCommand, kJoints));
    Header h;
    ASSERT_EQ(DecodeHeader(b.data(), PacketSize(MessageType::kCommand, kJoints), &h),
              DecodeError::kOk);
    JointCommand out;
    out.SizeFor(kJoints);
    ASSERT_EQ(DecodeCommand(b.data(), h, &out), DecodeError::kOk);
    EXPECT_EQ(out.wheel_lock, 0x5u);
    b[offset] = value;
    // Re-seal the CRC so the payload check, not the CRC, refuses it.
    std::size_t crc_at = kHeaderSize + CommandPayloadSize(kJoints);
    const std::uint32_t crc = Crc32(b.data(), crc_at);
    std::memcpy(b.data() + crc_at, &crc, 4);
    ASSERT_EQ(DecodeHeader(b.data(), PacketSize(MessageType::kCommand, kJoints), &h),
              DecodeError::kOk);
    EXPECT_EQ(DecodeCommand(b.data(), h, &out), DecodeError::kBadPayload) << offset;
  }
}

TEST(UdpProtocol, RejectsShortOversizedAndForeignDatagrams) {
  std::mt19937_64 rng(1);
  Buffer b{};
  const std::size_t size = EncodeState(Header{}, RandomSensors(&rng), &b);
  Header h;
  for (std::size_t n = 0; n < kHeaderSize + kCrcSize; ++n) {
    EXPECT_EQ(DecodeHeader(b.data(), n, &h), DecodeError::kShort) << n;
  }
  std::array<std::uint8_t, 4096> big{};
  std::memcpy(big.data(), b.data(), size);
  EXPECT_EQ(DecodeHeader(big.data(), kMaxPacketSize + 1, &h), DecodeError::kOversized);
  EXPECT_EQ(DecodeHeader(big.data(), 4096, &h), DecodeError::kOversized);
  // Truncated or padded: the length field disagrees.
  EXPECT_EQ(DecodeHeader(b.data(), size - 1, &h), DecodeError::kBadLength);
  EXPECT_EQ(DecodeHeader(big.data(), size + 8, &h), DecodeError::kBadLength);
  Buffer bad = b;
  bad[0] ^= 0xFF;
  EXPECT_EQ(DecodeHeader(bad.data(), size, &h), DecodeError::kBadMagic);
  bad = b;
  bad[4] = 2;  // the version before wheel locks
  EXPECT_EQ(DecodeHeader(bad.data(), size, &h), DecodeError::kBadVersion);
  bad[4] = 4;
  EXPECT_EQ(DecodeHeader(bad.data(), size, &h), DecodeError::kBadVersion);
}

TEST(UdpProtocol, EveryCorruptedByteOrBitFailsTheCrc) {
  std::mt19937_64 rng(2);
  Buffer b{};
  const std::size_t size = EncodeCommand(Header{}, RandomCommand(&rng), &b);
  Header h;
  // Past the fields checked before the CRC (magic, version, length) every flip is a bad CRC.
  for (std::size_t i = 16; i < size; ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      Buffer bad = b;
      bad[i] ^= static_cast<std::uint8_t>(1u << bit);
      EXPECT_EQ(DecodeHeader(bad.data(), size, &h), DecodeError::kBadCrc) << i << ":" << bit;
    }
  }
  Buffer bad = b;
  bad[6] = 9;  // the type is covered by the CRC too
  EXPECT_EQ(DecodeHeader(bad.data(), size, &h), DecodeError::kBadCrc);
}

TEST(UdpProtocol, RejectsUnknownTypeWrongJointCountAndBadModeEvenWithAGoodCrc) {
  std::mt19937_64 rng(3);
  Buffer b{};
  Header h;
  h.type = 77;
  // Hand-build a header-only message of an unknown type with a valid CRC.
  std::size_t size = EncodeStateRequest(h, &b);
  b[6] = 77;
  const std::uint32_t crc = Crc32(b.data(), kHeaderSize);
  std::memcpy(b.data() + kHeaderSize, &crc, 4);
  Header got;
  EXPECT_EQ(DecodeHeader(b.data(), size, &got), DecodeError::kBadType);

  JointCommand c = RandomCommand(&rng);
  size = EncodeCommand(Header{}, c, &b);
  ASSERT_EQ(DecodeHeader(b.data(), size, &got), DecodeError::kOk);
  JointCommand wrong;
  wrong.SizeFor(kJoints - 1);
  EXPECT_EQ(DecodeCommand(b.data(), got, &wrong), DecodeError::kBadLength);
  b[kHeaderSize] = 200;  // mode byte of joint 0
  const std::uint32_t crc2 = Crc32(b.data(), size - 4);
  std::memcpy(b.data() + size - 4, &crc2, 4);
  ASSERT_EQ(DecodeHeader(b.data(), size, &got), DecodeError::kOk);
  JointCommand out;
  out.SizeFor(kJoints);
  EXPECT_EQ(DecodeCommand(b.data(), got, &out), DecodeError::kBadPayload);

  JointCommand too_many;
  too_many.SizeFor(kMaxJoints + 1);
  EXPECT_EQ(EncodeCommand(Header{}, too_many, &b), 0u);
}

TEST(UdpProtocol, ReplayGuardAcceptsOnlyNewerSequencesAndSurvivesWrap) {
  ReplayGuard g;
  EXPECT_TRUE(g.Accept(1, 10));
  EXPECT_FALSE(g.Accept(1, 10));  // replayed
  EXPECT_FALSE(g.Accept(1, 9));   // older
  EXPECT_TRUE(g.Accept(1, 11));
  EXPECT_TRUE(g.Accept(1, 20));  // gaps are fine (lost datagrams)
  EXPECT_TRUE(g.Accept(2, 1));   // a new session restarts
  EXPECT_FALSE(g.Accept(2, 1));
  EXPECT_TRUE(g.Accept(3, 0xFFFFFFFEu));
  EXPECT_TRUE(g.Accept(3, 0xFFFFFFFFu));
  EXPECT_TRUE(g.Accept(3, 0u));  // wrap
  EXPECT_FALSE(g.Accept(3, 0xFFFFFFFFu));
}

TEST(UdpProtocol, EncodeAndDecodeAllocateNothing) {
  std::mt19937_64 rng(4);
  const SensorFrame s = RandomSensors(&rng);
  const JointCommand c = RandomCommand(&rng);
  SensorFrame so;
  so.SizeFor(kJoints);
  JointCommand co;
  co.SizeFor(kJoints);
  Buffer b{};
  test::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    Header h;
    std::size_t n = EncodeState(h, s, &b);
    DecodeHeader(b.data(), n, &h);
    DecodeState(b.data(), h, &so);
    n = EncodeCommand(h, c, &b);
    DecodeHeader(b.data(), n, &h);
    DecodeCommand(b.data(), h, &co);
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace skate::hal::udp
