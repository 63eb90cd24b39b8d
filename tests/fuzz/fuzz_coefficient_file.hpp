#pragma once
/// The body shared by fuzz_shc and fuzz_cof: read the bytes as a coefficient file, then evaluate the
/// field where a user could (both ends of the validity window and its middle; the poles, the
/// equator, 0 and 1000 km altitude). Every accepted file must give finite B at every such point:
/// the readers bound the coefficient magnitudes (README "Guarantees").
#include <cmath>
#include <memory>
#include <sstream>

#include "fieldmodels/coefficient_files.hpp"
#include "fieldmodels/field_model.hpp"
#include "fieldmodels/frames.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace magsim_fuzz {

template <class Reader>
void FuzzCoefficientFile(const std::uint8_t* data, std::size_t size, Reader read) {
  std::istringstream in(Text(data, size));
  std::shared_ptr<const magsim::CoefficientModel> model;
  try {
    model = std::make_shared<const magsim::CoefficientModel>(read(in));
  } catch (const magsim::InputError&) {
    return;
  }
  MAGSIM_FUZZ_CHECK(model->max_degree() >= 1);
  MAGSIM_FUZZ_CHECK(std::isfinite(model->valid_from_year()) && std::isfinite(model->valid_to_year()));
  MAGSIM_FUZZ_CHECK(model->valid_from_year() <= model->valid_to_year());
  magsim::GeomagneticField field(model, magsim::FieldKind::kReference);
  const double years[] = {model->valid_from_year(), 0.5 * (model->valid_from_year() + model->valid_to_year()),
                          model->valid_to_year()};
  for (double year : years) {
    try {
      field.SetDecimalYear(year);
    } catch (const magsim::InputError&) {
      continue;  // a date the model refuses is a clean error too
    }
    for (double lat_deg : {-90.0, 0.0, 45.0, 90.0}) {
      for (double h_m : {0.0, 1.0e6}) {
        const Eigen::Vector3d r_E = magsim::GeodeticToEcef({lat_deg * M_PI / 180.0, 0.3, h_m});
        const Eigen::Vector3d B = field.FieldEcef(r_E);
        MAGSIM_FUZZ_CHECK(B.allFinite());
      }
    }
  }
}

}  // namespace magsim_fuzz
