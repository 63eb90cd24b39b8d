#include "point_fields.hpp"

#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "fieldmodels/frames.hpp"

namespace magsim {

std::array<PointColumnRule, 3> PointColumnRules(PointCoordinates coords) {
  const PointColumnRule year{"decimal_year", kMinFieldYear, kMaxFieldYear, ""};
  const PointColumnRule latitude{"latitude_deg", -90.0, 90.0, ""};
  if (coords == PointCoordinates::kGeodetic) {
    return {year, latitude,
            {"altitude_km", kMinFieldAltitude_km, kMaxFieldAltitude_km, " km (height above the WGS-84 ellipsoid)"}};
  }
  return {year, latitude, {"radius_km", kMinFieldRadius_km, kMaxFieldRadius_km, " km (distance from the Earth's centre)"}};
}

const char* HeightColumnName(PointCoordinates coords) {
  return coords == PointCoordinates::kGeodetic ? "altitude_km" : "radius_km";
}

void FieldAtPoints(GeomagneticField& field, const FieldPoints& p, const std::function<void(const PointFieldBlock&)>& sink) {
  const bool geodetic = p.coords == PointCoordinates::kGeodetic;
  std::vector<std::pair<SinCos, SinCos>> angles(kPointFieldBlock);  // latitude, longitude
  std::vector<Eigen::Vector3d> r_E(kPointFieldBlock), B_E(kPointFieldBlock), B_N(kPointFieldBlock);
  std::size_t first = 0;
  while (first < p.count) {
    // One block: consecutive points of one decimal year (the batch evaluates one set of coefficients).
    const double year = p.decimal_year[first];
    field.SetDecimalYear(year);
    std::size_t n = 0;
    for (; n < kPointFieldBlock && first + n < p.count && p.decimal_year[first + n] == year; ++n) {
      const std::size_t i = first + n;
      const SinCos lat = SinCos::Of(p.latitude_deg[i] * kDegToRad), lon = SinCos::Of(p.longitude_deg[i] * kDegToRad);
      const double h_m = p.altitude_or_radius_km[i] * 1000.0;
      angles[n] = {lat, lon};
      r_E[n] = geodetic ? GeodeticToEcef(lat, lon, h_m) : GeocentricToEcef(lat, lon, h_m);
    }
    field.FieldEcefBatch(std::span<const Eigen::Vector3d>(r_E.data(), n), std::span<Eigen::Vector3d>(B_E.data(), n));
    for (std::size_t k = 0; k < n; ++k) B_N[k] = R_NE(angles[k].first, angles[k].second) * B_E[k];
    sink({first, std::span<const Eigen::Vector3d>(B_E.data(), n), std::span<const Eigen::Vector3d>(B_N.data(), n)});
    first += n;
  }
}

}  // namespace magsim
