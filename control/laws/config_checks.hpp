#pragma once
/// The range checks behind the Validate() functions of control/laws: each throws InputError with the
/// message "<field>: <rule>" (the schema layer adds file:line and the key prefix). A NaN fails every
/// check, because every comparison is written so that NaN makes it false.
#include <cmath>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/input_error.hpp"

namespace magsim {

/// lo ≤ value ≤ hi; `range` is the rule's text, e.g. "[−π, π]".
inline void CheckRange(double value, double lo, double hi, const char* field, const char* range) {
  if (!(value >= lo && value <= hi)) throw InputError(std::string(field) + ": must be in " + range);
}

/// lo < value ≤ hi; `range` e.g. "(0, 1]".
inline void CheckRangeOpenLow(double value, double lo, double hi, const char* field, const char* range) {
  if (!(value > lo && value <= hi)) throw InputError(std::string(field) + ": must be in " + range);
}

/// Finite, norm within 1e-6 of 1 (the user's rounding; the constructor normalises).
inline void CheckUnitQuaternion(const Eigen::Quaterniond& q, const char* field) {
  const double n = q.norm();
  if (!(std::fabs(n - 1.0) <= 1e-6)) {
    throw InputError(std::string(field) + ": must be a unit quaternion (norm within 1e-6 of 1)");
  }
}

/// A direction: finite, norm in [1e-6, 1e6] (normalised by the user of the value).
inline void CheckDirection(const Eigen::Vector3d& v, const char* field) {
  const double n = v.norm();
  if (!(n >= 1e-6 && n <= 1e6)) {
    throw InputError(std::string(field) + ": must be a finite vector with norm in [1e-6, 1e6]");
  }
}

}  // namespace magsim
