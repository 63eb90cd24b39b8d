#pragma once
/// Named field models of the papers (docs/conventions.md "Model names") on top of a coefficient file.
///
///  centered_dipole  paper Eq. 14: g10 only
///  dipole           paper Eq. 13: n = 1 (g10, g11, h11), the tilted dipole
///  quadrupole       Eq. 16: n ≤ 2     octupole  Eq. 17: n ≤ 3     sedecimupole  n ≤ 4
///  degree N         any truncation up to the file's maximum; `reference` = the full file.
/// The simplified dipole (Eq. 15) lives in the orbital frame: see simplified_dipole.hpp.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "coefficients.hpp"
#include "spherical_harmonic.hpp"

namespace magsim {

/// Where magsim evaluates a main-field model; `magsim field` rejects points outside. The models are
/// fitted to data between the ground and low orbit (WMM is specified from −1 km to 850 km; MATLAB's
/// wrldmagm warns outside that range). magsim flies orbits up to 40 000 km, so its range is wider but
/// enforced: from 1000 km below the WGS-84 ellipsoid (still far outside the core, where the
/// internal-source expansion of Eq. 12 holds) to 40 000 km above it (beyond, the magnetospheric
/// fields the models omit dominate). Inside it every coefficient file accepted by the readers gives
/// a finite field. Geocentric radii span the same shell around the reference sphere.
inline constexpr double kMinFieldAltitude_km = -1000.0;   ///< above the WGS-84 ellipsoid [km]
inline constexpr double kMaxFieldAltitude_km = 40000.0;   ///< [km]
inline constexpr double kMinFieldRadius_km = 5371.2;      ///< geocentric: a_ref − 1000 km [km]
inline constexpr double kMaxFieldRadius_km = 46378.137;   ///< geocentric: WGS-84 a + 40 000 km [km]
/// Decimal years a model may be asked for at all (with --allow-outside-validity), [year].
inline constexpr double kMinFieldYear = 1000.0;
inline constexpr double kMaxFieldYear = 3000.0;

enum class FieldKind { kReference, kCenteredDipole, kDipole, kQuadrupole, kOctupole, kSedecimupole, kDegree };

/// Parses the names above ("reference", "centered_dipole", …, "degree"); throws InputError naming `what`.
FieldKind ParseFieldKind(const std::string& name, const std::string& what = "kind");
std::string FieldKindName(FieldKind kind);
/// Every kind's name, in FieldKind order.
std::vector<std::string> FieldKindNames();

/// Degree used by a kind; `degree` is only read for kDegree. Throws InputError if above the file's.
int TruncationDegree(FieldKind kind, int degree, int file_max_degree);

/// A coefficient model, truncated by kind, evaluated at one decimal year at a time.
/// SetDecimalYear re-interpolates the coefficients only when the year changes, never per evaluation.
class GeomagneticField {
 public:
  GeomagneticField(std::shared_ptr<const CoefficientModel> model, FieldKind kind, int degree = 0,
                   ValidityPolicy policy = ValidityPolicy::kReject);

  /// Throws InputError when outside the model's validity window under kReject.
  void SetDecimalYear(double decimal_year);
  double decimal_year() const { return decimal_year_; }

  /// B in ECEF [T] at r_E [m]. Requires SetDecimalYear to have been called.
  Eigen::Vector3d FieldEcef(const Eigen::Vector3d& r_E_m) const { return evaluator_->FieldEcef(r_E_m); }
  void FieldEcefBatch(std::span<const Eigen::Vector3d> r_E_m, std::span<Eigen::Vector3d> B_E_T) const {
    evaluator_->FieldEcefBatch(r_E_m, B_E_T);
  }
  const SphericalHarmonicField& evaluator() const { return *evaluator_; }

  int degree() const { return degree_; }
  FieldKind kind() const { return kind_; }
  const CoefficientModel& model() const { return *model_; }
  /// e.g. "IGRF14 dipole (n = 1)".
  std::string Label() const;

 private:
  std::shared_ptr<const CoefficientModel> model_;
  FieldKind kind_;
  int degree_;
  ValidityPolicy policy_;
  double decimal_year_{0.0};
  std::optional<SphericalHarmonicField> evaluator_;
};

}  // namespace magsim
