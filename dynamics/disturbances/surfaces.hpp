#pragma once
/// The spacecraft's outer surface as flat facets, shared by the aerodynamic and the solar radiation
/// pressure torques (aerodynamic_torque.hpp, srp_torque.hpp). Each facet carries its own area,
/// outward normal, centre of pressure and surface coefficients; the torque about the centre of mass
/// is Σ r_cp × F over the facets.
///
/// Facets do not shadow each other (neither from the flow nor from the Sun): exact for a convex body
/// such as the box below, an approximation for panels or booms that can hide other facets.
/// The centre of pressure of a fully exposed flat facet is its centroid.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace magsim {

struct Facet {
  double area_m2{0.01};                     ///< A [m²], in (0, 100]
  Eigen::Vector3d normal_B{0.0, 0.0, 1.0};  ///< outward unit normal n̂, body axes [-]; |n̂| = 1 within 1e-6
  /// Centre of pressure relative to the centre of mass, body axes [m]; each component in [−100, 100].
  Eigen::Vector3d r_cp_B_m{0.0, 0.0, 0.0};
  double drag_coefficient{2.2};  ///< C_D [-], in [0, 4]; ~2.2 for a flat plate in free molecular flow
  double specular{0.0};          ///< ρ_s, the specularly reflected fraction of the light [-], in [0, 1]
  /// ρ_d, the diffusely (Lambert) reflected fraction [-], in [0, 1]; ρ_s + ρ_d ≤ 1, absorbed 1 − ρ_s − ρ_d.
  double diffuse{0.0};
  /// Throws InputError "<field>: <rule>" for a value outside its range or not finite.
  void Validate() const;
};

/// The surface coefficients a box gives all six of its faces.
struct SurfaceCoefficients {
  double drag_coefficient{2.2};  ///< C_D [-], in [0, 4]
  double specular{0.0};          ///< ρ_s [-], in [0, 1]
  double diffuse{0.0};           ///< ρ_d [-], in [0, 1]; ρ_s + ρ_d ≤ 1
  void Validate() const;         ///< as Facet::Validate for these fields
};

/// A box with edges along the body axes, dimensions (d_x, d_y, d_z), as six facets in the order
/// +x, −x, +y, −y, +z, −z: face ±k has area d_i d_j, normal ±k̂ and centre of pressure at its
/// centroid, ±(d_k/2) k̂ from the box's geometric centre, minus com_offset_B_m (the centre of mass
/// relative to the geometric centre). Throws InputError for dimensions outside (0, 10] m
/// ("dimensions_m: …"), a centre of mass outside the box ("com_offset_B_m: …") or bad coefficients.
std::array<Facet, 6> BoxFacets(const Eigen::Vector3d& dimensions_m, const Eigen::Vector3d& com_offset_B_m,
                               const SurfaceCoefficients& coefficients);

/// The facets grouped for the torque sums: each facet once, a facet whose normal is exactly the
/// negation of an earlier unpaired one's as that one's `back` (at most one of such a pair faces any
/// given direction, so one n̂·x̂ serves both). In the facets' order of their first member.
struct OppositeFacets {
  std::size_t front;  ///< index of the facet along +n̂
  std::size_t back;   ///< index of the facet along −n̂, or kNoFacet
};
inline constexpr std::size_t kNoFacet = static_cast<std::size_t>(-1);
std::vector<OppositeFacets> PairOppositeFacets(std::span<const Facet> facets);

/// Force and torque of a set of facets on the body, body axes: a signal of each surface-force stage.
struct SurfaceLoads {
  Eigen::Vector3d F_B_N{Eigen::Vector3d::Zero()};     ///< resultant force [N]
  Eigen::Vector3d tau_B_Nm{Eigen::Vector3d::Zero()};  ///< torque about the centre of mass [N·m]
};

}  // namespace magsim
