#pragma once
// Paper Section 4.5 gains, shared by the controller tests: the X gains for roll, the Y gains for
// pitch and yaw (docs/conventions.md). (P [N·m/rad], D [s], N [1/s]) per axis.
#include <array>

#include "control/laws/pd_controller.hpp"

namespace magsim {

inline const std::array<PdGains, 3> kPaperGains{{{0.001, 2000.0, 1.0}, {0.0015, 1100.0, 1.0}, {0.0015, 1100.0, 1.0}}};

}  // namespace magsim
