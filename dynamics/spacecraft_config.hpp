#pragma once
/// Section `spacecraft`: mass properties and the initial state of every loop's body (attitude and
/// rate relative to the orbital frame O at the epoch; docs/conventions.md "Closed loop").
#include <array>

#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

struct SpacecraftConfig {
  std::array<double, 9> inertia_kgm2{30, 0, 0, 0, 40, 0, 0, 0, 20};  ///< row-major, symmetric positive definite [kg·m²]
  double inertia_scale{1.0};            ///< multiplies inertia_kgm2 (Monte Carlo mass-property dispersion) [-]
  std::array<double, 3> initial_attitude_rad{0, 0, 0};  ///< roll, pitch, yaw of B relative to O [rad]
  std::array<double, 3> initial_rate_rad_s{0, 0, 0};    ///< w_BO_B [rad/s]
  double initial_wheel_momentum_Nms{0.0};               ///< [N·m·s]

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Matrix3("inertia_kgm2", inertia_kgm2).Unit(units::kKilogramSquareMetres).In(Range::Finite())
          .Doc("inertia about the centre of mass in body axes; symmetric positive definite"));
    v(Number("inertia_scale", inertia_scale).In(Range::LeftOpen(0, 1000)).Doc("multiplies the inertia (Monte Carlo dispersions)"));
    v(Vector3("initial_attitude_deg", initial_attitude_rad).Unit(units::kDegrees).In(Range::Finite())
          .Doc("roll, pitch, yaw of B relative to O at the epoch"));
    v(Vector3("initial_rate_deg_s", initial_rate_rad_s).Unit(units::kDegreesPerSecond).In(Range::Finite())
          .Doc("w_BO_B at the epoch; zero = rotating with the orbital frame"));
    v(Number("initial_wheel_momentum_Nms", initial_wheel_momentum_Nms).Unit(units::kNewtonMetreSeconds)
          .In(Range::Finite()).Doc("wheel momentum h_w at the epoch"));
  }
  /// Positive diagonal, symmetric to 1e-12 relative, positive definite after scaling (the plant's check).
  void Validate(const schema::Checker& check) const;
};

}  // namespace magsim
