// Truth sources: the box's closed-form geometry (face areas d_i d_j, outward normals ±k̂, centroids
// at ±d_k/2 k̂ from the geometric centre) and the documented validation rules.
#include <string>

#include <gtest/gtest.h>

#include "dynamics/disturbances/surfaces.hpp"
#include "input_error_message.hpp"

namespace magsim {
namespace {

TEST(disturbances_surfaces, BoxFacetsHaveTheBoxAreasNormalsAndCentroids) {
  const Eigen::Vector3d d_m(0.1, 0.2, 0.34), offset_m(0.01, -0.02, 0.05);
  SurfaceCoefficients coefficients;
  coefficients.drag_coefficient = 2.3;
  coefficients.specular = 0.2;
  coefficients.diffuse = 0.3;
  const std::array<Facet, 6> facets = BoxFacets(d_m, offset_m, coefficients);
  double total_area_m2 = 0.0;
  Eigen::Vector3d area_weighted_normal = Eigen::Vector3d::Zero();
  for (int k = 0; k < 6; ++k) {
    const Facet& f = facets[k];
    const int axis = k / 2;
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    EXPECT_EQ(f.normal_B, sign * Eigen::Vector3d::Unit(axis)) << k;
    EXPECT_DOUBLE_EQ(f.area_m2, d_m[(axis + 1) % 3] * d_m[(axis + 2) % 3]) << k;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    centroid[axis] = sign * 0.5 * d_m[axis];
    EXPECT_LT((f.r_cp_B_m - (centroid - offset_m)).norm(), 1e-16) << k;
    EXPECT_EQ(f.drag_coefficient, 2.3);
    EXPECT_EQ(f.specular, 0.2);
    EXPECT_EQ(f.diffuse, 0.3);
    EXPECT_NO_THROW(f.Validate());
    total_area_m2 += f.area_m2;
    area_weighted_normal += f.area_m2 * f.normal_B;
  }
  EXPECT_NEAR(total_area_m2, 2.0 * (0.1 * 0.2 + 0.2 * 0.34 + 0.34 * 0.1), 1e-15);
  EXPECT_LT(area_weighted_normal.norm(), 1e-16);  // a closed surface: Σ A n̂ = 0
}

std::string MessageOf(const Facet& f) {
  return magsim_test::InputErrorMessage([&] { f.Validate(); });
}

TEST(disturbances_surfaces, FacetValidateNamesTheFieldAndTheRule) {
  const Facet good;
  EXPECT_EQ(MessageOf(good), "");
  Facet f = good;
  f.area_m2 = 0.0;
  EXPECT_EQ(MessageOf(f), "area_m2: must be in (0, 100] m²");
  f = good;
  f.normal_B = Eigen::Vector3d(0.0, 0.6, 0.6);
  EXPECT_EQ(MessageOf(f), "normal_B: must be a unit vector (|n| = 1 within 1e-6)");
  f.normal_B = Eigen::Vector3d(0.0, std::nan(""), 1.0);
  EXPECT_EQ(MessageOf(f), "normal_B: must be a unit vector (|n| = 1 within 1e-6)");
  f = good;
  f.r_cp_B_m = Eigen::Vector3d(0.0, 0.0, 101.0);
  EXPECT_EQ(MessageOf(f), "r_cp_B_m: each component must be finite and within ±100 m");
  f = good;
  f.drag_coefficient = -0.1;
  EXPECT_EQ(MessageOf(f), "drag_coefficient: must be in [0, 4]");
  f = good;
  f.specular = 1.5;
  EXPECT_EQ(MessageOf(f), "specular: must be in [0, 1]");
  f = good;
  f.specular = 0.6;
  f.diffuse = 0.5;
  EXPECT_EQ(MessageOf(f), "diffuse: specular + diffuse must not exceed 1 (the rest is absorbed)");
}

std::string BoxMessage(const Eigen::Vector3d& d_m, const Eigen::Vector3d& offset_m, const SurfaceCoefficients& c = {}) {
  return magsim_test::InputErrorMessage([&] { BoxFacets(d_m, offset_m, c); });
}

TEST(disturbances_surfaces, BoxFacetsRejectsBadDimensionsAnOutsideCentreOfMassAndBadCoefficients) {
  EXPECT_EQ(BoxMessage({0.1, 0.1, 0.34}, {0.0, 0.0, 0.16}), "");
  EXPECT_EQ(BoxMessage({0.1, 0.0, 0.34}, {0.0, 0.0, 0.0}), "dimensions_m: each edge must be in (0, 10] m");
  EXPECT_EQ(BoxMessage({0.1, 11.0, 0.34}, {0.0, 0.0, 0.0}), "dimensions_m: each edge must be in (0, 10] m");
  EXPECT_EQ(BoxMessage({0.1, 0.1, 0.34}, {0.0, 0.0, 0.17}),
            "com_offset_B_m: the centre of mass must lie inside the box (|offset_k| < d_k / 2 on each axis)");
  SurfaceCoefficients bad;
  bad.diffuse = -0.2;
  EXPECT_EQ(BoxMessage({0.1, 0.1, 0.34}, {0.0, 0.0, 0.0}, bad), "diffuse: must be in [0, 1]");
}

}  // namespace
}  // namespace magsim
