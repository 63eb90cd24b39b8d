#include "dynamics/disturbances/surfaces_config.hpp"

#include <string>

#include "core/input_error.hpp"

namespace magsim {
namespace {

Eigen::Vector3d Vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// Runs one of the facet model's own checks ("<field>: <rule>", surfaces.cpp) and reports a broken
// rule at the key the user wrote: the model's field names where the keys are shorter.
template <class Check>
void ReportAtKey(const schema::Checker& check, Check&& model_check) {
  try {
    model_check();
  } catch (const InputError& e) {
    const std::string what = e.what();
    const std::size_t colon = what.find(": ");
    std::string key = what.substr(0, colon);
    if (key == "r_cp_B_m") key = "cp_B_m";
    if (key == "drag_coefficient") key = "cd";
    check.Fail(key, colon == std::string::npos ? what : what.substr(colon + 2));
  }
}

}  // namespace

Facet FacetConfig::ToFacet() const {
  Facet f;
  f.area_m2 = area_m2;
  f.normal_B = Vec(normal_B);
  f.r_cp_B_m = Vec(cp_B_m);
  f.drag_coefficient = cd;
  f.specular = specular;
  f.diffuse = diffuse;
  return f;
}

void FacetConfig::Validate(const schema::Checker& check) const {
  ReportAtKey(check, [&] { ToFacet().Validate(); });
}

std::array<Facet, 6> BoxConfig::Facets() const {
  return BoxFacets(Vec(dimensions_m), Vec(com_offset_B_m), SurfaceCoefficients{cd, specular, diffuse});
}

void BoxConfig::Validate(const schema::Checker& check) const {
  ReportAtKey(check, [&] { Facets(); });
}

std::vector<Facet> SurfacesConfig::Facets() const {
  std::vector<Facet> facets;
  for (const FacetConfig& f : surfaces) facets.push_back(f.ToFacet());
  if (box) {
    const std::array<Facet, 6> six = box->Facets();
    facets.assign(six.begin(), six.end());
  }
  return facets;
}

void SurfacesConfig::Validate(const schema::Checker& check) const {
  check.Require(surfaces.empty() || !box, "box", "give spacecraft.surfaces or spacecraft.box, not both");
}

}  // namespace magsim
