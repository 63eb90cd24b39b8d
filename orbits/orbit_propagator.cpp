#include "orbit_propagator.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "core/constants.hpp"
#include "core/input_error.hpp"

namespace magsim {
namespace {

class CircularPropagator final : public OrbitPropagator {
 public:
  explicit CircularPropagator(const CircularOrbitParameters& p) : orbit_(p) {}
  OrbitState At(double t_s) override {
    const CircularOrbit::State s = orbit_.At(t_s);
    return {s.r_I_m, s.v_I_m_s, s.arg_latitude_rad};
  }
  // (0, −n, 0) exactly, as before the other orbit types existed (keeps circular runs byte-identical).
  Eigen::Vector3d AngularVelocity_OI_O(const OrbitState&) const override {
    return w_OI_O(orbit_.mean_motion_rad_s());
  }
  std::string Label() const override { return "circular"; }

 private:
  CircularOrbit orbit_;
};

class KeplerianPropagator final : public OrbitPropagator {
 public:
  KeplerianPropagator(const KeplerianElements& k, bool j2) : orbit_(k, j2) {}
  OrbitState At(double t_s) override {
    const KeplerianOrbit::State s = orbit_.At(t_s);
    return {s.r_I_m, s.v_I_m_s, ArgumentOfLatitude_rad(s.r_I_m, s.v_I_m_s)};
  }
  Eigen::Vector3d AngularVelocity_OI_O(const OrbitState& s) const override {
    return w_OI_O(s.r_I_m, s.v_I_m_s, GravityAcceleration_I_m_s2(s.r_I_m, orbit_.with_j2()));
  }
  std::string Label() const override { return orbit_.with_j2() ? "keplerian+J2" : "keplerian"; }

 private:
  KeplerianOrbit orbit_;
};

class Sgp4Propagator final : public OrbitPropagator {
 public:
  Sgp4Propagator(const TwoLineElements& tle, UtcTime run_epoch, const std::string& where)
      : sgp4_(tle, where),
        run_epoch_(run_epoch),
        offset_min_((run_epoch.seconds_since_j2000 - tle.epoch.seconds_since_j2000) / 60.0),
        where_(where) {}
  OrbitState At(double t_s) override {
    const Sgp4State s = sgp4_.Propagate(offset_min_ + t_s / 60.0);
    if (s.error != Sgp4Error::kNone) Fail(t_s, Sgp4ErrorText(s.error));
    const Eigen::Vector3d r = s.r_TEME_km * 1e3, v = s.v_TEME_km_s * 1e3;
    if (const std::string shell = OrbitShellViolation(r); !shell.empty()) Fail(t_s, shell);
    return {r, v, ArgumentOfLatitude_rad(r, v)};
  }
  // SGP4 gives no acceleration: the plane's turning rate uses point mass + J2, its dominant part
  // (drag and the short-period terms of SGP4 are not in it).
  Eigen::Vector3d AngularVelocity_OI_O(const OrbitState& s) const override {
    return w_OI_O(s.r_I_m, s.v_I_m_s, GravityAcceleration_I_m_s2(s.r_I_m, true));
  }
  std::string Label() const override { return "tle (SGP4)"; }

 private:
  [[noreturn]] void Fail(double t_s, const std::string& why) const {
    std::ostringstream os;
    os.precision(12);  // whole seconds of runs up to 1e8 s read as such
    os << where_ << ": at t = " << t_s << " s into the run (" << FormatUtcIso8601(run_epoch_.PlusSeconds(t_s)) << ", "
       << offset_min_ + t_s / 60.0 << " min after the TLE epoch): " << why;
    throw InputError(os.str());
  }

  Sgp4 sgp4_;
  UtcTime run_epoch_;
  double offset_min_;
  std::string where_;
};

}  // namespace

std::string OrbitShellViolation(const Eigen::Vector3d& r_I_m) {
  const double altitude_m = r_I_m.norm() - kOrbitReferenceRadius_m;
  const auto km = [](double m) {
    std::ostringstream os;
    os << m / 1e3;
    return os.str();
  };
  if (!(altitude_m > kMinOrbitAltitude_km * 1e3)) {
    return "altitude " + km(altitude_m) + " km: below the 100 km floor of the orbit shell (the satellite decays)";
  }
  if (!(altitude_m < kMaxOrbitAltitude_km * 1e3)) {
    return "altitude " + km(altitude_m) + " km: beyond the 40000 km ceiling of the orbit shell (an unphysical SGP4 "
           "solution, e.g. from a large B* drag term)";
  }
  return "";
}

Eigen::Vector3d w_OI_O(const Eigen::Vector3d& r, const Eigen::Vector3d& v, const Eigen::Vector3d& a) {
  const Eigen::Vector3d h = r.cross(v);
  const double h_norm = h.norm(), r_norm = r.norm();
  return {0.0, -h_norm / (r_norm * r_norm), -r_norm * a.dot(h) / (h_norm * h_norm)};
}

double ArgumentOfLatitude_rad(const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
  const Eigen::Vector3d h = r.cross(v);
  const Eigen::Vector3d node(-h.y(), h.x(), 0.0);  // ẑ × h
  if (node.squaredNorm() <= 1e-24 * h.squaredNorm()) return std::atan2(r.y(), r.x());
  return std::atan2(r.z() * h.norm(), r.dot(node));
}

std::unique_ptr<OrbitPropagator> MakeCircularPropagator(const CircularOrbitParameters& p) {
  return std::make_unique<CircularPropagator>(p);
}
std::unique_ptr<OrbitPropagator> MakeKeplerianPropagator(const KeplerianElements& k, bool with_j2) {
  return std::make_unique<KeplerianPropagator>(k, with_j2);
}
std::unique_ptr<OrbitPropagator> MakeSgp4Propagator(const TwoLineElements& tle, UtcTime run_epoch,
                                                    const std::string& where) {
  return std::make_unique<Sgp4Propagator>(tle, run_epoch, where);
}

}  // namespace magsim
