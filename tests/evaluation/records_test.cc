// The records a run leaves: the log schema's headers, a writer's rows read back through the
// schema, the summaries written and read by their one function, and the errors that name what
// is missing or wrong.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "skate/evaluation/log_schema.h"
#include "skate/evaluation/log_table.h"
#include "skate/evaluation/provenance.h"
#include "skate/evaluation/run_logs.h"
#include "skate/evaluation/summaries.h"
#include "skate/runtime/host_log.h"

namespace skate::evaluation {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const std::string dir = std::string(SKATE_BINARY_DIR) + "/test_records/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const std::vector<std::string> kJoints = {"A_1", "A_2", "B_1", "B_2"};
const std::vector<std::string> kLegs = {"A", "B"};

TEST(LogSchema, NamesFollowTheMonogramConventions) {
  const auto names = logs::ColumnNames(logs::estimate::kLog, kJoints, kLegs);
  ASSERT_GE(names.size(), 5u);
  EXPECT_EQ(names[0], "step");
  EXPECT_EQ(names[2], "p_IB_I_x");
  EXPECT_EQ(names[5], "q_IB_w");
  EXPECT_EQ(names.back(), "B_contact");
  // Per-leg blocks repeat leg after leg; per-joint fields group all joints of one field.
  const auto plan = logs::ColumnNames(logs::plan::kLog, kJoints, kLegs);
  EXPECT_EQ(plan[12], "A_phase");
  EXPECT_EQ(plan[13], "A_p_BWi_C_x");
  EXPECT_EQ(plan[16], "B_phase");
  const auto commands = logs::ColumnNames(logs::commands::kLog, kJoints, kLegs);
  EXPECT_EQ(commands[2], "mode_A_1");
  EXPECT_EQ(commands[6], "tau_ff_A_1");
}

TEST(LogSchema, ANumberIsItsShortestTextAndReadsBackExactly) {
  auto text = [](double v) {
    std::string s;
    logs::AppendNumber(v, &s);
    return s;
  };
  EXPECT_EQ(text(0.400374), ",0.400374");  // %.17g printed 0.40037400000000001
  EXPECT_EQ(text(1.0), ",1");
  EXPECT_EQ(text(-7.25), ",-7.25");
  EXPECT_EQ(text(0.0025), ",0.0025");
  std::string integer;
  logs::AppendInteger(-12, &integer);
  EXPECT_EQ(integer, ",-12");
  // Every magnitude a log holds, and the extremes: strtod gives back the very same double.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::vector<double> values = {0.0,
                                -0.0,
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                -std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::epsilon(),
                                1.0 / 3.0};
  for (int i = 0; i < 20000; ++i) values.push_back(std::ldexp(mantissa(rng), exponent(rng)));
  for (double v : values) {
    const std::string s = text(v);
    ASSERT_EQ(s[0], ',');
    char* end = nullptr;
    const double back = std::strtod(s.c_str() + 1, &end);
    ASSERT_EQ(*end, '\0') << s;
    ASSERT_EQ(back, v) << s;
    ASSERT_EQ(std::signbit(back), std::signbit(v)) << s;
  }
}

TEST(LogSchema, TheHostLogWritesWhatTheSchemaReadsBack) {
  const std::string dir = TempDir("host_log");
  {
    runtime::HostLog log(dir, kJoints, kLegs);
    runtime::LogRecord r;
    r.num_joints = 4;
    r.num_legs = 2;
    for (int k = 0; k < 3; ++k) {
      r.step = k;
      r.time = 0.0025 * k;
      r.q[2] = 0.1 * k;
      r.p_est = {1.5 * k, 0.0, 0.5};
      r.phase[1] = 2;
      r.p_BWi_C[1] = {0.3, -0.2, -0.5};
      r.tau_ff[3] = -7.25;
      r.skate_mode = 1;
      r.wheel_encoders = 0b10;  // leg B only
      r.wheel_angle[1] = 3.25 * k;
      r.odometry_sequence = static_cast<std::uint64_t>(k);
      r.odometry_v = {0.4, -0.1, 0.0};
      r.odometry_cov[4] = 2.5e-3;  // (y, y)
      ASSERT_TRUE(log.Push(r));
    }
    log.Close();
  }
  namespace e = logs::estimate;
  namespace p = logs::plan;
  const LogTable est = LogTable::Load(dir + "/estimate.csv", e::kLog, kJoints, kLegs);
  ASSERT_EQ(est.rows(), 3u);
  EXPECT_EQ(est.Vector3(2, est.Column(e::kP_IB_I)), Eigen::Vector3d(3.0, 0.0, 0.5));
  const LogTable plan = LogTable::Load(dir + "/plan.csv", p::kLog, kJoints, kLegs);
  EXPECT_EQ(plan.At(1, plan.Column(p::kPhase, "B")), 2.0);
  EXPECT_EQ(plan.Vector3(1, plan.Column(p::kP_BWi_C, "B")), Eigen::Vector3d(0.3, -0.2, -0.5));
  EXPECT_EQ(plan.At(0, plan.Column(p::kMode)), 1.0);
  const LogTable sensors =
      LogTable::Load(dir + "/sensors.csv", logs::sensors::kLog, kJoints, kLegs);
  EXPECT_EQ(sensors.At(2, sensors.Column(logs::sensors::kQ, "B_1")), 0.1 * 2);  // exactly
  namespace sn = logs::sensors;
  EXPECT_EQ(sensors.At(2, sensors.Column(sn::kWheelEncoder, "A")), 0.0);
  EXPECT_EQ(sensors.At(2, sensors.Column(sn::kWheelEncoder, "B")), 1.0);
  EXPECT_EQ(sensors.At(2, sensors.Column(sn::kWheelAngle, "B")), 6.5);
  EXPECT_EQ(sensors.At(2, sensors.Column(sn::kOdometrySequence)), 2.0);
  EXPECT_EQ(sensors.Vector3(1, sensors.Column(sn::kOdometryV_IB_B)), Eigen::Vector3d(0.4, -0.1, 0));
  EXPECT_EQ(sensors.Vector3(1, sensors.Column(sn::kOdometryCovY)), Eigen::Vector3d(0, 2.5e-3, 0));
  const LogTable commands =
      LogTable::Load(dir + "/commands.csv", logs::commands::kLog, kJoints, kLegs);
  EXPECT_EQ(commands.At(0, commands.Column(logs::commands::kTauFf, "B_2")), -7.25);
}

TEST(LogTable, AHeaderThatIsNotTheSchemasNamesFileColumnAndExpectation) {
  const std::string dir = TempDir("bad_header");
  std::ofstream(dir + "/timing.csv") << "step,compute_time\n0,1\n";
  try {
    LogTable::Load(dir + "/timing.csv", logs::timing::kLog, kJoints, kLegs);
    FAIL() << "accepted a header that is not the schema's";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("timing.csv:1: column 2 is 'compute_time'"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("expects 'compute_s'"), std::string::npos) << e.what();
  }
}

TEST(Summaries, EachIsWrittenAndReadByOneFunction) {
  const std::string dir = TempDir("summaries");
  HostSummary host;
  host.ticks = 8000;
  host.fault = "lost the simulator/HAL";
  host.end = "peer_lost";
  host.deactivated = true;
  WriteSummary(dir + "/host_summary.json", host);
  const HostSummary h = ReadHostSummary(dir + "/host_summary.json");
  EXPECT_EQ(h.ticks, 8000);
  EXPECT_EQ(h.fault, host.fault);
  EXPECT_EQ(h.end, "peer_lost");
  EXPECT_TRUE(h.deactivated);
  RunSummary run;
  run.scenario = "x";
  run.metrics["cot"] = 0.1875;
  run.failed = {"max_roll_pitch (0.3 > 0.25)"};
  WriteSummary(dir + "/summary.json", run);
  const RunSummary r = ReadRunSummary(dir + "/summary.json");
  EXPECT_EQ(r.metrics.at("cot"), 0.1875);
  EXPECT_EQ(r.failed, run.failed);
  // A summary missing a key is an error naming the file and the key.
  std::ofstream(dir + "/sim_summary.json") << "{\"steps\": 3}\n";
  try {
    ReadSimSummary(dir + "/sim_summary.json");
    FAIL() << "read an incomplete summary";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sim_summary.json: key \"physics_steps\""),
              std::string::npos)
        << e.what();
  }
  // One that cannot be written is an error too.
  EXPECT_THROW(WriteSummary("/nonexistent/dir/host_summary.json", host), std::runtime_error);
}

TEST(RunLogs, EveryMissingFileOfAReportIsNamed) {
  const std::string dir = TempDir("empty_report");
  RunInfo info;
  info.joints = kJoints;
  info.legs = kLegs;
  try {
    RunLogs::Load(dir, info);
    FAIL() << "loaded an empty report";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    for (const char* f : {"ground_truth.csv", "estimate.csv", "plan.csv", "sensors.csv",
                          "sim_summary.json", "host_summary.json"}) {
      EXPECT_NE(what.find(f), std::string::npos) << f << " not named in: " << what;
    }
  }
}

TEST(Provenance, RecordsTheBuildTheInputsAndTheirHashes) {
  const std::string dir = TempDir("provenance");
  std::ofstream(dir + "/input.xml") << "abc";
  Provenance p = StartProvenance({"skate", "run", "x.xml"});
  AddInput("scenario", dir + "/input.xml", &p);
  AddInput("scenario", dir + "/input.xml", &p);  // once only
  p.seed = 4;
  WriteProvenance(dir + "/provenance.json", p);
  const Provenance q = ReadProvenance(dir + "/provenance.json");
  ASSERT_EQ(q.inputs.size(), 1u);
  // sha256("abc")
  EXPECT_EQ(q.inputs[0].sha256, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(q.seed, 4u);
  EXPECT_EQ(q.command_line.size(), 3u);
  EXPECT_FALSE(q.build.git_commit.empty());
  EXPECT_EQ(q.build.libraries.count("Bullet"), 1u);
  EXPECT_EQ(q.build.libraries.count("Fast DDS"), 1u);
  EXPECT_EQ(q.build.libraries.count("Eigen"), 1u);
}

}  // namespace
}  // namespace skate::evaluation
