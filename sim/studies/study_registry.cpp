#include "sim/studies/studies.hpp"

namespace magsim {

std::span<const StudyEntry> StudyRegistry() {
  static constexpr StudyEntry kStudies[] = {
      {"table2_verification", "Navabi & Barati 2017, Table 2", RunTable2Verification},
      {"models_along_orbit", "Navabi & Barati 2017, Figs. 2, 3, 5", RunModelsAlongOrbit},
      {"inclination_sweep", "Navabi & Barati 2017, Fig. 7 and Table 3", RunInclinationSweep},
      {"altitude_sweep", "Navabi & Barati 2017, Figs. 8-9", RunAltitudeSweep},
      {"altitude_inclination", "Navabi & Barati 2017, Figs. 10-12", RunAltitudeInclination},
      {"linear_vs_nonlinear", "Navabi & Barati 2017, Figs. 13-14 and Table 4", RunLinearVsNonlinear},
      {"maneuver", "Navabi & Barati 2017, Figs. 15-16", RunManeuver},
      {"truncation", "Filipski & Varatharajoo, Figs. 3-8", RunTruncation},
      {"degree_cost", "accuracy vs on-board cost, degrees 1-13", RunDegreeCost},
      {"detumble_gain", "B-dot detumble time vs k/k* (Avanzini & Giulietti 2012)", RunDetumbleGain},
      {"sensor_sweep", "model or magnetometer: penalty vs one sensor error at a time", RunSensorSweep},
      {"degree_penalty", "closed-loop effort penalty vs on-board field degree over orbits and epochs", RunDegreePenalty},
      {"determination_vs_model", "attitude determination and pointing error vs on-board field degree",
       RunDeterminationVsModel},
  };
  return kStudies;
}

}  // namespace magsim
