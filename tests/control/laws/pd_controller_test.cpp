// Truth sources: the control law T = P [e + D N (e − x)] evaluated by hand; the continuous filter
// ẋ = N (e − x) solved in closed form for piecewise-constant e (x(t) = e + (x0 − e) exp(−N t)); the
// step response of C(s) = P [1 + D N s/(s + N)], P e0 (1 + D N exp(−N t)), sampled.
#include "control/laws/pd_controller.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/input_error.hpp"
#include "tests/control/laws/paper_gains.hpp"

namespace magsim {
namespace {

constexpr double kTs_s = 0.1;
// Closed forms vs a handful of flops on O(1e-3) values: relative round-off a few ulp.
constexpr double kTolRelative = 1e-13;

TEST(control_pd_controller, OutputFollowsLawPerAxis) {
  const DiscretePdController pd(kPaperGains, kTs_s);
  PdState x;
  x.filter_rad = Eigen::Vector3d(1e-4, -2e-4, 0.0);
  const Eigen::Vector3d e(1e-3, 2e-3, -3e-3);
  const Eigen::Vector3d T = pd.Output(e, x);
  for (int i = 0; i < 3; ++i) {
    const PdGains& g = kPaperGains[static_cast<std::size_t>(i)];
    const double expected = g.P * (e[i] + g.D_s * g.N_rad_s * (e[i] - x.filter_rad[i]));
    EXPECT_NEAR(T[i], expected, kTolRelative * std::fabs(expected)) << "axis " << i;
  }
  // Axis independence: an error on roll only produces roll torque.
  const Eigen::Vector3d roll_only = pd.Output(Eigen::Vector3d(1e-3, 0, 0), PdState{});
  EXPECT_EQ(roll_only.y(), 0.0);
  EXPECT_EQ(roll_only.z(), 0.0);
}

TEST(control_pd_controller, FilterUpdateIsExactZohDiscretisation) {
  const std::array<PdGains, 3> gains{{{1.0, 1.0, 0.5}, {1.0, 1.0, 1.0}, {1.0, 1.0, 3.0}}};
  const DiscretePdController pd(gains, kTs_s);
  PdState x;
  x.filter_rad = Eigen::Vector3d(0.2, -0.1, 0.05);
  const Eigen::Vector3d e(1.0, 0.5, -0.3);
  const PdState next = pd.Update(e, x);
  for (int i = 0; i < 3; ++i) {
    const double N = gains[static_cast<std::size_t>(i)].N_rad_s;
    const double expected = e[i] + (x.filter_rad[i] - e[i]) * std::exp(-N * kTs_s);
    EXPECT_NEAR(next.filter_rad[i], expected, 1e-15) << "axis " << i;
  }
}

TEST(control_pd_controller, SampledStepResponseMatchesTransferFunctionWithDerivativeKick) {
  // e = e0 for t ≥ 0 with x(0) = 0: the continuous C(s) gives T(t) = P e0 (1 + D N exp(−N t)), and
  // the exact ZOH filter reproduces it at every sample. T(0) = P e0 (1 + D N) is the derivative kick.
  const DiscretePdController pd(kPaperGains, kTs_s);
  const Eigen::Vector3d e0(5e-3, 0.0, 0.0);
  PdState x;
  const PdGains& g = kPaperGains[0];
  EXPECT_NEAR(pd.Output(e0, x).x(), g.P * e0.x() * (1.0 + g.D_s * g.N_rad_s), kTolRelative * g.P * e0.x() * 2001.0);
  for (int k = 0; k <= 200; ++k) {
    const double t_s = k * kTs_s;
    const double expected = g.P * e0.x() * (1.0 + g.D_s * g.N_rad_s * std::exp(-g.N_rad_s * t_s));
    ASSERT_NEAR(pd.Output(e0, x).x(), expected, 1e-12 * std::fabs(expected)) << "k = " << k;
    x = pd.Update(e0, x);
  }
  // Long after the step only the proportional part remains. The filter converges to e0 within a few
  // ulp, and D N = 2000 amplifies that residue: tolerance 4 eps · D N · P e0.
  for (int k = 0; k < 1000; ++k) x = pd.Update(e0, x);
  EXPECT_NEAR(pd.Output(e0, x).x(), g.P * e0.x(),
              4.0 * std::numeric_limits<double>::epsilon() * g.D_s * g.N_rad_s * g.P * e0.x());
}

TEST(control_pd_controller, RejectsInvalidGainsAndPeriod) {
  EXPECT_THROW(DiscretePdController(kPaperGains, 0.0), InputError);
  EXPECT_THROW(DiscretePdController(kPaperGains, std::nan("")), InputError);
  auto bad = kPaperGains;
  bad[1].N_rad_s = 0.0;
  EXPECT_THROW(DiscretePdController(bad, kTs_s), InputError);
  bad = kPaperGains;
  bad[2].P = -1.0;
  EXPECT_THROW(DiscretePdController(bad, kTs_s), InputError);
  bad = kPaperGains;
  bad[0].D_s = -1.0;
  EXPECT_THROW(DiscretePdController(bad, kTs_s), InputError);
}

}  // namespace
}  // namespace magsim
