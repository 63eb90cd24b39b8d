#include "field_binding.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "core/time.hpp"
#include "fieldmodels/frames.hpp"
#include "sim/cli/field_request.hpp"
#include "sim/io/general_format.hpp"
#include "signals.hpp"

namespace magsim::python {
namespace py = pybind11;
namespace {

using Column = py::array_t<double, py::array::forcecast>;

// The Python argument names of the four point columns, in FieldPoints' order.
constexpr std::array<const char*, 4> kArgumentNames{"decimal_year", "lat_deg", "lon_deg", "alt_km"};

// Blocks of kPointFieldBlock points between two looks at Ctrl-C (~65 000 points, a few tens of ms).
constexpr std::size_t kBlocksPerSignalCheck = 64;

StridedDoubles StridedColumn(const Column& a, const char* name) {
  if (a.ndim() != 1) throw InputError(std::string(name) + ": must be one-dimensional here (the Python layer flattens)");
  return {reinterpret_cast<const char*>(a.data()), a.strides(0)};
}

// The CLI's per-row checks (field_command.cpp ReadRows), per point in order: finite numbers, the
// ranges of PointColumnRules, and the model's validity window unless extrapolation was asked for.
// Throws for the first point that fails, naming its argument and index.
void ThrowForFirstBadPoint(const FieldPoints& p, GeomagneticField& field, bool allow_outside_validity) {
  const auto rules = PointColumnRules(p.coords);
  const StridedDoubles* columns[4] = {&p.decimal_year, &p.latitude_deg, &p.longitude_deg, &p.altitude_or_radius_km};
  const auto argument = [](int column, std::size_t i, double v) {
    return std::string(kArgumentNames[column]) + "[" + std::to_string(i) + "] = " + FormatDouble(v);
  };
  for (std::size_t i = 0; i < p.count; ++i) {
    for (int c = 0; c < 4; ++c) {
      const double v = (*columns[c])[i];
      if (!std::isfinite(v)) throw InputError(argument(c, i, v) + ": not a finite number");
    }
    for (const auto& [c, rule] : {std::pair{0, rules[0]}, {1, rules[1]}, {3, rules[2]}}) {
      const double v = (*columns[c])[i];
      if (!(v >= rule.min && v <= rule.max)) throw InputError(argument(c, i, v) + ": " + RangeRule(rule));
    }
    const double year = p.decimal_year[i];
    if (allow_outside_validity || field.model().IsValidAt(year)) continue;
    try {
      field.SetDecimalYear(year);
    } catch (const InputError& e) {
      throw InputError(argument(0, i, year) + ": " + OutsideValidityRule(e.what(), kPythonArguments));
    }
  }
}

// Every point in one pass without a branch per point (the checks are combined with &, a NaN fails
// every range and x − x is 0 only for a finite x), the validity window looked at only where the year
// changes. Only when a point fails does ThrowForFirstBadPoint go over the points again to name it.
void CheckPoints(const FieldPoints& p, GeomagneticField& field, bool allow_outside_validity) {
  const auto [year_rule, latitude_rule, height_rule] = PointColumnRules(p.coords);
  bool all_pass = true;
  bool window_checked = false;
  double window_year = 0.0;
  for (std::size_t i = 0; i < p.count; ++i) {
    const double year = p.decimal_year[i], lat = p.latitude_deg[i], lon = p.longitude_deg[i],
                 height = p.altitude_or_radius_km[i];
    all_pass &= (year >= year_rule.min) & (year <= year_rule.max) & (lat >= latitude_rule.min) &
                (lat <= latitude_rule.max) & (lon - lon == 0.0) & (height >= height_rule.min) & (height <= height_rule.max);
    if (allow_outside_validity || (window_checked && year == window_year)) continue;
    all_pass &= field.model().IsValidAt(year);
    window_checked = true;
    window_year = year;
  }
  if (!all_pass) ThrowForFirstBadPoint(p, field, allow_outside_validity);
}

struct FieldArguments {
  std::string model;
  std::optional<int> degree;
  std::string kind;
  std::string coords;
  std::string data_dir;
  bool allow_outside_validity;
};

// The field at the points, as (N, 3) arrays in nT: NED, and with `frames` also ECEF and inertial
// (I from E by the GMST angle of each point's decimal year, core/time.hpp UtcFromDecimalYear).
py::tuple EvaluateField(const FieldArguments& a, const Column& year, const Column& lat, const Column& lon,
                        const Column& alt, bool frames) {
  const PointCoordinates coords = ParsePointCoordinates(a.coords, kPythonArguments);
  GeomagneticField field = MakeRequestedField({a.model, a.degree, a.kind, a.data_dir, a.allow_outside_validity},
                                              kPythonArguments);
  const std::size_t n = static_cast<std::size_t>(year.size());
  if (lat.size() != year.size() || lon.size() != year.size() || alt.size() != year.size()) {
    throw InputError("decimal_year, lat_deg, lon_deg, alt_km: the arrays must have one length (the Python layer broadcasts)");
  }
  const FieldPoints points{coords, n, StridedColumn(year, kArgumentNames[0]), StridedColumn(lat, kArgumentNames[1]),
                           StridedColumn(lon, kArgumentNames[2]), StridedColumn(alt, kArgumentNames[3])};
  const auto shape = std::vector<py::ssize_t>{static_cast<py::ssize_t>(n), 3};
  py::array_t<double> ned(shape);
  py::array_t<double> ecef(frames ? shape : std::vector<py::ssize_t>{0, 3});
  py::array_t<double> inertial(frames ? shape : std::vector<py::ssize_t>{0, 3});
  double* out_ned = ned.mutable_data();
  double* out_ecef = ecef.mutable_data();
  double* out_inertial = inertial.mutable_data();
  WithoutGil([&] {
    CheckPoints(points, field, a.allow_outside_validity);
    std::size_t blocks = 0;
    FieldAtPoints(field, points, [&](const PointFieldBlock& block) {
      // A Vector3d is three doubles, so a block's fields are 3·n consecutive doubles: one flat loop
      // the compiler vectorises (each component scaled alone, as the CLI scales them).
      const double* B_N_T = block.B_N_T.data()->data();
      double* ned_nT = out_ned + 3 * block.first;
      for (std::size_t j = 0; j < 3 * block.B_N_T.size(); ++j) ned_nT[j] = B_N_T[j] * kNanoteslaPerTesla;
      for (std::size_t k = 0; frames && k < block.B_N_T.size(); ++k) {
        const std::size_t i = block.first + k;
        const Eigen::Vector3d B_E_nT = block.B_E_T[k] * kNanoteslaPerTesla;
        const Eigen::Vector3d B_I_nT = R_IE(GreenwichMeanSiderealAngle(UtcFromDecimalYear(points.decimal_year[i]))) * B_E_nT;
        for (int j = 0; j < 3; ++j) {
          out_ecef[3 * i + j] = B_E_nT[j];
          out_inertial[3 * i + j] = B_I_nT[j];
        }
      }
      if (++blocks % kBlocksPerSignalCheck == 0) CheckPythonSignals();
    });
  });
  return py::make_tuple(ned, ecef, inertial);
}

}  // namespace

void BindField(py::module_& m) {
  m.def(
      "_field",
      [](const std::string& model, const Column& year, const Column& lat, const Column& lon, const Column& alt,
         std::optional<int> degree, std::optional<std::string> kind, const std::string& coords,
         std::optional<std::string> data_dir, bool allow_outside_validity, bool frames) {
        return EvaluateField({model, degree, kind.value_or(""), coords, data_dir.value_or(""), allow_outside_validity},
                             year, lat, lon, alt, frames);
      },
      py::arg("model"), py::arg("decimal_year"), py::arg("lat_deg"), py::arg("lon_deg"), py::arg("alt_km"),
      py::arg("degree"), py::arg("kind"), py::arg("coords"), py::arg("data_dir"), py::arg("allow_outside_validity"),
      py::arg("frames"),
      "(ned, ecef, inertial) [nT] at 1-D point arrays of one length; see magsim.field.");
}

}  // namespace magsim::python
