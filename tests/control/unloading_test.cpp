// Truth sources: the vector identity (a × b) × b = b (a·b) − a |b|², which gives the unloading
// torque m_u × b = −k_u (Δh − b̂(b̂·Δh)); checked over 10⁴ random fields (fixed seed) for the sign
// (the y torque opposes h_w − h*), the magnitude k_u |Δh| (1 − b̂_y²), and m_u,y = 0 exactly.
#include "control/unloading.hpp"

#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace magsim {
namespace {

TEST(control_unloading, TorqueOpposesMomentumErrorPerpendicularToField) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> field(-50e-6, 50e-6), momentum(-2.0, 2.0);
  const UnloadingParameters p{1e-3, 0.5};
  for (int trial = 0; trial < 10000; ++trial) {
    const Eigen::Vector3d b(field(rng), field(rng), field(rng));
    const double h_w = momentum(rng);
    const Eigen::Vector3d m = UnloadingDipole_B_Am2(p, h_w, b);
    EXPECT_EQ(m.y(), 0.0);
    const Eigen::Vector3d torque = m.cross(b);
    const Eigen::Vector3d dh(0.0, h_w - p.target_momentum_Nms, 0.0);
    const Eigen::Vector3d b_hat = b.normalized();
    const Eigen::Vector3d expected = -p.gain_per_s * (dh - b_hat * b_hat.dot(dh));
    EXPECT_LE((torque - expected).norm(), 1e-12 * p.gain_per_s * 2.5);
    const double by2 = b_hat.y() * b_hat.y();
    EXPECT_NEAR(torque.y(), -p.gain_per_s * dh.y() * (1.0 - by2), 1e-15);
  }
  EXPECT_EQ(UnloadingDipole_B_Am2(p, 3.0, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace magsim
