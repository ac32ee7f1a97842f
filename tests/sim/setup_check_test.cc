// The skate mount (the frame a skate's primitives are posed in) and the physical set-up check
// (skate/setup_check.h) on the shipped robots and on deliberately broken set-ups: each finding
// names the leg, the quantity, the value and the bound. The skate geometry comes from the same
// skate plugins the host loads.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "sim_test_util.h"
#include "skate/config/config_error.h"
#include "skate/setup_check.h"

namespace skate {
namespace {

using sim::test::LoadTestRobot;
using sim::test::SourcePath;
using sim::test::WriteConfigVariant;
using sim::test::WriteVariant;

SetupReport Check(const std::string& config) {
  const sim::test::TestRobot t = LoadTestRobot(config);
  return CheckPhysicalSetup(t.robot.config, *t.robot.model, *t.robot.skate);
}

// How many findings name `quantity` (a substring), and that each names a leg and its line.
int Count(const SetupReport& r, const std::string& quantity) {
  int n = 0;
  for (const SetupFinding& f : r.findings) {
    if (f.quantity.find(quantity) == std::string::npos) continue;
    ++n;
    EXPECT_GT(f.line, 0) << f.ToString();
  }
  return n;
}

std::string All(const SetupReport& r) {
  std::string s;
  for (const SetupFinding& f : r.findings) s += f.ToString() + "\n";
  return s;
}

TEST(SetupCheck, EveryShippedRobotPassesWithItsMargins) {
  for (const char* name : {"anymal_b_wheels", "anymal_b_ice", "anymal_b_point_feet",
                           "anymal_b_static_walk", "anymal_b_trot", "anymal_c_wheels"}) {
    const SetupReport r = Check(SourcePath(std::string("configs/robots/") + name + ".xml"));
    EXPECT_TRUE(r.findings.empty()) << name << "\n" << All(r);
    std::printf(
        "%s: rolling height %.4f m, claws %.4f m, colliders %.4f m, joints %.3f rad, "
        "reach %.3f, standing %.0f %%, pushing %.0f %%\n",
        name, r.max_rolling_height, r.min_claw_clearance, r.min_collider_clearance,
        r.min_joint_limit_distance, r.min_reach_ratio, 100.0 * r.max_standing_effort_fraction,
        100.0 * r.max_push_effort_fraction);
    EXPECT_GT(r.max_push_effort_fraction, r.max_standing_effort_fraction) << name;
    EXPECT_LE(r.max_rolling_height, 1e-9) << name;  // a symmetric stance: all four on the ground
  }
}

TEST(SetupCheck, AClawBelowTheWheelIsFoundOnEveryLeg) {
  const SetupReport r = Check(
      WriteConfigVariant("check_low_claw", "anymal_b_wheels",
                         {{"<param name=\"radius\" value=\"0.04\"/>",
                           "<param name=\"radius\" value=\"0.04\"/><param name=\"claw_position\" "
                           "value=\"0.07 0 -0.045\"/>"}}));
  // claw_ends="mirrored": the toe claw on the hind legs only (the heel claw, 1 cm clear, on the
  // front ones passes).
  EXPECT_EQ(Count(r, "claw 'claw' clearance"), 2) << All(r);
  for (const SetupFinding& f : r.findings) {
    EXPECT_TRUE(f.leg == "LH" || f.leg == "RH") << f.ToString();
    EXPECT_NEAR(f.value, -0.015, 1e-5) << f.ToString();  // the 0.03 rad roll: -2e-6
    EXPECT_DOUBLE_EQ(f.bound, 0.005);
    EXPECT_NE(f.ToString().find("expected >= 0.005 m"), std::string::npos) << f.ToString();
  }
}

TEST(SetupCheck, AStraightLegIsFoundOutOfReach) {
  // LF straight (knee at 0, ANYmal-B's knee limit is beyond 0 only by the margin).
  const SetupReport r = Check(
      WriteConfigVariant("check_straight_leg", "anymal_b_wheels",
                         {{"foot_frame=\"LF_FOOT\" nominal_joint_positions=\"0.03 0.4 -0.8\"",
                           "foot_frame=\"LF_FOOT\" nominal_joint_positions=\"0.03 0.0 0.0\""}}));
  EXPECT_EQ(Count(r, "foot reach ratio"), 1) << All(r);
  for (const SetupFinding& f : r.findings) {
    if (f.quantity.find("reach") != std::string::npos) {
      EXPECT_EQ(f.leg, "LF");
      EXPECT_LT(f.value, 0.1);
    }
  }
  // The straight leg is longer: the other three hang in the air.
  EXPECT_EQ(Count(r, "height of its rolling part"), 3) << All(r);
}

TEST(SetupCheck, AJointLimitTooCloseToTheStanceIsFound) {
  // RF's knee may not extend past -0.79 rad; its nominal position is -0.8.
  const std::string urdf = WriteVariant(
      "check_limit", "configs/robots/anymal_b.urdf",
      {{"<child link=\"RF_SHANK\"/>\n    <origin xyz=\"0 -0.109 -0.25\" rpy=\"0 0 0\"/>\n"
        "    <axis xyz=\"0 1 0\"/>\n    <limit lower=\"-3.5\"",
        "<child link=\"RF_SHANK\"/>\n    <origin xyz=\"0 -0.109 -0.25\" rpy=\"0 0 0\"/>\n"
        "    <axis xyz=\"0 1 0\"/>\n    <limit lower=\"-0.79\""}});
  const SetupReport r = Check(WriteConfigVariant("check_limit", "anymal_b_wheels", {}, urdf));
  ASSERT_EQ(Count(r, "joint 'RF_KFE' distance to its limit"), 1) << All(r);
  EXPECT_EQ(r.findings.size(), 1u) << All(r);
  EXPECT_EQ(r.findings[0].leg, "RF");
  EXPECT_NEAR(r.findings[0].value, -0.01, 1e-9);
  EXPECT_DOUBLE_EQ(r.findings[0].bound, 0.02);
}

TEST(SetupCheck, KneesTooWeakToStandAreFound) {
  const std::string urdf = WriteVariant("check_weak", "configs/robots/anymal_b.urdf",
                                        {{"effort=\"40\"", "effort=\"12\""}});
  const SetupReport r = Check(WriteConfigVariant("check_weak", "anymal_b_wheels", {}, urdf));
  EXPECT_GE(Count(r, "standing torque / effort limit"), 4) << All(r);
  for (const SetupFinding& f : r.findings) EXPECT_GT(f.value, 0.6) << f.ToString();
}

// Knees strong enough to stand (standing 55 % of the effort: within 60 %) but not to push
// with the claw's friction on top (more than 90 %).
TEST(SetupCheck, KneesTooWeakToPushAreFound) {
  const SetupReport strong = Check(SourcePath("configs/robots/anymal_b_wheels.xml"));
  const double effort = 40.0 * strong.max_standing_effort_fraction / 0.55;
  char value[32];
  std::snprintf(value, sizeof(value), "effort=\"%.3f\"", effort);
  const std::string urdf =
      WriteVariant("check_weak_push", "configs/robots/anymal_b.urdf", {{"effort=\"40\"", value}});
  const SetupReport r = Check(WriteConfigVariant("check_weak_push", "anymal_b_wheels", {}, urdf));
  EXPECT_NEAR(r.max_standing_effort_fraction, 0.55, 1e-3);
  EXPECT_EQ(Count(r, "standing torque"), 0) << All(r);
  EXPECT_GE(Count(r, "push torque / effort limit"), 1) << All(r);
  EXPECT_GT(r.max_push_effort_fraction, 0.9);
  std::printf("effort %.2f N·m: standing %.0f %%, pushing %.0f %%\n", effort,
              100.0 * r.max_standing_effort_fraction, 100.0 * r.max_push_effort_fraction);
}

TEST(SetupCheck, ATorsoOrLegTouchingTheGroundIsFound) {
  // Skates mounted 0.45 m up: the legs' own colliders reach the ground first.
  const SetupReport r = Check(WriteConfigVariant("check_touching", "anymal_b_wheels",
                                                 {{"<legs>", "<legs mount_xyz=\"0 0 0.45\">"}}));
  EXPECT_GE(Count(r, "collider clearance"), 4) << All(r);
}

TEST(SetupCheck, RequirePhysicalSetupNamesTheFileTheLineAndEveryFinding) {
  const std::string config =
      WriteConfigVariant("check_require", "anymal_b_wheels",
                         {{"<param name=\"radius\" value=\"0.04\"/>",
                           "<param name=\"radius\" value=\"0.04\"/><param name=\"claw_position\" "
                           "value=\"0.07 0 -0.045\"/>"}});
  const sim::test::TestRobot t = LoadTestRobot(config);
  try {
    RequirePhysicalSetup(t.robot);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), t.robot.config.file);
    EXPECT_EQ(e.line(), 8);  // the LH leg's line
    const std::string what = e.what();
    EXPECT_NE(what.find("leg LH: claw 'claw' clearance"), std::string::npos) << what;
    EXPECT_NE(what.find("leg RH: claw 'claw' clearance"), std::string::npos) << what;
  }
}

TEST(SetupCheck, AFootFrameNamedWrongNamesTheLeg) {
  const std::string config = WriteConfigVariant(
      "check_foot_name", "anymal_b_wheels", {{"foot_frame=\"RH_FOOT\"", "foot_frame=\"RH_FOT\""}});
  try {
    LoadTestRobot(config);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("leg 'RH': foot frame 'RH_FOT'"), std::string::npos)
        << e.what();
  }
}

// Foot frames as most URDFs have them (fixed to the shank with no rotation, so they pitch with
// it at the stance; or also yawed 90°): the default mount levels them, and the model's foot
// frame (= the mount) is the shipped robot's, whose URDF levels its foot frames by hand.
TEST(SkateMount, TheDefaultMountLevelsPitchedAndYawedFootFrames) {
  const sim::test::TestRobot shipped =
      LoadTestRobot(SourcePath("configs/robots/anymal_b_wheels.xml"));
  const RobotModel& a = *shipped.robot.model;
  RobotData da = a.MakeData();
  a.UpdateKinematics(Eigen::Isometry3d::Identity(), a.NominalJointPositions(), &da);
  const char* rotations[] = {"0 0 0", "0 0 1.5707963267948966", "0 0.3 -1.5707963267948966"};
  for (int v = 0; v < 3; ++v) {
    const std::string rotation = rotations[v];
    const std::string urdf = WriteVariant(
        "mount_default_" + std::to_string(v), "configs/robots/anymal_b.urdf",
        {{"rpy=\"0 0.4 0\"/>\n  </joint>", std::string("rpy=\"") + rotation + "\"/>\n  </joint>"},
         {"rpy=\"0 -0.4 0\"/>\n  </joint>",
          std::string("rpy=\"") + rotation + "\"/>\n  </joint>"}});
    const sim::test::TestRobot t = LoadTestRobot(
        WriteConfigVariant("mount_default_" + std::to_string(v), "anymal_b_wheels", {}, urdf));
    const RobotModel& b = *t.robot.model;
    RobotData db = b.MakeData();
    b.UpdateKinematics(Eigen::Isometry3d::Identity(), b.NominalJointPositions(), &db);
    for (int l = 0; l < a.num_legs(); ++l) {
      const Eigen::Isometry3d X_BFa = a.FramePose(da, a.legs()[l].foot_frame);
      const Eigen::Isometry3d X_BFb = b.FramePose(db, b.legs()[l].foot_frame);
      EXPECT_LT((X_BFa.linear() - X_BFb.linear()).cwiseAbs().maxCoeff(), 1e-9)
          << rotation << " leg " << l;
      EXPECT_LT((X_BFa.translation() - X_BFb.translation()).norm(), 1e-12);
    }
    EXPECT_TRUE(CheckPhysicalSetup(t.robot.config, b, *t.robot.skate).findings.empty());
  }
}

TEST(SkateMount, AnExplicitMountIsPosedInTheFootFrame) {
  // Unlevelled foot frames (pitched with the shank) with the shipped URDF's levelling written
  // as mounts instead: the same foot frames as the shipped robot.
  const std::string urdf =
      WriteVariant("mount_explicit", "configs/robots/anymal_b.urdf",
                   {{"rpy=\"0 0.4 0\"/>\n  </joint>", "rpy=\"0 0 0\"/>\n  </joint>"},
                    {"rpy=\"0 -0.4 0\"/>\n  </joint>", "rpy=\"0 0 0\"/>\n  </joint>"}});
  const std::string config =
      WriteConfigVariant("mount_explicit", "anymal_b_wheels",
                         {{"nominal_joint_positions=\"0.03 0.4 -0.8\"/>",
                           "nominal_joint_positions=\"0.03 0.4 -0.8\" mount_rpy=\"0 0.4 0\" "
                           "mount_xyz=\"0 0 0.01\"/>"}},
                         urdf);
  const sim::test::TestRobot t = LoadTestRobot(config);
  const sim::test::TestRobot shipped =
      LoadTestRobot(SourcePath("configs/robots/anymal_b_wheels.xml"));
  const RobotModel& a = *shipped.robot.model;
  const RobotModel& b = *t.robot.model;
  RobotData da = a.MakeData(), db = b.MakeData();
  a.UpdateKinematics(Eigen::Isometry3d::Identity(), a.NominalJointPositions(), &da);
  b.UpdateKinematics(Eigen::Isometry3d::Identity(), b.NominalJointPositions(), &db);
  const int lf = 0;
  const Eigen::Isometry3d X_BFa = a.FramePose(da, a.legs()[lf].foot_frame);
  const Eigen::Isometry3d X_BFb = b.FramePose(db, b.legs()[lf].foot_frame);
  EXPECT_LT((X_BFa.linear() - X_BFb.linear()).cwiseAbs().maxCoeff(), 1e-9);
  // mount_xyz is in the (unlevelled) foot frame: 0.01 m along its z, pitched 0.4 rad forward.
  const Eigen::Vector3d offset = X_BFb.translation() - X_BFa.translation();
  EXPECT_NEAR(offset.norm(), 0.01, 1e-12);
  EXPECT_NEAR(offset.z(), 0.01 * std::cos(0.4), 1e-5);  // and the 0.03 rad roll
}

}  // namespace
}  // namespace skate
