// The UDP driver plugin, loaded through the core PluginLoader, against an in-process fake robot
// socket: lockstep exchange, malformed and replayed datagrams rejected and counted (never a
// crash), timeouts bounded, loopback-only configuration. Also the HAL config loader.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <thread>

#include "skate/config/robot_config.h"
#include "skate/hal/hal_config.h"
#include "skate/hal/hardware_driver.h"
#include "skate/hal/udp_protocol.h"
#include "skate/hal/udp_socket.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/plugin/skate_model.h"

namespace skate::hal {
namespace {

using namespace std::chrono_literals;

class UdpDriverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ =
        LoadRobotConfig(std::string(SKATE_SOURCE_DIR) + "/configs/robots/anymal_b_wheels.xml");
    model_ = std::make_unique<RobotModel>(RobotModel::FromUrdf(config_.urdf_file, config_.legs));
    robot_ = std::make_unique<udp::Socket>("127.0.0.1", 0);
  }

  PluginHandle<HardwareDriver> Make(const std::string& extra_params, bool lockstep = true,
                                    int receive_timeout_ms = 5) {
    params_ = ParameterReader::FromXmlString(
        "<driver>\n<param name=\"port\" value=\"" + std::to_string(robot_->port()) + "\"/>\n" +
            "<param name=\"receive_timeout_ms\" value=\"" + std::to_string(receive_timeout_ms) +
            "\"/>\n<param name=\"retries\" value=\"3\"/>\n" + extra_params + "</driver>",
        "driver.xml");
    auto driver = loader_.Create<HardwareDriver>("skate::hal::UdpDriver", "", "", "<driver>");
    DriverContext dc;
    dc.plugin.params = &params_;
    dc.plugin.model = model_.get();
    dc.lockstep = lockstep;
    driver->ConfigureDriver(dc);
    params_.CheckAllUsed();
    driver->Activate();
    return driver;
  }

  // Receives one datagram from the driver (bounded).
  bool FromDriver(udp::Header* h, sockaddr_in* from) {
    const long n = robot_->Receive(rx_.data(), rx_.size(), 1s, from);
    return n > 0 &&
           udp::DecodeHeader(rx_.data(), static_cast<std::size_t>(n), h) == udp::DecodeError::kOk;
  }

  std::size_t State(std::uint32_t session, std::uint32_t seq, std::int64_t step, double time,
                    udp::Buffer* b) {
    SensorFrame s;
    s.SizeFor(model_->num_joints());
    s.step = step;
    s.time = time;
    s.q.setConstant(0.25);
    s.qd.setZero();
    s.tau.setZero();
    udp::Header h;
    h.session = session;
    h.sequence = seq;
    return udp::EncodeState(h, s, b);
  }

  RobotConfig config_;
  std::unique_ptr<RobotModel> model_;
  std::unique_ptr<udp::Socket> robot_;
  PluginLoader loader_{{SKATE_PLUGIN_BUILD_DIR}};
  ParameterReader params_;
  std::array<std::uint8_t, 2048> rx_{};
};

TEST_F(UdpDriverTest, LoadsThroughThePluginLoaderWithItsOwnInterface) {
  bool found = false;
  for (const PluginLibraryDescription& lib : loader_.Discover()) {
    for (const PluginClassDescription& c : lib.classes) {
      if (c.class_name == "skate::hal::UdpDriver") {
        found = true;
        EXPECT_EQ(c.interface_name, HardwareDriver::kInterfaceName);
        EXPECT_EQ(c.interface_version, HardwareDriver::kInterfaceVersion);
      }
    }
  }
  EXPECT_TRUE(found);
  // Asked for as another interface, the loader refuses it.
  EXPECT_THROW(loader_.Create<SkateModel>("skate::hal::UdpDriver", "", "", "<skate>"), PluginError);
}

TEST_F(UdpDriverTest, RefusesANonLoopbackAddressAndAMissingPort) {
  EXPECT_THROW(Make("<param name=\"address\" value=\"192.168.1.10\"/>\n"), ConfigError);
  params_ = ParameterReader::FromXmlString("<driver/>", "d.xml");
  auto driver = loader_.Create<HardwareDriver>("skate::hal::UdpDriver", "", "", "<driver>");
  DriverContext dc;
  dc.plugin.params = &params_;
  dc.plugin.model = model_.get();
  EXPECT_THROW(driver->ConfigureDriver(dc), ConfigError);
}

TEST_F(UdpDriverTest, LockstepRejectsShortOversizedCorruptedAndReplayedPackets) {
  // A wait long enough that the driver never re-sends its request while the fake robot's thread
  // is still starting on a loaded machine (a re-sent request is not the command the robot then
  // expects: failed once with 5 ms under a parallel build).
  auto driver = Make("", /*lockstep=*/true, /*receive_timeout_ms=*/2000);
  SensorFrame sensors;
  sensors.SizeFor(model_->num_joints());
  // Read #1 sends a state request; the fake robot answers after a flood of bad datagrams.
  std::thread robot([&] {
    udp::Header h;
    sockaddr_in hal{};
    ASSERT_TRUE(FromDriver(&h, &hal));
    EXPECT_EQ(static_cast<udp::MessageType>(h.type), udp::MessageType::kStateRequest);
    const std::uint32_t session = h.session;
    udp::Buffer good{};
    const std::size_t good_size = State(session, 5, 0, 0.0, &good);
    std::uint8_t tiny[3] = {1, 2, 3};
    robot_->SendTo(tiny, sizeof(tiny), hal);  // short
    robot_->SendTo(good.data(), 0, hal);      // empty (short)
    std::array<std::uint8_t, 1500> big{};
    std::memcpy(big.data(), good.data(), good_size);
    robot_->SendTo(big.data(), big.size(), hal);  // oversized
    udp::Buffer bad = good;
    bad[40] ^= 0x10;
    robot_->SendTo(bad.data(), good_size, hal);  // bad CRC
    bad = good;
    bad[0] = 'X';
    robot_->SendTo(bad.data(), good_size, hal);  // bad magic
    udp::Buffer other{};
    const std::size_t other_size = State(session + 1, 6, 0, 0.0, &other);
    robot_->SendTo(other.data(), other_size, hal);  // another session
    robot_->SendTo(good.data(), good_size, hal);    // the good one
    robot_->SendTo(good.data(), good_size, hal);    // replayed
    // Command 0 -> state 1, after a replay of the old good one.
    ASSERT_TRUE(FromDriver(&h, &hal));
    EXPECT_EQ(static_cast<udp::MessageType>(h.type), udp::MessageType::kCommand);
    EXPECT_EQ(h.step, 0);
    robot_->SendTo(good.data(), good_size, hal);  // replayed again
    udp::Buffer stale{};
    const std::size_t stale_size = State(session, 7, 0, 0.0, &stale);
    robot_->SendTo(stale.data(), stale_size, hal);  // valid but the old step
    udp::Buffer next{};
    const std::size_t next_size = State(session, 8, 1, 0.0025, &next);
    robot_->SendTo(next.data(), next_size, hal);
  });
  ASSERT_EQ(driver->Read(&sensors), ReadStatus::kOk);
  EXPECT_EQ(sensors.step, 0);
  EXPECT_EQ(sensors.q[3], 0.25);
  JointCommand command;
  command.SizeFor(model_->num_joints());
  command.SetDamping(2.0);
  command.step = 0;
  ASSERT_TRUE(driver->Write(command).ok());
  // The replayed copies sit in the socket before the answer: Read must skip them.
  ASSERT_EQ(driver->Read(&sensors), ReadStatus::kOk);
  robot.join();
  EXPECT_EQ(sensors.step, 1);
  EXPECT_EQ(sensors.time, 0.0025);
  const DriverHealth& h = driver->health();
  std::printf(
      "driver rejected: short %llu oversized %llu crc %llu magic %llu replayed %llu "
      "unexpected %llu; accepted %llu\n",
      static_cast<unsigned long long>(h.rx_short), static_cast<unsigned long long>(h.rx_oversized),
      static_cast<unsigned long long>(h.rx_bad_crc),
      static_cast<unsigned long long>(h.rx_bad_magic),
      static_cast<unsigned long long>(h.rx_replayed),
      static_cast<unsigned long long>(h.rx_unexpected),
      static_cast<unsigned long long>(h.rx_packets));
  EXPECT_EQ(h.rx_short, 2u);
  EXPECT_EQ(h.rx_oversized, 1u);
  EXPECT_EQ(h.rx_bad_crc, 1u);
  EXPECT_EQ(h.rx_bad_magic, 1u);
  EXPECT_EQ(h.rx_replayed, 2u);
  EXPECT_EQ(h.rx_unexpected, 2u);  // other session + stale step
  EXPECT_EQ(h.rx_packets, 2u);
}

TEST_F(UdpDriverTest, LockstepTimeoutIsBoundedAndResends) {
  auto driver = Make("");
  SensorFrame sensors;
  sensors.SizeFor(model_->num_joints());
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(driver->Read(&sensors), ReadStatus::kTimeout);  // nobody answers
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(waited, 1.0);  // 4 waits of 5 ms
  EXPECT_EQ(driver->health().timeouts, 4u);
  EXPECT_EQ(driver->health().tx_packets, 4u);  // the request and 3 resends
}

TEST_F(UdpDriverTest, RealTimeReadKeepsTheNewestAndNeverBlocks) {
  auto driver = Make("", /*lockstep=*/false);
  SensorFrame sensors;
  sensors.SizeFor(model_->num_joints());
  EXPECT_EQ(driver->Read(&sensors), ReadStatus::kNoData);
  udp::Header h;
  sockaddr_in hal{};
  ASSERT_TRUE(FromDriver(&h, &hal));
  for (int k = 0; k < 5; ++k) {
    udp::Buffer b{};
    const std::size_t n = State(h.session, 10 + k, k, k * 0.0025, &b);
    robot_->SendTo(b.data(), n, hal);
  }
  std::this_thread::sleep_for(20ms);  // let the datagrams land (loopback)
  EXPECT_EQ(driver->Read(&sensors), ReadStatus::kOk);
  EXPECT_EQ(sensors.step, 4);
  EXPECT_EQ(driver->Read(&sensors), ReadStatus::kNoData);
}

TEST(HalConfig, LoadsTheShippedConfigAndNamesFileAndLineOnErrors) {
  const HalConfig c =
      LoadHalConfig(std::string(SKATE_SOURCE_DIR) + "/configs/hal/anymal_b_wheels_emulator.xml");
  EXPECT_EQ(c.driver.class_name, "skate::hal::UdpDriver");
  EXPECT_NE(c.robot_config.find("anymal_b_wheels.xml"), std::string::npos);
  const SafetyOptions s = ResolveSafety(c, 400.0);
  EXPECT_EQ(s.command_timeout_periods, 3);
  EXPECT_EQ(s.soft_start_periods, 20);

  const std::string path = std::string(SKATE_BINARY_DIR) + "/tests/hal_bad_config.xml";
  {
    std::ofstream f(path);
    f << "<?xml version=\"1.0\"?>\n<skate_hal name=\"x\" format=\"1\">\n"
         "  <robot config=\"" SKATE_SOURCE_DIR
         "/configs/robots/anymal_b_wheels.xml\"/>\n"
         "  <driver class=\"skate::hal::UdpDriver\"/>\n"
         "  <safety command_timeout=\"3\"/>\n</skate_hal>\n";
  }
  try {
    LoadHalConfig(path);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 5) << e.what();
    EXPECT_NE(std::string(e.what()).find("command_timeout"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skate::hal
