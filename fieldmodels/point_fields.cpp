#include "point_fields.hpp"

#include <cmath>
#include <memory>

#include "core/constants.hpp"
#include "core/sincos_block.hpp"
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

namespace {

// One block's workspace, structure of arrays: each stage below is one loop over the block's points.
struct BlockWorkspace {
  std::array<double, kPointFieldBlock> lat_rad, lon_rad;                    // [rad]
  std::array<double, kPointFieldBlock> sin_lat, cos_lat, sin_lon, cos_lon;  // [-]
  std::array<double, kPointFieldBlock> height_m;                            // height or radius [m]
  std::array<double, kPointFieldBlock> x_m, y_m, z_m;                       // r_E [m]
  std::array<double, kPointFieldBlock> B_x_T, B_y_T, B_z_T;                 // B_E [T]
  std::array<Eigen::Vector3d, kPointFieldBlock> B_E_T, B_N_T;               // [T]
};

}  // namespace

void FieldAtPoints(GeomagneticField& field, const FieldPoints& p, const std::function<void(const PointFieldBlock&)>& sink) {
  const bool geodetic = p.coords == PointCoordinates::kGeodetic;
  const auto w = std::make_unique<BlockWorkspace>();  // ~130 kB, allocated once per call
  const LatLonSinCos angles{w->sin_lat.data(), w->cos_lat.data(), w->sin_lon.data(), w->cos_lon.data()};
  std::size_t first = 0;
  while (first < p.count) {
    // One block: consecutive points of one decimal year (the batch evaluates one set of coefficients).
    const double year = p.decimal_year[first];
    field.SetDecimalYear(year);
    std::size_t n = 1;
    while (n < kPointFieldBlock && first + n < p.count && p.decimal_year[first + n] == year) ++n;
    // The sine and cosine of each angle once, for the position and for the rotation to NED, by the
    // vectorised kernel (within 1 ulp; the library's scalar calls were a tenth of a point's cost).
    // The stages around them are loops the compiler vectorises too.
    for (std::size_t k = 0; k < n; ++k) {
      w->lat_rad[k] = p.latitude_deg[first + k] * kDegToRad;
      w->lon_rad[k] = p.longitude_deg[first + k] * kDegToRad;
      w->height_m[k] = p.altitude_or_radius_km[first + k] * 1000.0;
    }
    SinCosBlock(n, w->lat_rad.data(), w->sin_lat.data(), w->cos_lat.data());
    SinCosBlock(n, w->lon_rad.data(), w->sin_lon.data(), w->cos_lon.data());
    if (geodetic) {
      GeodeticToEcef(n, angles, w->height_m.data(), w->x_m.data(), w->y_m.data(), w->z_m.data());
    } else {
      GeocentricToEcef(n, angles, w->height_m.data(), w->x_m.data(), w->y_m.data(), w->z_m.data());
    }
    field.evaluator().FieldEcefBatch(n, w->x_m.data(), w->y_m.data(), w->z_m.data(), w->B_x_T.data(), w->B_y_T.data(),
                                     w->B_z_T.data());
    NedFromEcef(n, angles, w->B_x_T.data(), w->B_y_T.data(), w->B_z_T.data(), w->B_N_T.data());
    for (std::size_t k = 0; k < n; ++k) w->B_E_T[k] = Eigen::Vector3d(w->B_x_T[k], w->B_y_T[k], w->B_z_T[k]);
    sink({first, std::span<const Eigen::Vector3d>(w->B_E_T.data(), n), std::span<const Eigen::Vector3d>(w->B_N_T.data(), n)});
    first += n;
  }
}

}  // namespace magsim
