// The flight-mode control law and the allocation of a direct dipole. Truth sources:
//  - invariants: in a bdot mode the law asks for no torque and its dipole equals BdotCommand's on the
//    same readings (bdot.hpp, tested on its own against closed forms); after the switch to pd its
//    output equals that of a PD law freshly built at the switching sample's attitude (the "restart
//    as at t = 0" rule), sample for sample;
//  - a zero torque demand with a direct dipole is commanded as it is, with zero wheel torque and no
//    near-singular flag, even in a field with B_y = 0 where Eq. 24 itself is singular.
#include <gtest/gtest.h>

#include <array>
#include <memory>

#include "control/allocation/allocator.hpp"
#include "control/laws/bdot_law.hpp"
#include "control/laws/pd_attitude_law.hpp"
#include "control/modes/flight_modes.hpp"
#include "core/constants.hpp"

namespace magsim {
namespace {

constexpr double kPeriod = 0.5;
const std::array<PdGains, 3> kGains = {PdGains{0.001, 2000, 1}, PdGains{0.0015, 1100, 1}, PdGains{0.0015, 1100, 1}};

Measurement Sample(double rate_rad_s, const Eigen::Vector3d& b_T, const Eigen::Vector3d& attitude_rad) {
  Measurement m;
  m.w_BI_B_rad_s = Eigen::Vector3d(rate_rad_s, 0.0, 0.0);
  m.w_BO_B_rad_s = m.w_BI_B_rad_s;
  m.b_meas_B_T = b_T;
  m.B_used_B_T = b_T;
  m.attitude_est_rad = attitude_rad;
  return m;
}

TEST(FlightModesLaw, BdotAsksNoTorqueThenPdRestartsAtTheSwitch) {
  ModeSpec detumble;
  detumble.name = "detumble";
  detumble.law = &LawNamed("bdot");
  detumble.exit.emplace();
  detumble.exit->rate_below_rad_s = 1.0 * kDegToRad;
  ModeSpec point;
  point.name = "point";
  point.law = &LawNamed("pd");
  RodSet rods;
  rods.max_dipole_Am2 = Eigen::Vector3d::Constant(30.0);
  const BdotParameters bdot{BdotVariant::kClassic, 1e4, kPeriod};
  for (bool on_measurement : {false, true}) {
    std::vector<std::unique_ptr<ControlLaw>> laws;
    laws.push_back(std::make_unique<BdotLaw>(bdot, rods));
    laws.push_back(std::make_unique<PdAttitudeLaw>(kGains, kPeriod, on_measurement, Eigen::Vector3d::Zero()));
    FlightModesLaw law(ModeSequencer({detumble, point}, kPeriod), std::move(laws), std::nullopt);
    const Eigen::Vector3d command(5.0 * kDegToRad, 0.0, -3.0 * kDegToRad);
    BdotState state;
    std::unique_ptr<PdAttitudeLaw> fresh;
    for (int j = 0; j < 40; ++j) {
      const double rate = j < 20 ? 2.0 * kDegToRad : 0.5 * kDegToRad;  // below the threshold from j = 20
      const Eigen::Vector3d b(2e-5 * std::cos(0.1 * j), 1e-5, 3e-5 * std::sin(0.1 * j));
      const Eigen::Vector3d attitude(0.01 * j, -0.02, 0.005 * j);
      const LawOutput out = law.Sample(Sample(rate, b, attitude), command, j * kPeriod);
      if (j < 20) {
        const BdotOutput expected = BdotCommand(bdot, b, state, rods);
        state = expected.next;
        EXPECT_EQ(out.T_c_B_Nm, Eigen::Vector3d::Zero()) << j;
        EXPECT_TRUE(out.has_direct_dipole);
        EXPECT_EQ(out.m_direct_B_Am2, expected.m_B_Am2) << j;
        if (j == 0) {
          EXPECT_EQ(out.m_direct_B_Am2, Eigen::Vector3d::Zero());  // no previous reading
        }
      } else {
        if (j == 20) fresh = std::make_unique<PdAttitudeLaw>(kGains, kPeriod, on_measurement, attitude);
        const LawOutput expected = fresh->Sample(Sample(rate, b, attitude), command, j * kPeriod);
        EXPECT_EQ(out.T_c_B_Nm, expected.T_c_B_Nm) << j;
        EXPECT_FALSE(out.has_direct_dipole);  // no unloading configured
      }
    }
    EXPECT_EQ(law.sequencer().active(), 1u);
  }
}

TEST(AllocateLawOutput, ADirectDipoleWithoutTorqueDemandIsCommandedAsItIs) {
  const auto eq24 = MakeAllocator(AllocationConfig{}, {true, false, true});
  LawOutput law;
  law.m_direct_B_Am2 = Eigen::Vector3d(3.0, 0.0, -7.0);
  law.has_direct_dipole = true;
  const AllocationResult a = AllocateLawOutput(*eq24, law, Eigen::Vector3d(2e-5, 0.0, 3e-5));  // B_y = 0
  EXPECT_EQ(a.m_B_Am2, law.m_direct_B_Am2);
  EXPECT_EQ(a.tau_wheel_Nm, 0.0);
  EXPECT_FALSE(a.near_singular);
}

}  // namespace
}  // namespace magsim
