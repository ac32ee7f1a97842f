#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "skate/config/parameter_reader.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/plugin/skate_model.h"

namespace skate {
namespace {

using ::testing::HasSubstr;

class SkateModelTest : public ::testing::Test {
 protected:
  PluginHandle<SkateModel> Make(const std::string& cls,
                                const std::string& params_xml = "<skate/>") {
    params_ = ParameterReader::FromXmlString(params_xml, "test.xml");
    auto skate = loader_.Create<SkateModel>(cls, "", "", "<skate>");
    PluginContext context;
    context.params = &params_;
    skate->Configure(context);
    params_.CheckAllUsed();
    return skate;
  }
  // Whether λ satisfies the rows (with tolerance).
  static bool Satisfies(const ContactConstraintRows& rows, const Eigen::Vector3d& f) {
    for (int i = 0; i < rows.num_inequalities; ++i) {
      if (rows.G.row(i).dot(f) > rows.h[i] + 1e-9) return false;
    }
    for (int i = 0; i < rows.num_equalities; ++i) {
      if (std::abs(rows.E.row(i).dot(f) - rows.e[i]) > 1e-9) return false;
    }
    return true;
  }
  PluginLoader loader_{{SKATE_PLUGIN_BUILD_DIR}};
  ParameterReader params_;
};

TEST_F(SkateModelTest, WheelContactIsTheLowestPointOfTheWheel) {
  auto wheel = Make("skate::WheelSkate");
  Eigen::Isometry3d X_IF = Eigen::Isometry3d::Identity();
  X_IF.translation() = Eigen::Vector3d(1.0, 2.0, 0.3);
  // Pitching the foot (about the axle) does not move the contact point.
  X_IF.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const ContactFrame c =
      wheel->ComputeContact(X_IF, Eigen::Matrix3d::Identity(), TerrainPlane{}, LegPhase::kStance);
  EXPECT_TRUE(c.p_IWi_I.isApprox(Eigen::Vector3d(1.0, 2.0, 0.26), 1e-12));
  // On a slope the contact moves along the wheel rim, towards the downhill normal.
  TerrainPlane slope;
  slope.n_I = Eigen::Vector3d(-std::sin(0.2), 0, std::cos(0.2));
  const ContactFrame s =
      wheel->ComputeContact(X_IF, Eigen::Matrix3d::Identity(), slope, LegPhase::kStance);
  EXPECT_TRUE(s.p_IWi_I.isApprox(X_IF.translation() - 0.04 * slope.n_I, 1e-12));
  // The glide direction is the torso's x projected on the terrain.
  EXPECT_NEAR(s.R_IT.col(0).dot(slope.n_I), 0.0, 1e-12);
  EXPECT_GT(s.R_IT.col(0).x(), 0.9);
  EXPECT_TRUE(s.R_IT.col(2).isApprox(slope.n_I));
  EXPECT_TRUE(wheel->GlidesIn(LegPhase::kStance));
  EXPECT_FALSE(wheel->GlidesIn(LegPhase::kPush));
}

TEST_F(SkateModelTest, GlidingUsesTheFrictionTriangle) {
  auto wheel = Make("skate::WheelSkate",
                    "<skate><param name=\"mu_lateral\" value=\"0.5\"/>"
                    "<param name=\"normal_force_min\" value=\"5\"/>"
                    "<param name=\"normal_force_max\" value=\"300\"/></skate>");
  ContactConstraintRows rows;
  const Eigen::Matrix3d R_CT = Eigen::Matrix3d::Identity();  // glide x, lateral y, normal z
  wheel->ComputeConstraintRows(LegPhase::kStance, R_CT, &rows);
  EXPECT_EQ(rows.num_equalities, 1);
  EXPECT_EQ(rows.num_inequalities, 4);
  EXPECT_TRUE(Satisfies(rows, {0.0, 40.0, 100.0}));   // inside the triangle
  EXPECT_FALSE(Satisfies(rows, {0.0, 60.0, 100.0}));  // beyond μ_lat
  EXPECT_FALSE(Satisfies(rows, {1.0, 0.0, 100.0}));   // no force along the glide
  EXPECT_FALSE(Satisfies(rows, {0.0, 0.0, 2.0}));     // below λ_N,min
  EXPECT_FALSE(Satisfies(rows, {0.0, 0.0, 400.0}));   // above λ_N,max
  // Pushing on the claw: a pyramid, force along the glide allowed.
  wheel->ComputeConstraintRows(LegPhase::kPush, R_CT, &rows);
  EXPECT_EQ(rows.num_equalities, 0);
  EXPECT_TRUE(Satisfies(rows, {-40.0, 0.0, 100.0}));
  EXPECT_FALSE(Satisfies(rows, {-60.0, 0.0, 100.0}));  // μ_push 0.6 / √2 ≈ 0.42
  wheel->ComputeConstraintRows(LegPhase::kSwing, R_CT, &rows);
  EXPECT_EQ(rows.num_inequalities + rows.num_equalities, 0);
}

TEST_F(SkateModelTest, ALockedWheelStandsOnAPyramidBoundedByItsLock) {
  // 1 N·m on a 4 cm wheel holds 25 N along the glide; μ_lat 0.5 gives faces at 0.35.
  auto wheel = Make("skate::WheelSkate",
                    "<skate><param name=\"mu_lateral\" value=\"0.5\"/>"
                    "<param name=\"lock_torque\" value=\"1\"/>"
                    "<param name=\"lock_engage_time\" value=\"0.2\"/></skate>");
  ASSERT_TRUE(wheel->CanLock());
  EXPECT_DOUBLE_EQ(wheel->Geometry().primitives[0].lock_torque, 1.0);
  EXPECT_DOUBLE_EQ(wheel->Geometry().primitives[0].lock_engage_time, 0.2);
  ContactConstraintRows rows;
  const Eigen::Matrix3d R_CT = Eigen::Matrix3d::Identity();  // glide x, lateral y, normal z
  wheel->ComputeLockedConstraintRows(R_CT, &rows);
  EXPECT_EQ(rows.num_equalities, 0);
  EXPECT_TRUE(Satisfies(rows, {20.0, 0.0, 100.0}));    // braking along the glide
  EXPECT_TRUE(Satisfies(rows, {-20.0, 30.0, 100.0}));  // both ways, and sideways
  EXPECT_FALSE(Satisfies(rows, {30.0, 0.0, 300.0}));   // beyond what the lock holds
  EXPECT_FALSE(Satisfies(rows, {20.0, 0.0, 50.0}));    // beyond the friction pyramid
  EXPECT_FALSE(Satisfies(rows, {0.0, 0.0, 2.0}));      // below λ_N,min
  // Rolling (the lock released), the friction triangle as before: nothing along the glide.
  wheel->ComputeConstraintRows(LegPhase::kStance, R_CT, &rows);
  EXPECT_FALSE(Satisfies(rows, {20.0, 0.0, 100.0}));
  // Without a lock, and on blades, nothing to lock.
  EXPECT_FALSE(Make("skate::WheelSkate")->CanLock());
  EXPECT_FALSE(Make("skate::IceBladeSkate")->CanLock());
  EXPECT_FALSE(Make("skate::PointFoot")->CanLock());
}

TEST_F(SkateModelTest, RowsFollowTheContactFrame) {
  auto wheel = Make("skate::WheelSkate");
  ContactConstraintRows rows;
  // Torso yawed by 90°: the glide is C's y, so a force along C's y is forbidden.
  const Eigen::Matrix3d R_CT =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  wheel->ComputeConstraintRows(LegPhase::kStance, R_CT, &rows);
  EXPECT_FALSE(Satisfies(rows, {0.0, 10.0, 100.0}));
  EXPECT_TRUE(Satisfies(rows, {10.0, 0.0, 100.0}));
}

TEST_F(SkateModelTest, BladeGeometryAndFriction) {
  auto blade = Make("skate::IceBladeSkate");
  const SkateGeometry& g = blade->Geometry();
  ASSERT_EQ(g.primitives[0].kind, SkatePrimitive::Kind::kBlade);
  EXPECT_NEAR(g.primitives[0].radius, 0.12, 1e-12);
  EXPECT_NEAR(g.primitives[0].friction * g.primitives[0].anisotropic_friction.x(), 0.01, 1e-12);
  EXPECT_NEAR(g.primitives[0].friction * g.primitives[0].anisotropic_friction.y(), 0.3, 1e-12);
  EXPECT_EQ(g.primitives[1].kind, SkatePrimitive::Kind::kClaw);
  EXPECT_NEAR(g.TotalMass(), 0.82, 1e-12);
  // The blade's lowest point sits 4 cm below the foot frame by default.
  const ContactFrame c =
      blade->ComputeContact(Eigen::Isometry3d::Identity(), Eigen::Matrix3d::Identity(),
                            TerrainPlane{}, LegPhase::kStance);
  EXPECT_TRUE(c.p_IWi_I.isApprox(Eigen::Vector3d(0, 0, -0.04), 1e-12));
}

TEST_F(SkateModelTest, ControllerFrictionMayNotExceedThePhysicalOne) {
  try {
    Make("skate::IceBladeSkate", "<skate><param name=\"mu_lateral\" value=\"0.5\"/></skate>");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("mu_lateral (0.5"));
    EXPECT_THAT(e.what(), HasSubstr("must not exceed the skate's sideways friction (0.3"));
  }
}

TEST_F(SkateModelTest, PointFootUsesThePyramidAlways) {
  auto foot = Make("skate::PointFoot");
  ContactConstraintRows rows;
  foot->ComputeConstraintRows(LegPhase::kStance, Eigen::Matrix3d::Identity(), &rows);
  EXPECT_EQ(rows.num_equalities, 0);
  EXPECT_TRUE(Satisfies(rows, {20.0, -20.0, 100.0}));
  EXPECT_FALSE(Satisfies(rows, {50.0, 0.0, 100.0}));
  EXPECT_FALSE(foot->GlidesIn(LegPhase::kStance));
  const ContactFrame c =
      foot->ComputeContact(Eigen::Isometry3d::Identity(), Eigen::Matrix3d::Identity(),
                           TerrainPlane{}, LegPhase::kStance);
  EXPECT_NEAR(c.p_IWi_I.z(), -0.031, 1e-12);
}

TEST_F(SkateModelTest, WheelMassAndPrimitives) {
  auto wheel = Make("skate::WheelSkate");
  const SkateGeometry& g = wheel->Geometry();
  ASSERT_EQ(g.primitives.size(), 3u);
  EXPECT_EQ(g.primitives[0].kind, SkatePrimitive::Kind::kWheel);
  EXPECT_NEAR(g.primitives[0].radius, 0.04, 1e-12);
  EXPECT_GT(g.primitives[0].rolling_resistance, 0.0);
  EXPECT_NEAR(g.TotalMass(), 0.82, 1e-12);
}

// Which wheel carries a leg's encoder, from the skate's declared geometry alone.
TEST(SkateGeometryEncoderWheel, ASingleWheelNeedsNoMarkAndMarksDecideForSeveral) {
  using Encoder = SkatePrimitive::Encoder;
  auto wheel = [](double y, Encoder encoder) {
    SkatePrimitive p;
    p.kind = SkatePrimitive::Kind::kWheel;
    p.X_FP.translation() = Eigen::Vector3d(0, y, 0);
    p.encoder = encoder;
    return p;
  };
  SkatePrimitive claw;
  claw.kind = SkatePrimitive::Kind::kClaw;
  const Eigen::Vector3d left_front(0.3, 0.2, -0.5), right_hind(-0.3, -0.2, -0.5);

  SkateGeometry one{"one", {claw, wheel(0, Encoder::kNone)}};
  EXPECT_EQ(one.EncoderWheel(left_front, "LF"), 1);
  EXPECT_EQ(one.EncoderWheel(right_hind, "RH"), 1);
  SkateGeometry none{"none", {claw}};
  EXPECT_EQ(none.EncoderWheel(left_front, "LF"), -1);

  // Two side by side, the inner one marked on each side.
  SkateGeometry pair{"pair",
                     {wheel(0.025, Encoder::kRightLegs), wheel(-0.025, Encoder::kLeftLegs)}};
  EXPECT_EQ(pair.EncoderWheel(left_front, "LF"), 1);
  EXPECT_EQ(pair.EncoderWheel(right_hind, "RH"), 0);
  // Marks are authoritative: a side with none has no encoder.
  SkateGeometry left_only{"left_only",
                          {wheel(0.025, Encoder::kNone), wheel(-0.025, Encoder::kLeftLegs)}};
  EXPECT_EQ(left_only.EncoderWheel(left_front, "LF"), 1);
  EXPECT_EQ(left_only.EncoderWheel(right_hind, "RH"), -1);
  // A wheel carried by the front legs only is not the hind legs' (SkatePrimitive::end).
  SkatePrimitive front = wheel(0.0, Encoder::kNone);
  front.end = +1;
  SkateGeometry front_only{"front_only", {front}};
  EXPECT_EQ(front_only.EncoderWheel(left_front, "LF"), 0);
  EXPECT_EQ(front_only.EncoderWheel(right_hind, "RH"), -1);

  // Several wheels and no mark, or two marks for one leg: refused, naming the skate and the leg.
  SkateGeometry unmarked{"test::Unmarked",
                         {wheel(0.025, Encoder::kNone), wheel(-0.025, Encoder::kNone)}};
  try {
    unmarked.EncoderWheel(right_hind, "RH");
    ADD_FAILURE() << "two unmarked wheels were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("test::Unmarked"));
    EXPECT_THAT(e.what(), testing::HasSubstr("leg RH carries 2 wheels"));
    EXPECT_THAT(e.what(), testing::HasSubstr("none is marked"));
  }
  SkateGeometry twice{"twice",
                      {wheel(0.025, Encoder::kEveryLeg), wheel(-0.025, Encoder::kLeftLegs)}};
  EXPECT_NO_THROW(twice.EncoderWheel(right_hind, "RH"));
  EXPECT_THROW(twice.EncoderWheel(left_front, "LF"), std::invalid_argument);
}

}  // namespace
}  // namespace skate
