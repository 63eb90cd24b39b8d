#include "spacecraft_config.hpp"

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "core/input_error.hpp"
#include "dynamics/rigid_body.hpp"

namespace magsim {

void SpacecraftConfig::Validate(const schema::Checker& check) const {
  for (int i = 0; i < 3; ++i) {
    check.Require(inertia_kgm2[4 * i] > 0.0, "inertia_kgm2", "diagonal entries must be > 0");
    for (int j = 0; j < 3; ++j) {
      const double a = inertia_kgm2[3 * i + j], b = inertia_kgm2[3 * j + i];
      check.Require(std::fabs(a - b) <= 1e-12 * std::fabs(inertia_kgm2[0]), "inertia_kgm2", "must be symmetric");
    }
  }
  try {  // the plant's own check (symmetric positive definite), reported at the key
    RigidBodyPlant(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(inertia_kgm2.data()) * inertia_scale);
  } catch (const InputError& e) {
    const std::string what = e.what();
    check.Fail("inertia_kgm2", what.substr(what.find(": ") + 2));
  }
}

}  // namespace magsim
