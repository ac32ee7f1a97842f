// The skating planner's stepping turn (plugins/planners/skating/step_turn.h): one cycle yaws
// the torso by its angle, steps every leg exactly once in the diagonal order with the torso
// over the support triangle of the other three, and ends with every skate back at its nominal
// place and the torso centred.

#include "../../plugins/planners/skating/step_turn.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skate::plugins::skating {
namespace {

// Signed distance of p inside the triangle abc (positive inside).
double InsideMargin(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& p) {
  auto edge = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v, const Eigen::Vector2d& w,
                 const Eigen::Vector2d& q) {
    const Eigen::Vector2d d = (v - u).normalized();
    const Eigen::Vector2d n(-d.y(), d.x());
    const double side = n.dot(w - u) > 0 ? 1.0 : -1.0;  // toward the third vertex
    return side * n.dot(q - u);
  };
  return std::min({edge(a, b, c, p), edge(b, c, a, p), edge(c, a, b, p)});
}

TEST(StepTurn, OneCycleTurnsStepsEachLegOnceAndReturnsToNominal) {
  // ANYmal-B-class footprint (LF, RF, LH, RH), contacts relative to the torso.
  const Eigen::Vector3d nominal[4] = {
      {0.46, 0.26, -0.5}, {0.46, -0.26, -0.5}, {-0.46, 0.26, -0.5}, {-0.46, -0.26, -0.5}};
  const int order[4] = {0, 3, 1, 2};
  StepTurnTiming timing;
  StepTurn turn;
  turn.Configure(timing, nominal, order);
  const double dt = 0.0025, rate = 0.3;
  turn.Start(0.0, rate);
  ASSERT_TRUE(turn.active());
  double yaw = 0.0, min_margin = 1e9;
  int steps_seen[4] = {0, 0, 0, 0};
  int last_leg = -1, sequence = 0;
  double t = 0.0;
  for (int k = 0; k < 100000 && turn.active(); ++k) {
    t += dt;
    double w = 0.0;
    yaw += turn.Advance(t, rate, &w);
    const int leg = turn.stepping_leg();
    if (leg >= 0 && leg != last_leg) {
      ASSERT_LT(sequence, 4);
      EXPECT_EQ(leg, order[sequence]) << "diagonal order";
      ++sequence;
      ++steps_seen[leg];
    }
    last_leg = leg;
    if (leg >= 0) {
      // The torso (origin of B, δ over its skates) inside the stance triangle.
      Eigen::Vector2d f[3];
      int m = 0;
      for (int i = 0; i < 4; ++i) {
        if (i == leg) continue;
        Eigen::Vector3d p, v;
        turn.Foot(i, w, &p, &v);
        f[m++] = p.head<2>();
      }
      min_margin = std::min(min_margin, InsideMargin(f[0], f[1], f[2], Eigen::Vector2d::Zero()));
      Eigen::Vector3d p, v;
      turn.Foot(leg, w, &p, &v);
      EXPECT_GE(p.z(), nominal[leg].z() - 1e-9) << "a stepping skate never dips below stance";
    }
  }
  EXPECT_FALSE(turn.active()) << "the cycle ends";
  EXPECT_NEAR(yaw, timing.max_angle, 1e-9);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(steps_seen[i], 1) << "leg " << i;
  EXPECT_GT(min_margin, 0.05) << "torso at least 5 cm inside every support triangle";
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3d p, v;
    turn.Foot(i, 0.0, &p, &v);
    EXPECT_LT((p - nominal[i]).norm(), 1e-9) << "leg " << i << " back at nominal";
    EXPECT_LT(v.norm(), 1e-9);
  }
  EXPECT_LT(turn.delta().norm(), 1e-12);
  // A cycle lasts its segments: rotate (the slower of the minimum and angle / rate), four
  // shift + step pairs, the centring; each of the ten segment ends is seen on the tick after.
  const double rotate = std::max(timing.rotate, timing.max_angle / rate);
  const double cycle = rotate + 4 * (timing.shift + timing.step) + timing.shift;
  EXPECT_GE(t, cycle);
  EXPECT_LE(t, cycle + 10 * dt);
}

TEST(StepTurn, DuringTheRotationTheSkatesTurnBackInTheTorsoFrame) {
  const Eigen::Vector3d nominal[4] = {
      {0.46, 0.26, -0.5}, {0.46, -0.26, -0.5}, {-0.46, 0.26, -0.5}, {-0.46, -0.26, -0.5}};
  const int order[4] = {0, 3, 1, 2};
  StepTurn turn;
  turn.Configure(StepTurnTiming{}, nominal, order);
  turn.Start(0.0, -0.3);  // clockwise
  double yaw = 0.0, w = 0.0;
  for (double t = 0.0025; t < 0.4; t += 0.0025) yaw += turn.Advance(t, -0.3, &w);
  ASSERT_EQ(turn.segment(), StepTurn::Segment::kRotate);
  EXPECT_LT(yaw, 0.0);
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3d p, v;
    turn.Foot(i, w, &p, &v);
    // Each skate stays where it was in the world: in B it is the nominal turned by -yaw.
    const Eigen::Vector2d expected = Eigen::Rotation2Dd(-yaw) * nominal[i].head<2>();
    EXPECT_LT((p.head<2>() - expected).norm(), 1e-9) << i;
    EXPECT_NEAR(p.head<2>().norm(), nominal[i].head<2>().norm(), 1e-9);
    // Its velocity in B is -ω × p.
    EXPECT_NEAR(v.x(), w * p.y(), 1e-12);
    EXPECT_NEAR(v.y(), -w * p.x(), 1e-12);
  }
}

// The largest angle about B between a skate's place and its nominal one, over the legs.
double LargestOffset(const StepTurn& turn, const Eigen::Vector3d nominal[4], double w) {
  double largest = 0.0;
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3d p, v;
    turn.Foot(i, w, &p, &v);
    const Eigen::Vector2d q = p.head<2>() + turn.delta();  // about B's centred place
    const double a = std::atan2(q.y(), q.x()) - std::atan2(nominal[i].y(), nominal[i].x());
    largest = std::max(largest, std::abs(std::remainder(a, 2.0 * M_PI)));
  }
  return largest;
}

TEST(StepTurn, ALeadTurnsAWholeCycleWithTheSkatesHalfAsFarFromNominal) {
  const Eigen::Vector3d nominal[4] = {
      {0.46, 0.26, -0.5}, {0.46, -0.26, -0.5}, {-0.46, 0.26, -0.5}, {-0.46, -0.26, -0.5}};
  const int order[4] = {0, 3, 1, 2};
  StepTurnTiming timing;
  timing.max_angle = 1.1;
  timing.lead = 0.5;
  StepTurn turn;
  turn.Configure(timing, nominal, order);
  const double dt = 0.0025, rate = 0.3;
  turn.Start(0.0, rate);
  // Asked to turn for two rotations, then no longer: the first rotation turns (1 - lead) of
  // the angle from the nominal stance, the second the whole angle from the skates' lead, then
  // the skates step back to nominal with no rotation.
  double yaw = 0.0, largest = 0.0, t = 0.0;
  double rotation_yaw[3] = {0.0, 0.0, 0.0};
  int rotations = 0, steps = 0, last_leg = -1;
  bool rotating = true;
  for (int k = 0; k < 100000 && turn.active(); ++k) {
    t += dt;
    double w = 0.0;
    const double requested = rotations < 2 ? rate : 0.0;
    const double dpsi = turn.Advance(t, requested, &w);
    yaw += dpsi;
    const bool now_rotating = turn.segment() == StepTurn::Segment::kRotate;
    if (rotating && !now_rotating) rotation_yaw[rotations++] = yaw;
    if (!rotating && now_rotating) {
      ASSERT_LT(rotations, 2) << "no rotation once not asked";
    }
    rotating = now_rotating;
    const int leg = turn.stepping_leg();
    if (leg >= 0 && leg != last_leg) ++steps;
    last_leg = leg;
    largest = std::max(largest, LargestOffset(turn, nominal, w));
  }
  EXPECT_FALSE(turn.active());
  ASSERT_EQ(rotations, 2);
  EXPECT_NEAR(rotation_yaw[0], 0.55, 1e-9);
  EXPECT_NEAR(rotation_yaw[1], 0.55 + 1.1, 1e-9);
  EXPECT_NEAR(yaw, 1.65, 1e-9) << "the return pass turns nothing";
  EXPECT_EQ(steps, 12) << "a pass ahead after each rotation, then one back to nominal";
  EXPECT_LT(largest, 0.55 + 1e-6) << "never further than half the angle from nominal";
  EXPECT_GT(largest, 0.55 - 1e-3);
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3d p, v;
    turn.Foot(i, 0.0, &p, &v);
    EXPECT_LT((p - nominal[i]).norm(), 1e-9) << "leg " << i << " back at nominal";
  }
  EXPECT_LT(turn.delta().norm(), 1e-12);
}

TEST(StepTurn, TurningRightStepsInTheMirroredOrder) {
  const Eigen::Vector3d nominal[4] = {
      {0.46, 0.26, -0.5}, {0.46, -0.26, -0.5}, {-0.46, 0.26, -0.5}, {-0.46, -0.26, -0.5}};
  const int order[4] = {0, 3, 1, 2};     // LF RH RF LH
  const int mirrored[4] = {1, 2, 0, 3};  // RF LH LF RH
  StepTurn turn;
  turn.Configure(StepTurnTiming{}, nominal, order, mirrored);
  for (const double rate : {0.3, -0.3}) {
    turn.Start(0.0, rate);
    int seen[4] = {-1, -1, -1, -1}, n = 0, last = -1;
    double w = 0.0;
    for (int k = 1; k < 100000 && turn.active(); ++k) {
      turn.Advance(k * 0.0025, rate, &w);
      const int leg = turn.stepping_leg();
      if (leg >= 0 && leg != last && n < 4) seen[n++] = leg;
      last = leg;
    }
    ASSERT_EQ(n, 4);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(seen[i], rate > 0 ? order[i] : mirrored[i]) << rate;
  }
}

}  // namespace
}  // namespace skate::plugins::skating
