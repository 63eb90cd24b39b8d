#pragma once
/// The main field at points given as (decimal year, latitude, longitude, height or radius): what
/// `magsim field` prints and the Python module's `magsim.field` returns. Both call FieldAtPoints, so
/// they give the same bits.
///
/// Per point: the WGS-84 geodetic (or geocentric) position → ECEF (fieldmodels/frames.hpp), B_E from
/// the batch evaluator (spherical_harmonic.hpp, bit-identical to the single-point one), and
/// B_N = R_NE · B_E in the NED frame of the input coordinates. The sine and cosine of the latitude
/// and longitude are computed once for the position and the rotation. The coefficients are
/// interpolated anew only where the decimal year changes from one point to the next.
///
/// A block of points goes through stages, each one loop over the block in structure-of-arrays form:
/// the sines and cosines (scalar library calls), the conversion to ECEF, the batch and the rotation
/// to NED (loops of +, ×, ÷ and √ that the compiler vectorises and that give the one-point functions'
/// bits). No allocation per point or per block.
#include <array>
#include <cstddef>
#include <cstring>
#include <functional>
#include <span>

#include <Eigen/Core>

#include "fieldmodels/field_model.hpp"

namespace magsim {

enum class PointCoordinates {
  kGeodetic,   ///< WGS-84 geodetic latitude, height above the ellipsoid
  kGeocentric  ///< geocentric latitude, distance from the Earth's centre
};

/// The range of one input column (inclusive bounds, in the column's unit), for the readers' messages.
struct PointColumnRule {
  const char* name;       ///< the CSV column name, e.g. "latitude_deg"
  double min, max;        ///< accepted range [column unit]
  const char* unit_note;  ///< appended to the range in messages ("" or " km (…)")
};

/// The rules of the checked columns, in input order: decimal_year [year], latitude_deg [deg] and
/// altitude_km or radius_km [km] (longitude_deg only has to be finite). The model's validity window
/// is checked separately (CoefficientModel::IsValidAt).
std::array<PointColumnRule, 3> PointColumnRules(PointCoordinates coords);
/// The name of the fourth input column: altitude_km (geodetic) or radius_km (geocentric).
const char* HeightColumnName(PointCoordinates coords);

/// `count` doubles `stride_bytes` apart (a stride of 0 repeats one value for every point).
struct StridedDoubles {
  const char* data{nullptr};
  std::ptrdiff_t stride_bytes{sizeof(double)};
  double operator[](std::size_t i) const {
    double v;  // memcpy: a NumPy column need not be aligned to 8 bytes
    std::memcpy(&v, data + static_cast<std::ptrdiff_t>(i) * stride_bytes, sizeof v);
    return v;
  }
};

struct FieldPoints {
  PointCoordinates coords{PointCoordinates::kGeodetic};
  std::size_t count{0};
  StridedDoubles decimal_year;           ///< [year]
  StridedDoubles latitude_deg;           ///< geodetic or geocentric latitude [deg]
  StridedDoubles longitude_deg;          ///< east longitude [deg]
  StridedDoubles altitude_or_radius_km;  ///< height above the ellipsoid, or radius [km]
};

/// The fields of the points first … first + B_N_T.size() − 1.
struct PointFieldBlock {
  std::size_t first{0};
  std::span<const Eigen::Vector3d> B_E_T;  ///< ECEF [T]
  std::span<const Eigen::Vector3d> B_N_T;  ///< NED of the input coordinates [T]
};

/// Points per block handed to the sink (a few tens of kB of positions and fields: stays in cache).
inline constexpr std::size_t kPointFieldBlock = 1024;

/// Evaluates `field` at every point, in order, in blocks of at most kPointFieldBlock points. The
/// points must obey PointColumnRules (and the validity window unless `field` extrapolates);
/// SetDecimalYear's InputError is passed on. `sink` may throw to stop.
void FieldAtPoints(GeomagneticField& field, const FieldPoints& points,
                   const std::function<void(const PointFieldBlock&)>& sink);

}  // namespace magsim
