#pragma once
/// Gauss coefficients of a geomagnetic main-field model and their time dependence.
///
/// Coefficients are Schmidt semi-normalised, in nT, for the reference radius 6371.2 km, exactly as
/// published in IGRF (SHC) and WMM (COF) files. Time dependence:
///  - SHC: piecewise linear between the file's epochs (the last column of an IGRF file is the
///    prediction epoch + 5 years, so the linear segment there is the secular variation);
///  - COF: g(t) = g + ġ (t − epoch), paper Eq. 11.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace magsim {

/// Index of (n, m) in a triangular array holding n = 0..N, m = 0..n.
constexpr int TriangularIndex(int n, int m) { return n * (n + 1) / 2 + m; }

/// One instant's coefficients (nT). g(0,0) and h(n,0) are zero.
struct GaussCoefficients {
  int degree{0};
  std::vector<double> g_nT;  ///< TriangularIndex(n, m) → g_n^m [nT]
  std::vector<double> h_nT;  ///< TriangularIndex(n, m) → h_n^m [nT]

  explicit GaussCoefficients(int max_degree = 0);
  double g(int n, int m) const { return g_nT[TriangularIndex(n, m)]; }
  double h(int n, int m) const { return h_nT[TriangularIndex(n, m)]; }
};

/// What to do with a time outside the model's validity window.
enum class ValidityPolicy {
  kReject,         ///< throw InputError (the default everywhere)
  kWarnAndExtrapolate  ///< print one warning to stderr per model and extrapolate linearly
};

/// A time-dependent coefficient model read from a file.
class CoefficientModel {
 public:
  enum class Format { kShc, kCof };

  /// SHC: epochs (strictly increasing) and one coefficient set per epoch.
  static CoefficientModel FromEpochs(std::string name, std::string source_path, std::vector<double> epochs_year,
                                     std::vector<GaussCoefficients> sets);
  /// COF: main field at `epoch_year` and its secular variation (nT/yr), valid epoch … epoch + 5.
  static CoefficientModel FromSecularVariation(std::string name, std::string source_path, double epoch_year,
                                               GaussCoefficients main_field, GaussCoefficients secular_variation);

  const std::string& name() const { return name_; }
  const std::string& source_path() const { return source_path_; }
  Format format() const { return format_; }
  int max_degree() const { return max_degree_; }
  double valid_from_year() const { return valid_from_year_; }
  double valid_to_year() const { return valid_to_year_; }
  bool IsValidAt(double decimal_year) const;
  /// Outside [valid_from, valid_to]: throws InputError (kReject), or warns once per model on stderr
  /// (kWarnAndExtrapolate). Inside: nothing.
  void CheckValidity(double decimal_year, ValidityPolicy policy) const;

  /// Coefficients at `decimal_year`. Outside [valid_from, valid_to] it throws InputError unless the
  /// policy allows extrapolation (SHC: the nearest segment's line; COF: the secular variation).
  GaussCoefficients At(double decimal_year, ValidityPolicy policy = ValidityPolicy::kReject) const;

 private:
  CoefficientModel() = default;

  std::string name_;
  std::string source_path_;
  Format format_{Format::kShc};
  int max_degree_{0};
  double valid_from_year_{0.0};
  double valid_to_year_{0.0};
  std::vector<double> epochs_year_;          // SHC epochs; COF: {epoch}
  std::vector<GaussCoefficients> sets_;      // SHC: one per epoch; COF: {main field}
  std::vector<GaussCoefficients> sv_;        // COF: {secular variation, nT/yr}
  std::shared_ptr<std::atomic<bool>> warned_ = std::make_shared<std::atomic<bool>>(false);  // one warning per model
};

}  // namespace magsim
