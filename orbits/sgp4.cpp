#include "sgp4.hpp"

#include <cmath>
#include <sstream>

#include "core/constants.hpp"
#include "core/input_error.hpp"

namespace magsim {
namespace {

// WGS-72 as Vallado et al. (2006) Section IV.A / Table 1 give it ("wgs72").
constexpr double kMu_km3_s2 = 398600.8;
constexpr double kRe_km = kSgp4EarthRadius_km;
constexpr double kJ2 = 0.001082616;
constexpr double kJ3 = -0.00000253881;
constexpr double kJ4 = -0.00000165597;
constexpr double kJ3OverJ2 = kJ3 / kJ2;
constexpr double kTwoThirds = 2.0 / 3.0;
constexpr double kTwoPi = 2.0 * kPi;
// Guard of the (1 + cos i) divisor of the long-period L term near i = 180° (revised code).
constexpr double kDivisorGuard = 1.5e-12;
// Deep-space threshold on the period (Report No. 3 Section 1: SDP4 for periods ≥ 225 min).
constexpr double kDeepSpacePeriod_min = 225.0;

/// k_e = 60 / √(R³/μ): √μ in Earth radii^1.5 per minute.
double Xke() { return 60.0 / std::sqrt(kRe_km * kRe_km * kRe_km / kMu_km3_s2); }

}  // namespace

const char* Sgp4ErrorText(Sgp4Error e) {
  switch (e) {
    case Sgp4Error::kNone: return "no error";
    case Sgp4Error::kMeanEccentricity: return "mean eccentricity outside [-0.001, 1) (SGP4 error 1)";
    case Sgp4Error::kMeanMotion: return "mean motion <= 0 (SGP4 error 2)";
    case Sgp4Error::kPerturbedEccentricity: return "perturbed eccentricity outside [0, 1] (SGP4 error 3)";
    case Sgp4Error::kSemiLatusRectum: return "semi-latus rectum < 0 (SGP4 error 4)";
    case Sgp4Error::kDecayed: return "radius below one Earth radius: the satellite has decayed (SGP4 error 6)";
    case Sgp4Error::kNotFinite: return "the SGP4 formulas gave a non-finite state (degenerate elements)";
  }
  return "unknown SGP4 error";
}

Sgp4::Sgp4(const TwoLineElements& tle, const std::string& where) : epoch_(tle.epoch) {
  const double xke = Xke();
  const double rev_day_to_rad_min = kTwoPi / 1440.0;
  const double no_kozai = tle.mean_motion_rev_day * rev_day_to_rad_min;
  inclo_ = tle.inclination_deg * kDegToRad;
  nodeo_ = tle.raan_deg * kDegToRad;
  ecco_ = tle.eccentricity;
  argpo_ = tle.arg_perigee_deg * kDegToRad;
  mo_ = tle.mean_anomaly_deg * kDegToRad;
  bstar_ = tle.bstar_per_earth_radius;

  // Recover the Brouwer mean motion from the Kozai one (Report No. 3 Section 6, a1, δ1, a0, δ0).
  const double eccsq = ecco_ * ecco_;
  const double omeosq = 1.0 - eccsq;
  const double rteosq = std::sqrt(omeosq);
  cosio_ = std::cos(inclo_);
  const double cosio2 = cosio_ * cosio_;
  const double ak = std::pow(xke / no_kozai, kTwoThirds);
  const double d1 = 0.75 * kJ2 * (3.0 * cosio2 - 1.0) / (rteosq * omeosq);
  double del = d1 / (ak * ak);
  const double adel = ak * (1.0 - del * del - del * (1.0 / 3.0 + 134.0 * del * del / 81.0));
  del = d1 / (adel * adel);
  no_unkozai_ = no_kozai / (1.0 + del);
  ao_ = std::pow(xke / no_unkozai_, kTwoThirds);
  sinio_ = std::sin(inclo_);
  const double po = ao_ * omeosq;
  const double con42 = 1.0 - 5.0 * cosio2;
  con41_ = -con42 - cosio2 - cosio2;
  const double posq = po * po;
  const double rp = ao_ * (1.0 - ecco_);

  if (kTwoPi / no_unkozai_ >= kDeepSpacePeriod_min) {
    std::ostringstream os;
    os << where << ": period " << kTwoPi / no_unkozai_
       << " min: a deep-space element set (period >= 225 min) needs SDP4, which magsim does not implement";
    throw InputError(os.str());
  }

  // Drag: the density-function parameters s and (q0 − s)⁴, adjusted for low perigees.
  const double ss = 78.0 / kRe_km + 1.0;
  const double qzms2t = std::pow((120.0 - 78.0) / kRe_km, 4.0);
  simplified_drag_ = rp < (220.0 / kRe_km + 1.0);
  double sfour = ss, qzms24 = qzms2t;
  const double perigee_km = (rp - 1.0) * kRe_km;
  if (perigee_km < 156.0) {
    sfour = perigee_km < 98.0 ? 20.0 : perigee_km - 78.0;
    qzms24 = std::pow((120.0 - sfour) / kRe_km, 4.0);
    sfour = sfour / kRe_km + 1.0;
  }
  const double pinvsq = 1.0 / posq;
  const double tsi = 1.0 / (ao_ - sfour);
  eta_ = ao_ * ecco_ * tsi;
  const double etasq = eta_ * eta_;
  const double eeta = ecco_ * eta_;
  const double psisq = std::fabs(1.0 - etasq);
  const double coef = qzms24 * std::pow(tsi, 4.0);
  const double coef1 = coef / std::pow(psisq, 3.5);
  const double cc2 = coef1 * no_unkozai_ *
                     (ao_ * (1.0 + 1.5 * etasq + eeta * (4.0 + etasq)) +
                      0.375 * kJ2 * tsi / psisq * con41_ * (8.0 + 3.0 * etasq * (8.0 + etasq)));
  cc1_ = bstar_ * cc2;
  const double cc3 = ecco_ > 1.0e-4 ? -2.0 * coef * tsi * kJ3OverJ2 * no_unkozai_ * sinio_ / ecco_ : 0.0;
  x1mth2_ = 1.0 - cosio2;
  cc4_ = 2.0 * no_unkozai_ * coef1 * ao_ * omeosq *
         (eta_ * (2.0 + 0.5 * etasq) + ecco_ * (0.5 + 2.0 * etasq) -
          kJ2 * tsi / (ao_ * psisq) *
              (-3.0 * con41_ * (1.0 - 2.0 * eeta + etasq * (1.5 - 0.5 * eeta)) +
               0.75 * x1mth2_ * (2.0 * etasq - eeta * (1.0 + etasq)) * std::cos(2.0 * argpo_)));
  cc5_ = 2.0 * coef1 * ao_ * omeosq * (1.0 + 2.75 * (etasq + eeta) + eeta * etasq);

  // Secular rates of M, ω and Ω from J2 (to second order) and J4.
  const double cosio4 = cosio2 * cosio2;
  const double temp1 = 1.5 * kJ2 * pinvsq * no_unkozai_;
  const double temp2 = 0.5 * temp1 * kJ2 * pinvsq;
  const double temp3 = -0.46875 * kJ4 * pinvsq * pinvsq * no_unkozai_;
  mdot_ = no_unkozai_ + 0.5 * temp1 * rteosq * con41_ + 0.0625 * temp2 * rteosq * (13.0 - 78.0 * cosio2 + 137.0 * cosio4);
  argpdot_ = -0.5 * temp1 * con42 + 0.0625 * temp2 * (7.0 - 114.0 * cosio2 + 395.0 * cosio4) +
             temp3 * (3.0 - 36.0 * cosio2 + 49.0 * cosio4);
  const double xhdot1 = -temp1 * cosio_;
  nodedot_ = xhdot1 + (0.5 * temp2 * (4.0 - 19.0 * cosio2) + 2.0 * temp3 * (3.0 - 7.0 * cosio2)) * cosio_;
  omgcof_ = bstar_ * cc3 * std::cos(argpo_);
  xmcof_ = ecco_ > 1.0e-4 ? -kTwoThirds * coef * bstar_ / eeta : 0.0;
  nodecf_ = 3.5 * omeosq * xhdot1 * cc1_;
  t2cof_ = 1.5 * cc1_;
  const double one_plus_cos = std::fabs(cosio_ + 1.0) > kDivisorGuard ? 1.0 + cosio_ : kDivisorGuard;
  xlcof_ = -0.25 * kJ3OverJ2 * sinio_ * (3.0 + 5.0 * cosio_) / one_plus_cos;
  aycof_ = -0.5 * kJ3OverJ2 * sinio_;
  delmo_ = std::pow(1.0 + eta_ * std::cos(mo_), 3.0);
  sinmao_ = std::sin(mo_);
  x7thm1_ = 7.0 * cosio2 - 1.0;

  d2_ = d3_ = d4_ = t3cof_ = t4cof_ = t5cof_ = 0.0;
  if (!simplified_drag_) {
    const double cc1sq = cc1_ * cc1_;
    d2_ = 4.0 * ao_ * tsi * cc1sq;
    const double temp = d2_ * tsi * cc1_ / 3.0;
    d3_ = (17.0 * ao_ + sfour) * temp;
    d4_ = 0.5 * temp * ao_ * tsi * (221.0 * ao_ + 31.0 * sfour) * cc1_;
    t3cof_ = d2_ + 2.0 * cc1sq;
    t4cof_ = 0.25 * (3.0 * d3_ + cc1_ * (12.0 * d2_ + 10.0 * cc1sq));
    t5cof_ = 0.2 * (3.0 * d4_ + 12.0 * cc1_ * d3_ + 6.0 * d2_ * d2_ + 15.0 * cc1sq * (2.0 * d2_ + cc1sq));
  }

  const Sgp4Error at_epoch = Propagate(0.0).error;
  if (at_epoch != Sgp4Error::kNone) throw InputError(where + ": at the TLE epoch: " + Sgp4ErrorText(at_epoch));
}

Sgp4State Sgp4::Propagate(double t) const {
  Sgp4State out;
  const double xke = Xke();
  // Secular gravity and drag.
  const double xmdf = mo_ + mdot_ * t;
  const double argpdf = argpo_ + argpdot_ * t;
  const double nodedf = nodeo_ + nodedot_ * t;
  double argpm = argpdf, mm = xmdf;
  const double t2 = t * t;
  double nodem = nodedf + nodecf_ * t2;
  double tempa = 1.0 - cc1_ * t;
  double tempe = bstar_ * cc4_ * t;
  double templ = t2cof_ * t2;
  if (!simplified_drag_) {
    const double delomg = omgcof_ * t;
    const double delmtemp = 1.0 + eta_ * std::cos(xmdf);
    const double delm = xmcof_ * (delmtemp * delmtemp * delmtemp - delmo_);
    mm = xmdf + delomg + delm;
    argpm = argpdf - delomg - delm;
    const double t3 = t2 * t, t4 = t3 * t;
    tempa = tempa - d2_ * t2 - d3_ * t3 - d4_ * t4;
    tempe = tempe + bstar_ * cc5_ * (std::sin(mm) - sinmao_);
    templ = templ + t3cof_ * t3 + t4 * (t4cof_ + t * t5cof_);
  }
  double nm = no_unkozai_;
  double em = ecco_;
  if (nm <= 0.0) {
    out.error = Sgp4Error::kMeanMotion;
    return out;
  }
  const double am = std::pow(xke / nm, kTwoThirds) * tempa * tempa;
  nm = xke / std::pow(am, 1.5);
  em = em - tempe;
  if (em >= 1.0 || em < -0.001) {
    out.error = Sgp4Error::kMeanEccentricity;
    return out;
  }
  if (em < 1.0e-6) em = 1.0e-6;
  mm = mm + no_unkozai_ * templ;
  double xlm = mm + argpm + nodem;
  nodem = std::fmod(nodem, kTwoPi);
  argpm = std::fmod(argpm, kTwoPi);
  xlm = std::fmod(xlm, kTwoPi);
  mm = std::fmod(xlm - argpm - nodem, kTwoPi);

  // Long-period periodics (J3).
  const double sinip = std::sin(inclo_), cosip = std::cos(inclo_);
  const double axnl = em * std::cos(argpm);
  double temp = 1.0 / (am * (1.0 - em * em));
  const double aynl = em * std::sin(argpm) + temp * aycof_;
  const double xl = mm + argpm + nodem + temp * xlcof_ * axnl;

  // Kepler's equation for E + ω (Newton, the step clamped to ±0.95 rad, at most 10 iterations).
  const double u = std::fmod(xl - nodem, kTwoPi);
  double eo1 = u, tem5 = 9999.9, sineo1 = 0.0, coseo1 = 0.0;
  for (int ktr = 1; std::fabs(tem5) >= 1.0e-12 && ktr <= 10; ++ktr) {
    sineo1 = std::sin(eo1);
    coseo1 = std::cos(eo1);
    tem5 = 1.0 - coseo1 * axnl - sineo1 * aynl;
    tem5 = (u - aynl * coseo1 + axnl * sineo1 - eo1) / tem5;
    if (std::fabs(tem5) >= 0.95) tem5 = tem5 > 0.0 ? 0.95 : -0.95;
    eo1 += tem5;
  }

  // Short-period periodics (J2) and the position and velocity.
  const double ecose = axnl * coseo1 + aynl * sineo1;
  const double esine = axnl * sineo1 - aynl * coseo1;
  const double el2 = axnl * axnl + aynl * aynl;
  const double pl = am * (1.0 - el2);
  if (pl < 0.0) {
    out.error = Sgp4Error::kSemiLatusRectum;
    return out;
  }
  const double rl = am * (1.0 - ecose);
  const double rdotl = std::sqrt(am) * esine / rl;
  const double rvdotl = std::sqrt(pl) / rl;
  const double betal = std::sqrt(1.0 - el2);
  temp = esine / (1.0 + betal);
  const double sinu = am / rl * (sineo1 - aynl - axnl * temp);
  const double cosu = am / rl * (coseo1 - axnl + aynl * temp);
  double su = std::atan2(sinu, cosu);
  const double sin2u = (cosu + cosu) * sinu;
  const double cos2u = 1.0 - 2.0 * sinu * sinu;
  temp = 1.0 / pl;
  const double temp1 = 0.5 * kJ2 * temp;
  const double temp2 = temp1 * temp;
  const double mrt = rl * (1.0 - 1.5 * temp2 * betal * con41_) + 0.5 * temp1 * x1mth2_ * cos2u;
  su = su - 0.25 * temp2 * x7thm1_ * sin2u;
  const double xnode = nodem + 1.5 * temp2 * cosip * sin2u;
  const double xinc = inclo_ + 1.5 * temp2 * cosip * sinip * cos2u;
  const double mvt = rdotl - nm * temp1 * x1mth2_ * sin2u / xke;
  const double rvdot = rvdotl + nm * temp1 * (x1mth2_ * cos2u + 1.5 * con41_) / xke;

  // Orientation vectors: U toward the satellite, V along the transverse direction.
  const double sinsu = std::sin(su), cossu = std::cos(su);
  const double snod = std::sin(xnode), cnod = std::cos(xnode);
  const double sini = std::sin(xinc), cosi = std::cos(xinc);
  const double xmx = -snod * cosi, xmy = cnod * cosi;
  const Eigen::Vector3d U(xmx * sinsu + cnod * cossu, xmy * sinsu + snod * cossu, sini * sinsu);
  const Eigen::Vector3d V(xmx * cossu - cnod * sinsu, xmy * cossu - snod * sinsu, sini * cossu);
  const double velocity_unit_km_s = kRe_km * xke / 60.0;
  out.r_TEME_km = (mrt * kRe_km) * U;
  out.v_TEME_km_s = (mvt * U + rvdot * V) * velocity_unit_km_s;
  if (mrt < 1.0) out.error = Sgp4Error::kDecayed;
  if (!out.r_TEME_km.allFinite() || !out.v_TEME_km_s.allFinite()) out.error = Sgp4Error::kNotFinite;
  return out;
}

}  // namespace magsim
