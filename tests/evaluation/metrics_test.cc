// Each metric of skate::evaluation on a run made up in memory (synthetic_run.h), against the
// figure worked out by hand.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>

#include "skate/evaluation/criteria.h"
#include "skate/evaluation/metrics.h"
#include "synthetic_run.h"

namespace skate::evaluation {
namespace {

namespace g = logs::ground_truth;
namespace e = logs::estimate;
namespace p = logs::plan;
namespace s = logs::sensors;
using test::Col;
using test::Row;
using test::SyntheticRun;

constexpr double kPi = 3.14159265358979323846;

// Straight along x at `v`, with an optional sideways sway.
SyntheticRun Straight(double v, double sway = 0.0) {
  SyntheticRun run;
  run.truth = [v, sway](double t, Row* r) {
    (*r)[Col(g::kP_IB_I, "", 0)] = v * t;
    (*r)[Col(g::kP_IB_I, "", 1)] = sway * std::sin(2 * kPi * t);
    (*r)[Col(g::kP_IB_I, "", 2)] = 0.5;
    (*r)[Col(g::kV_IB_I, "", 0)] = v;
  };
  return run;
}

TEST(FallMetrics, UprightIsNoFallAndEachRuleFires) {
  SyntheticRun run = Straight(0.5);
  Metrics m;
  FallMetrics(run.Build(), run.info, FallRules{}, &m);
  EXPECT_FALSE(m.fell);
  EXPECT_NEAR(m.values.at("height_deviation"), 0.0, 1e-12);
  EXPECT_NEAR(m.values.at("roll_pitch"), 0.0, 1e-12);

  run.truth = [](double t, Row* r) {  // rolls 0.3 rad at t > 3 s
    const double roll = t > 3.0 ? 0.3 : 0.0;
    (*r)[Col(g::kQ_IB, "", 0)] = std::cos(roll / 2);
    (*r)[Col(g::kQ_IB, "", 1)] = std::sin(roll / 2);
    (*r)[Col(g::kP_IB_I, "", 2)] = 0.5;
  };
  m = {};
  FallMetrics(run.Build(), run.info, FallRules{}, &m);
  EXPECT_TRUE(m.fell);
  EXPECT_NEAR(m.values.at("roll_pitch"), 0.3, 1e-9);
  EXPECT_EQ(m.fell_reason, "|roll| or |pitch| above 0.25 rad");

  run.truth = [](double t, Row* r) {  // the torso touches: 30 N that no leg carries
    (*r)[Col(g::kP_IB_I, "", 2)] = t > 3.0 ? 0.3 : 0.5;
    (*r)[Col(g::kF_Contact_I, "", 2)] = t > 3.0 ? 30.0 : 0.0;
  };
  m = {};
  FallMetrics(run.Build(), run.info, FallRules{}, &m);
  EXPECT_NEAR(m.values.at("height_deviation"), 0.2, 1e-12);
  EXPECT_NEAR(m.values.at("non_skate_contact_force"), 30.0, 1e-12);
  EXPECT_EQ(m.fell_reason, "something other than a skate touched the ground");
  // The rules are parameters: a looser rule does not fire.
  FallRules loose;
  loose.max_height_deviation = 0.5;
  loose.max_other_contact_force = 50.0;
  m = {};
  FallMetrics(run.Build(), run.info, loose, &m);
  EXPECT_FALSE(m.fell);
}

TEST(TravelMetrics, StraightAtHalfAMetrePerSecond) {
  SyntheticRun run = Straight(0.5);
  run.plan = [](double, Row* r) { (*r)[Col(p::kVForward)] = 0.5; };
  Metrics m;
  TravelMetrics(run.Build(), run.info, &m);
  const double t_end = 4.0, t_window = t_end - 2.0;
  EXPECT_NEAR(m.values.at("distance"), 0.5 * (t_end - 1.0 / 1200), 1e-9);
  EXPECT_NEAR(m.values.at("path_length"), 0.5 * (t_end - 1.0 / 1200), 1e-9);
  EXPECT_NEAR(m.values.at("straight_distance"), 0.5 * (t_end - 1.0 / 1200), 1e-9);
  EXPECT_NEAR(m.values.at("average_speed"), 0.5, 1e-3);
  EXPECT_NEAR(m.values.at("mean_speed"), 0.5, 1e-3);
  EXPECT_NEAR(m.values.at("lateral_drift"), 0.0, 1e-12);
  (void)t_window;
}

// Speed means net progress: a run that sways ±15 cm sideways at the same forward progress gets
// the same distance and speed; only its path is longer.
TEST(TravelMetrics, SwayingSidewaysAtTheSameProgressGetsTheSameSpeed) {
  const SyntheticRun straight = Straight(0.4), swaying = Straight(0.4, 0.15);
  Metrics a, b;
  TravelMetrics(straight.Build(), straight.info, &a);
  TravelMetrics(swaying.Build(), swaying.info, &b);
  EXPECT_NEAR(b.values.at("mean_speed"), a.values.at("mean_speed"), 1e-9);
  EXPECT_NEAR(b.values.at("distance"), a.values.at("distance"), 1e-9);
  EXPECT_GT(b.values.at("path_length"), a.values.at("path_length") + 1.0);
  EXPECT_GT(b.values.at("path_speed"), 1.5 * a.values.at("path_speed"));
}

// Turning counts: each step's displacement is projected on the direction commanded then.
TEST(TravelMetrics, ATurnCountsAlongTheCommandedDirection) {
  SyntheticRun run;
  // A quarter circle of radius 2 m at 0.5 m/s, heading along the path, commanded forward.
  const double radius = 2.0, v = 0.5;
  run.truth = [=](double t, Row* r) {
    const double a = v * t / radius;
    (*r)[Col(g::kP_IB_I, "", 0)] = radius * std::sin(a);
    (*r)[Col(g::kP_IB_I, "", 1)] = radius * (1 - std::cos(a));
    test::SetYaw(r, g::kQ_IB, a);
  };
  run.plan = [=](double, Row* r) { (*r)[Col(p::kVForward)] = v; };
  Metrics m;
  TravelMetrics(run.Build(), run.info, &m);
  EXPECT_NEAR(m.values.at("distance"), v * (4.0 - 1.0 / 1200), 1e-3);  // the arc, not the chord
  EXPECT_NEAR(m.values.at("mean_speed"), v, 1e-3);
}

TEST(TravelMetrics, SkatingBackwardCountsBackward) {
  SyntheticRun run = Straight(-0.4);
  run.plan = [](double, Row* r) {
    (*r)[Col(p::kMode)] = static_cast<double>(SkateMode::kSkateBackward);
    (*r)[Col(p::kVForward)] = -0.4;  // as backward_skating.xml commands it
  };
  Metrics m;
  TravelMetrics(run.Build(), run.info, &m);
  EXPECT_NEAR(m.values.at("straight_distance"), 0.4 * (4.0 - 1.0 / 1200), 1e-9);
  EXPECT_NEAR(m.values.at("distance"), 0.4 * (4.0 - 1.0 / 1200), 1e-9);  // along the command
}

TEST(CostOfTransport, IsPositivePowerOverWeightTimesSpeed) {
  SyntheticRun run = Straight(0.5);
  const auto base = run.truth;
  run.truth = [base](double t, Row* r) {
    base(t, r);
    (*r)[Col(g::kPositiveWork)] = 20.0 * t;  // 20 W
  };
  Metrics m;
  CostOfTransport(run.Build(), run.info, &m);
  EXPECT_NEAR(m.values.at("mean_positive_power"), 20.0, 1e-6);
  EXPECT_NEAR(m.values.at("cot"), 20.0 / (30.0 * 9.81 * 0.5), 1e-6);
}

TEST(HostCostOfTransport, UsesTheSensorsAndTheEstimateOnly) {
  SyntheticRun run;
  run.sensors = [&run](double, Row* r) {  // 2 N·m at 1 rad/s on every joint: 24 W in all
    for (const std::string& j : run.info.joints) {
      (*r)[Col(s::kTau, j)] = 2.0;
      (*r)[Col(s::kQd, j)] = 1.0;
    }
  };
  run.estimate = [](double t, Row* r) { (*r)[Col(e::kP_IB_I, "", 0)] = 0.4 * t; };
  Metrics m;
  HostCostOfTransport(run.Build(), run.info, &m);
  EXPECT_NEAR(m.values.at("mean_positive_power_estimated"), 24.0, 0.1);
  EXPECT_NEAR(m.values.at("cot_estimated"), 24.0 / (30.0 * 9.81 * 0.4), 2e-3);
}

TEST(HeadingMetrics, UnwrapsPastAFullTurn) {
  SyntheticRun run;
  const double total = 2 * kPi + 0.5;
  run.truth = [total](double t, Row* r) { test::SetYaw(r, g::kQ_IB, total * t / 4.0); };
  Metrics m;
  HeadingMetrics(run.Build(), run.info, &m);
  EXPECT_NEAR(m.values.at("final_heading_change"), total * (1.0 - 1.0 / 4800), 1e-6);
  EXPECT_EQ(m.values.at("step_turn_heading_change"), 0.0);
}

// The gliding turn's radius: the circle through the torso's path while skating with a yaw rate
// (3 m, the paper's small-curvature turn); a straight run has none (not evaluable).
TEST(HeadingMetrics, TurnRadiusOfAGlidingTurn) {
  SyntheticRun run;
  const double radius = 3.0, speed = 0.3;  // 0.1 rad/s
  run.truth = [&](double t, Row* r) {
    const double a = speed / radius * t;
    (*r)[Col(g::kP_IB_I, "", 0)] = radius * std::sin(a) + 0.001 * std::sin(40.0 * t);  // sway
    (*r)[Col(g::kP_IB_I, "", 1)] = radius * (1.0 - std::cos(a));
    test::SetYaw(r, g::kQ_IB, a);
  };
  run.duration = 12.0;
  run.plan = [](double, Row* r) {
    (*r)[Col(logs::plan::kMode)] = static_cast<double>(SkateMode::kSkateForward);
    (*r)[Col(logs::plan::kYawRate)] = 0.1;
  };
  Metrics m;
  HeadingMetrics(run.Build(), run.info, &m);
  EXPECT_NEAR(m.values.at("turn_radius"), radius, 0.01);
  // Straight: no turn radius.
  run.truth = [](double t, Row* r) { (*r)[Col(g::kP_IB_I, "", 0)] = 0.3 * t; };
  Metrics straight;
  HeadingMetrics(run.Build(), run.info, &straight);
  EXPECT_EQ(straight.values.count("turn_radius"), 0u);
}

// A stepping turn's torso path to 90°: the drift and sway, not the physics steps' vibration.
TEST(HeadingMetrics, StepTurnPathToNinetyDegrees) {
  SyntheticRun run;
  run.duration = 10.0;
  run.truth = [](double t, Row* r) {
    const double s = std::max(0.0, t - 1.0);
    (*r)[Col(g::kP_IB_I, "", 0)] = 0.05 * s + 5e-4 * std::sin(2 * kPi * 300.0 * t);
    test::SetYaw(r, g::kQ_IB, 0.3 * s);
  };
  run.plan = [](double t, Row* r) {
    (*r)[Col(logs::plan::kMode)] = static_cast<double>(SkateMode::kStand);
    (*r)[Col(logs::plan::kYawRate)] = t >= 1.0 ? 0.3 : 0.0;
  };
  Metrics m;
  HeadingMetrics(run.Build(), run.info, &m);
  // 90° after (pi/2) / 0.3 = 5.236 s of turning, 5 cm/s: 0.262 m (a 1.2 kHz sum of the
  // 0.5 mm vibration would add 3.1 m).
  EXPECT_NEAR(m.values.at("step_turn_path_length"), 0.05 * (kPi / 2) / 0.3, 0.006);
  // A turn short of 90°: not evaluable.
  run.duration = 5.0;
  Metrics short_turn;
  HeadingMetrics(run.Build(), run.info, &short_turn);
  EXPECT_EQ(short_turn.values.count("step_turn_path_length"), 0u);
}

TEST(SkateContactMetrics, RollingWithoutSlipAndClawsOnlyInPushes) {
  SyntheticRun run = Straight(0.5);
  run.info.wheel_radius = 0.04;
  const auto base = run.truth;
  run.truth = [base, &run](double t, Row* r) {
    base(t, r);
    for (const std::string& leg : run.info.legs) {
      (*r)[Col(g::kGlideFn, leg)] = 80.0;
      (*r)[Col(g::kWheelQd, leg)] = 0.5 / 0.04 * 1.05;  // the wheels turn 5 % too fast
    }
    (*r)[Col(g::kClawFn, "LH")] = t > 3.0 ? 10.0 : 0.0;  // a claw touches while gliding
  };
  Metrics m;
  SkateContactMetrics(run.Build(), run.info, &m);
  EXPECT_NEAR(m.values.at("front_wheel_contact"), 1.0, 1e-12);
  EXPECT_NEAR(m.values.at("wheel_speed_error"), 0.05, 1e-9);
  // One leg of four, half the window.
  EXPECT_NEAR(m.values.at("claw_contact_outside_push"), 0.125, 1e-3);
}

TEST(PushMetrics, AlternatingPushesBittenWithTheComShifted) {
  SyntheticRun run;
  // LH pushes in [2.0, 2.4) s, RH in [3.0, 3.4) s; the COM is 2 cm toward each before.
  auto pusher = [](double t) { return t >= 2.0 && t < 2.4 ? 2 : (t >= 3.0 && t < 3.4 ? 3 : -1); };
  // Skating until 3.5 s; then, asked to stand, both hind claws brake in [3.6, 4.0) s: a brake,
  // not two pushes.
  auto braking = [](double t) { return t >= 3.6 && t < 4.0; };
  run.plan = [pusher, braking, &run](double t, Row* r) {
    (*r)[Col(p::kMode)] =
        static_cast<double>(t < 3.5 ? SkateMode::kSkateForward : SkateMode::kStand);
    const int leg = pusher(t);
    if (leg >= 0) (*r)[Col(p::kPhase, run.info.legs[leg])] = static_cast<double>(LegPhase::kPush);
    for (int i : {2, 3}) {
      if (braking(t)) (*r)[Col(p::kPhase, run.info.legs[i])] = static_cast<double>(LegPhase::kPush);
    }
  };
  run.truth = [pusher, &run](double t, Row* r) {
    (*r)[Col(g::kP_ICom_I, "", 1)] = t < 2.5 ? 0.02 : -0.02;
    const int leg = pusher(t);
    if (leg >= 0) (*r)[Col(g::kClawFn, run.info.legs[leg])] = 50.0;
  };
  Metrics m;
  PushMetrics(run.Build(), run.info, &m);
  EXPECT_EQ(m.values.at("pushes"), 2);
  EXPECT_EQ(m.values.at("claw_bite_fraction"), 1.0);
  EXPECT_EQ(m.values.at("push_alternation"), 1.0);
  EXPECT_NEAR(m.values.at("com_shift_before_push"), 0.02, 1e-12);
}

// Skating at 0.5 m/s, asked to stand at 2 s, slowing at 0.5 m/s² to rest at 3 s: at rest
// once every 0.25 s window from then on moves less than 5 mm (0.02 m/s), 0.14 s before the
// truth's speed is zero; still moving at the end of the run, not stopped.
TEST(StopMetrics, SpeedTimeAndDistanceOfTheFirstStandAfterSkating) {
  for (const double decel : {0.5, 0.2}) {
    SyntheticRun run;
    run.plan = [](double t, Row* r) {
      (*r)[Col(p::kMode)] =
          static_cast<double>(t < 2.0 ? SkateMode::kSkateForward : SkateMode::kStand);
    };
    run.truth = [decel](double t, Row* r) {
      const double s = std::clamp(t - 2.0, 0.0, 0.5 / decel);  // s braking so far
      const double x = 0.5 * std::min(t, 2.0) + 0.5 * s - 0.5 * decel * s * s;
      (*r)[Col(g::kP_IB_I, "", 0)] = x;
      (*r)[Col(g::kP_IB_I, "", 2)] = 0.5;
      (*r)[Col(g::kV_IB_I, "", 0)] = t < 2.0 ? 0.5 : 0.5 - decel * s;
      (*r)[Col(g::kQ_IB, "", 0)] = 1.0;
    };
    Metrics m;
    StopMetrics(run.Build(), run.info, &m);
    EXPECT_NEAR(m.values.at("stop_speed"), 0.5, 1e-3);
    if (decel == 0.2) {  // rest at 4.5 s: after the run's 4 s
      EXPECT_EQ(m.values.count("stop_time"), 0u);
      EXPECT_EQ(m.values.count("stop_distance"), 0u);
      continue;
    }
    // x left to go at t: 0.25 (3 - t)²; the last window moving 5 mm starts at 3 - 0.1414.
    EXPECT_NEAR(m.values.at("stop_time"), 1.0 - 0.1414, 2e-3);
    EXPECT_NEAR(m.values.at("stop_distance"), 0.25 - 0.005, 1e-3);
  }
}

TEST(TrackingMetrics, PlanOffsetAndAPerfectEstimator) {
  SyntheticRun run = Straight(0.5);
  run.estimate = [](double t, Row* r) {
    (*r)[Col(e::kP_IB_I, "", 0)] = 0.5 * t;
    (*r)[Col(e::kP_IB_I, "", 2)] = 0.5;
    (*r)[Col(e::kV_IB_I, "", 0)] = 0.5;
  };
  run.plan = [](double t, Row* r) {
    (*r)[Col(p::kP_IB_C, "", 0)] = 0.5 * t;
    (*r)[Col(p::kP_IB_C, "", 1)] = 0.01;  // 1 cm to the left of the estimate
    (*r)[Col(p::kP_IB_C, "", 2)] = 0.5;
  };
  Metrics m;
  TrackingMetrics(run.Build(), run.info, &m);
  EXPECT_NEAR(m.values.at("lateral_tracking_rms"), 0.01, 1e-12);
  EXPECT_NEAR(m.values.at("height_tracking_rms"), 0.0, 1e-12);
  EXPECT_NEAR(m.values.at("estimator_lateral_velocity_rms"), 0.0, 1e-12);
  EXPECT_NEAR(m.values.at("estimator_roll_pitch_rms"), 0.0, 1e-12);
}

TEST(WalkingMetrics, SpeedErrorAgainstTheCommand) {
  SyntheticRun run = Straight(0.25);
  run.plan = [](double, Row* r) { (*r)[Col(p::kVForward)] = 0.3; };
  Metrics m;
  WalkingMetrics(run.Build(), run.info, &m);
  EXPECT_NEAR(m.values.at("commanded_speed"), 0.3, 1e-12);
  EXPECT_NEAR(m.values.at("speed_error"), (0.3 - 0.25) / 0.3, 1e-3);
  EXPECT_EQ(m.values.at("three_foot_support_rows"), 0.0);  // no contact points given
}

TEST(WorkByPhase, SplitsByThePhaseOfTheJointsLeg) {
  SyntheticRun run;
  run.plan = [](double, Row* r) {
    (*r)[Col(p::kPhase, "LH")] = static_cast<double>(LegPhase::kPush);
    (*r)[Col(p::kPhase, "RH")] = static_cast<double>(LegPhase::kSwing);
  };
  run.truth = [&run](double, Row* r) {  // 1 W per joint, and one joint working backwards
    for (const std::string& j : run.info.joints) {
      (*r)[Col(g::kTauApplied, j)] = 1.0;
      (*r)[Col(g::kQd, j)] = j == "LF_HAA" ? -1.0 : 1.0;
    }
  };
  Metrics m;
  WorkByPhase(run.Build(), run.info, &m);
  const double window = 2.0 - 1.0 / 1200;                      // rows after the window's first
  EXPECT_NEAR(m.values.at("work_glide"), 5.0 * window, 1e-2);  // LF (2 of 3 positive) + RF
  EXPECT_NEAR(m.values.at("work_push"), 3.0 * window, 1e-2);
  EXPECT_NEAR(m.values.at("work_swing"), 3.0 * window, 1e-2);
}

TEST(SummaryFigures, TakeTheProcessesSummaries) {
  SyntheticRun run;
  RunLogs logs = run.Build();
  logs.host.compute_p50_us = 12.5;
  logs.sim.real_time_factor = 3.5;
  logs.sim.velocity_clamp_never_bound = false;
  logs.sim.ground_truth_readers = -1;  // not measured: the figure is absent
  Metrics m;
  SummaryFigures(logs, &m);
  EXPECT_EQ(m.values.at("loop_compute_p50_us"), 12.5);
  EXPECT_EQ(m.values.at("real_time_factor"), 3.5);
  EXPECT_EQ(m.values.at("velocity_clamp_bound"), 1.0);
  EXPECT_EQ(m.values.count("ground_truth_readers"), 0u);
  EXPECT_EQ(m.values.at("wheel_encoders"), 0.0);
  logs.sim.wheel_encoders = true;
  SummaryFigures(logs, &m);
  EXPECT_EQ(m.values.at("wheel_encoders"), 1.0);
}

TEST(CheckCriteria, BoundsAndACriterionThatCannotBeEvaluated) {
  Metrics m;
  m.values["roll_pitch"] = 0.31;
  m.values["mean_speed"] = 0.35;
  const std::vector<Criterion> criteria = {
      {"max_roll_pitch", 0.25, 7}, {"min_mean_speed", 0.30, 8}, {"max_ground_truth_readers", 0, 9}};
  const auto failures = CheckCriteria(criteria, m, "s.xml");
  ASSERT_EQ(failures.size(), 2u);
  EXPECT_EQ(failures[0].text, "max_roll_pitch (0.31 > 0.25)");
  EXPECT_EQ(failures[1].criterion, "max_ground_truth_readers");
  EXPECT_NE(failures[1].text.find("cannot be evaluated"), std::string::npos);
  EXPECT_THROW(CheckCriteria({{"roll_pitch", 1, 3}}, m, "s.xml"), std::invalid_argument);
}

TEST(CheckCriteria, ABoundForRunsWithoutWheelEncoders) {
  Metrics m;
  m.values["estimator_glide_velocity_rms"] = 0.08;
  const std::vector<Criterion> criteria = {{"max_estimator_glide_velocity_rms", 0.05, 4, 0.10}};
  m.values["wheel_encoders"] = 1;
  auto failures = CheckCriteria(criteria, m, "s.xml");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].text, "max_estimator_glide_velocity_rms (0.08 > 0.05)");
  m.values["wheel_encoders"] = 0;
  EXPECT_TRUE(CheckCriteria(criteria, m, "s.xml").empty());
  m.values["estimator_glide_velocity_rms"] = 0.11;
  failures = CheckCriteria(criteria, m, "s.xml");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].text,
            "max_estimator_glide_velocity_rms (0.11 > 0.1, without wheel encoders)");
  // A run that does not say which sensors it had cannot be judged by such a criterion.
  m.values.erase("wheel_encoders");
  failures = CheckCriteria(criteria, m, "s.xml");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_NE(failures[0].text.find("cannot be evaluated"), std::string::npos);
}

TEST(CriteriaTable, TheShippedTableLoads) {
  const auto rows = LoadCriteriaTable(std::string(SKATE_SOURCE_DIR) + "/configs/pass_criteria.csv");
  EXPECT_GE(rows.size(), 10u);
  for (const CriteriaTableRow& r : rows) EXPECT_FALSE(r.meaning.empty()) << r.criterion;
}

// MetricNames() (what `skate check` holds a scenario's criteria against) is the set of keys the
// metric functions write: every key is a literal values["name"] in evaluation/src.
TEST(MetricNames, AreExactlyTheKeysTheMetricFunctionsWrite) {
  std::set<std::string> written;
  const std::regex key(R"re(values\["([a-z0-9_]+)"\])re");
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(SKATE_SOURCE_DIR) +
                                                                     "/evaluation/src")) {
    if (e.path().extension() != ".cc") continue;
    std::ifstream in(e.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::sregex_iterator m(text.begin(), text.end(), key), end; m != end; ++m) {
      written.insert((*m)[1].str());
    }
  }
  const std::vector<std::string>& names = MetricNames();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), written);
  EXPECT_GE(written.size(), 40u);
}

TEST(MetricNames, ACriterionNamingNoMetricIsFoundWithItsLine) {
  std::vector<Criterion> criteria(3);
  criteria[0].name = "max_roll_pitch";
  criteria[0].line = 4;
  criteria[1].name = "max_rol_pitch";
  criteria[1].line = 5;
  criteria[2].name = "roll_pitch";
  criteria[2].line = 6;
  const std::vector<std::string> problems = CheckCriterionNames(criteria, "s.xml");
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].rfind("s.xml:5: criterion 'max_rol_pitch': no run has a figure", 0), 0u)
      << problems[0];
  EXPECT_EQ(problems[1].rfind("s.xml:6: criterion 'roll_pitch': expected min_", 0), 0u)
      << problems[1];
}

// Which criteria apply follows from what the skate declares, by one rule.
TEST(NotApplicable, FollowsFromTheSkatesDeclaredGeometry) {
  RunInfo wheels;  // one wheel or several (side by side, in a row), claws, gliding
  wheels.wheel_radius = 0.04;
  wheels.skating = true;
  wheels.has_claws = true;
  RunInfo blade = wheels;
  blade.wheel_radius = 0.0;
  RunInfo no_claw = wheels;
  no_claw.has_claws = false;
  RunInfo feet;
  feet.wheel_radius = 0.0;
  feet.skating = false;
  feet.has_claws = false;
  for (const std::string& c : MetricNames()) {
    EXPECT_EQ(NotApplicable("max_" + c, wheels), "") << c;  // a wheel skate: everything
  }
  EXPECT_EQ(NotApplicable("max_wheel_speed_error", blade), "the skate has no wheel");
  EXPECT_EQ(NotApplicable("min_claw_bite_fraction", blade), "");
  EXPECT_EQ(NotApplicable("min_claw_bite_fraction", no_claw), "the skate has no claw");
  EXPECT_EQ(NotApplicable("max_claw_contact_outside_push", no_claw), "the skate has no claw");
  EXPECT_EQ(NotApplicable("max_wheel_speed_error", no_claw), "");
  EXPECT_EQ(NotApplicable("min_front_wheel_contact", feet), "the skate does not glide");
  EXPECT_EQ(NotApplicable("min_push_alternation", feet), "the skate does not glide");
  EXPECT_EQ(NotApplicable("max_estimator_glide_velocity_rms", feet), "the skate does not glide");
  // What every robot has applies to every robot.
  for (const char* c : {"min_mean_speed", "max_roll_pitch", "max_cot", "min_com_support_margin",
                        "max_estimator_lateral_velocity_rms", "max_host_cot_error"}) {
    EXPECT_EQ(NotApplicable(c, feet), "") << c;
    EXPECT_EQ(NotApplicable(c, blade), "") << c;
  }
}

}  // namespace
}  // namespace skate::evaluation
