#pragma once
/// Keys `spacecraft.surfaces` and `spacecraft.box`: the outer surface the aerodynamic and the solar
/// radiation pressure stages act on (surfaces.hpp). Either a list of flat facets or a box along the
/// body axes (BoxFacets: six facets), or neither (then no surface-force stage may be switched on).
/// The ranges are the facet model's own (Facet::Validate, BoxFacets); a broken rule is reported at
/// the key that breaks it.
#include <array>
#include <optional>
#include <vector>

#include "core/schema.hpp"
#include "core/units.hpp"
#include "dynamics/disturbances/surfaces.hpp"

namespace magsim {

/// One entry of `spacecraft.surfaces`.
struct FacetConfig {
  double area_m2{0.01};                      ///< A [m²]
  std::array<double, 3> normal_B{0, 0, 1};   ///< outward unit normal, body axes [-]
  std::array<double, 3> cp_B_m{0, 0, 0};     ///< centre of pressure relative to the centre of mass, body axes [m]
  double cd{2.2};                            ///< drag coefficient C_D [-]
  double specular{0.0};                      ///< ρ_s [-]
  double diffuse{0.0};                       ///< ρ_d [-]

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Number("area_m2", area_m2).Unit(units::kSquareMetres).In(Range::LeftOpen(0, 100)).Required().Doc("facet area A"));
    v(Vector3("normal_B", normal_B).In(Range::Closed(-1, 1)).Required()
          .Doc("outward unit normal n̂ in body axes (|n̂| = 1 within 1e-6)"));
    v(Vector3("cp_B_m", cp_B_m).Unit(units::kMetres).In(Range::Closed(-100, 100)).Required()
          .Doc("centre of pressure relative to the centre of mass, body axes (a flat facet's centroid)"));
    v(Number("cd", cd).In(Range::Closed(0, 4)).Doc("drag coefficient C_D (free molecular flow: ~2.2)"));
    v(Number("specular", specular).In(Range::Closed(0, 1)).Doc("specularly reflected fraction ρ_s of the light"));
    v(Number("diffuse", diffuse).In(Range::Closed(0, 1))
          .Doc("diffusely reflected fraction ρ_d; specular + diffuse ≤ 1 (the rest is absorbed)"));
  }
  Facet ToFacet() const;
  /// Facet::Validate at this entry's keys (normal not unit, specular + diffuse > 1, …).
  void Validate(const schema::Checker& check) const;
};

/// `spacecraft.box`: a box with edges along the body axes.
struct BoxConfig {
  std::array<double, 3> dimensions_m{0.1, 0.1, 0.1};  ///< edges d_x, d_y, d_z [m]
  std::array<double, 3> com_offset_B_m{0, 0, 0};      ///< centre of mass relative to the geometric centre [m]
  double cd{2.2};                                     ///< C_D of every face [-]
  double specular{0.0};                               ///< ρ_s of every face [-]
  double diffuse{0.0};                                ///< ρ_d of every face [-]

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Vector3("dimensions_m", dimensions_m).Unit(units::kMetres).In(Range::LeftOpen(0, 10)).Required()
          .Doc("edges d_x, d_y, d_z (3U CubeSat: [0.1, 0.1, 0.34]; a 60 kg microsatellite: ~[0.6, 0.6, 0.6])"));
    v(Vector3("com_offset_B_m", com_offset_B_m).Unit(units::kMetres).In(Range::Closed(-5, 5))
          .Doc("centre of mass relative to the box's geometric centre (inside the box); the lever of the surface torques"));
    v(Number("cd", cd).In(Range::Closed(0, 4)).Doc("drag coefficient C_D of every face"));
    v(Number("specular", specular).In(Range::Closed(0, 1)).Doc("specular fraction ρ_s of every face"));
    v(Number("diffuse", diffuse).In(Range::Closed(0, 1)).Doc("diffuse fraction ρ_d of every face; specular + diffuse ≤ 1"));
  }
  /// BoxFacets of these values (+x, −x, +y, −y, +z, −z).
  std::array<Facet, 6> Facets() const;
  /// BoxFacets' rules at the keys (centre of mass outside the box, specular + diffuse > 1).
  void Validate(const schema::Checker& check) const;
};

/// The two keys of `spacecraft` that describe the outer surface.
struct SurfacesConfig {
  std::vector<FacetConfig> surfaces;
  bool surfaces_given{false};
  std::optional<BoxConfig> box;

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(List("surfaces", surfaces).Given(&surfaces_given)
          .Doc("the outer surface as flat facets {area_m2, normal_B, cp_B_m, cd, specular, diffuse} "
               "(aerodynamic and solar radiation torques); or give box"));
    v(OptionalSection("box", box).Doc("the outer surface as a box along the body axes (six facets); or give surfaces"));
  }
  bool HasFacets() const { return !surfaces.empty() || box.has_value(); }
  /// The facets of `surfaces` or of `box` (empty without either).
  std::vector<Facet> Facets() const;
  /// Not both surfaces and box.
  void Validate(const schema::Checker& check) const;
};

}  // namespace magsim
