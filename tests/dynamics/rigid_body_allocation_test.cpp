// RigidBodyPlant::Step runs ~72 000 times per simulated maneuver and must not touch the heap.
// Truth source: a counting replacement of the global operator new (this test is its own executable so
// the replacement affects nothing else). Eigen fixed-size types never allocate; odeint with a
// std::array state keeps its stage buffers on the stack — this test pins both.

#include <gtest/gtest.h>

#include "dynamics/rigid_body.hpp"

#include "allocation_counter.hpp"

namespace magsim {
namespace {

TEST(dynamics_rigid_body_allocation, StepDoesNotAllocate) {
  const RigidBodyPlant plant(Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal());
  RigidBodyState s;
  s.w_BI_B_rad_s = Eigen::Vector3d(0.01, -0.02, 0.03);
  s.wheel_momentum_Nms = 0.1;
  const long before = testing::Allocations();
  for (int k = 0; k < 1000; ++k) s = plant.Step(s, Eigen::Vector3d(1e-5, 0.0, -1e-5), 1e-4, 0.1);
  const long after = testing::Allocations();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(s.w_BI_B_rad_s.allFinite());
}

}  // namespace
}  // namespace magsim
