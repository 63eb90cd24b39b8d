#include "dynamics/disturbances/surfaces.hpp"

#include <cmath>
#include <string>

#include "core/input_error.hpp"

namespace magsim {
namespace {

[[noreturn]] void Reject(const std::string& field, const std::string& rule) { throw InputError(field + ": " + rule); }

// The three coefficients' rules, shared by Facet and SurfaceCoefficients.
void CheckCoefficients(double drag_coefficient, double specular, double diffuse) {
  if (!(drag_coefficient >= 0.0 && drag_coefficient <= 4.0)) Reject("drag_coefficient", "must be in [0, 4]");
  if (!(specular >= 0.0 && specular <= 1.0)) Reject("specular", "must be in [0, 1]");
  if (!(diffuse >= 0.0 && diffuse <= 1.0)) Reject("diffuse", "must be in [0, 1]");
  if (specular + diffuse > 1.0) Reject("diffuse", "specular + diffuse must not exceed 1 (the rest is absorbed)");
}

}  // namespace

void Facet::Validate() const {
  if (!(area_m2 > 0.0 && area_m2 <= 100.0)) Reject("area_m2", "must be in (0, 100] m²");
  if (!normal_B.allFinite() || !(std::fabs(normal_B.norm() - 1.0) <= 1e-6)) {
    Reject("normal_B", "must be a unit vector (|n| = 1 within 1e-6)");
  }
  if (!r_cp_B_m.allFinite() || r_cp_B_m.cwiseAbs().maxCoeff() > 100.0) {
    Reject("r_cp_B_m", "each component must be finite and within ±100 m");
  }
  CheckCoefficients(drag_coefficient, specular, diffuse);
}

void SurfaceCoefficients::Validate() const { CheckCoefficients(drag_coefficient, specular, diffuse); }

std::array<Facet, 6> BoxFacets(const Eigen::Vector3d& dimensions_m, const Eigen::Vector3d& com_offset_B_m,
                               const SurfaceCoefficients& coefficients) {
  if (!dimensions_m.allFinite() || !(dimensions_m.minCoeff() > 0.0) || dimensions_m.maxCoeff() > 10.0) {
    Reject("dimensions_m", "each edge must be in (0, 10] m");
  }
  if (!com_offset_B_m.allFinite() || !((2.0 * com_offset_B_m.cwiseAbs() - dimensions_m).maxCoeff() < 0.0)) {
    Reject("com_offset_B_m", "the centre of mass must lie inside the box (|offset_k| < d_k / 2 on each axis)");
  }
  coefficients.Validate();
  std::array<Facet, 6> facets;
  for (int axis = 0; axis < 3; ++axis) {
    const double area_m2 = dimensions_m[(axis + 1) % 3] * dimensions_m[(axis + 2) % 3];
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0;
      Facet& f = facets[2 * axis + side];
      f.area_m2 = area_m2;
      f.normal_B = sign * Eigen::Vector3d::Unit(axis);
      f.r_cp_B_m = 0.5 * dimensions_m[axis] * f.normal_B - com_offset_B_m;
      f.drag_coefficient = coefficients.drag_coefficient;
      f.specular = coefficients.specular;
      f.diffuse = coefficients.diffuse;
    }
  }
  return facets;
}

std::vector<OppositeFacets> PairOppositeFacets(std::span<const Facet> facets) {
  std::vector<OppositeFacets> groups;
  std::vector<bool> taken(facets.size(), false);
  for (std::size_t i = 0; i < facets.size(); ++i) {
    if (taken[i]) continue;
    OppositeFacets g{i, kNoFacet};
    for (std::size_t j = i + 1; j < facets.size() && g.back == kNoFacet; ++j) {
      if (!taken[j] && facets[j].normal_B == -facets[i].normal_B) {
        g.back = j;
        taken[j] = true;
      }
    }
    groups.push_back(g);
  }
  return groups;
}

}  // namespace magsim
