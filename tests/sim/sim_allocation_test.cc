// The physics step allocates nothing once the contact set has been seen (Bullet's pools have
// grown): Simulator::Step with the drives, rolling resistance, contact read-out and ground
// truth, and SetCommand / FillSensorFrame at the control rate.

#include <gtest/gtest.h>

#include "../support/allocation_counter.h"
#include "sim_test_util.h"

namespace skate::sim {
namespace {

TEST(SimAllocation, StepAllocatesNothingInSteadyContact) {
  const test::TestRobot t =
      test::LoadTestRobot(test::SourcePath("configs/robots/anymal_b_wheels.xml"));
  Simulator sim(t.Description(), WorldDescription::Flat(), test::QuietOptions());
  const JointCommand command = test::StanceCommand(sim.model());
  sim.SetCommand(command);
  SensorFrame frame;
  frame.SizeFor(sim.num_joints());
  for (int i = 0; i < 1200; ++i) sim.Step();  // warm up Bullet's pools
  std::int64_t allocations = 0;
  {
    const skate::test::AllocationCounter counter;
    for (int i = 0; i < 1200; ++i) {
      if (i % 3 == 0) {
        sim.SetCommand(command);
        sim.FillSensorFrame(i / 3, &frame);
      }
      sim.Step();
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace skate::sim
