#pragma once
/// The units keys are written in at the edges (YAML, docs, messages) and their factor to SI: the one
/// conversion of each value, done by the configuration loader (core/schema.hpp). Inside magsim
/// everything is SI (m, s, rad, T, N·m, A·m², kg·m², N·m·s).
#include "core/constants.hpp"
#include "core/schema.hpp"

namespace magsim::units {

inline constexpr schema::Unit kSeconds{"s", 1.0};
inline constexpr schema::Unit kKilometres{"km", 1000.0};
inline constexpr schema::Unit kDegrees{"°", kDegToRad};
inline constexpr schema::Unit kDegreesPerSecond{"°/s", kDegToRad};
inline constexpr schema::Unit kRadiansPerSecond{"rad/s", 1.0};
inline constexpr schema::Unit kPerSecond{"1/s", 1.0};
inline constexpr schema::Unit kNanotesla{"nT", 1e-9};
inline constexpr schema::Unit kNanoteslaPerAm2{"nT/(A·m²)", 1e-9};
inline constexpr schema::Unit kNewtonMetres{"N·m", 1.0};
inline constexpr schema::Unit kNewtonMetreSeconds{"N·m·s", 1.0};
inline constexpr schema::Unit kNewtonMetresPerRadian{"N·m/rad", 1.0};
inline constexpr schema::Unit kAmpereSquareMetres{"A·m²", 1.0};
inline constexpr schema::Unit kKilogramSquareMetres{"kg·m²", 1.0};
inline constexpr schema::Unit kMetres{"m", 1.0};
inline constexpr schema::Unit kSquareMetres{"m²", 1.0};
inline constexpr schema::Unit kKilogramsPerCubicMetre{"kg/m³", 1.0};

}  // namespace magsim::units
