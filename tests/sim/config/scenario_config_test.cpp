// Configuration loading: every bad input gives the promised message (file:line:column or the --set
// flag, the dotted key, the rule), and --set overrides reach the resolved configuration.
// Truth source: the messages and rules are the documented interface (README "Configuration").
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "sim/config/scenario_config.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

const std::string kPaperConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";

// A minimal valid scenario; tests replace single lines to break it.
const std::string kMinimal =
    "epoch: 2016-01-01T00:00:00Z\n"               // line 1
    "duration_s: 100\n"                            // line 2
    "step_s: 0.5\n"                                // line 3
    "orbit:\n"                                     // line 4
    "  altitude_km: 500\n"                         // line 5
    "  inclination_deg: 60\n"                      // line 6
    "controller:\n"                                // line 7
    "  roll: {P: 0.001, D_s: 2000, N_rad_s: 1}\n"  // line 8
    "  pitch: {P: 0.0015, D_s: 1100}\n"            // line 9
    "  yaw: {P: 0.0015, D_s: 1100}\n"              // line 10
    "commands:\n"                                  // line 11
    "  - {time_s: 0, roll_deg: 5, yaw_deg: -3}\n"  // line 12
    "field:\n"                                     // line 13
    "  truth: {model: IGRF12}\n"                   // line 14
    "loops:\n"                                     // line 15
    "  - {name: ideal, actuation: ideal}\n";       // line 16

class ConfigFile : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) { return dir_.Write("case" + std::to_string(counter_++) + ".yaml", text); }
  // The InputError message of loading `text` (with overrides), or "" if it loaded.
  std::string ErrorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
    path_ = Write(text);
    try {
      LoadScenarioConfig(path_, sets);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  static std::string Replace(std::string text, const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return text.replace(pos, from.size(), to);
  }
  std::string path_;

 private:
  magsim_test::TempDir dir_;  // removed with its files after each test
  int counter_{0};
};

TEST_F(ConfigFile, MinimalConfigLoadsWithDocumentedDefaults) {
  const ScenarioConfig c = LoadScenarioConfig(Write(kMinimal));
  EXPECT_DOUBLE_EQ(c.orbit.altitude_m, 500e3);
  EXPECT_DOUBLE_EQ(c.orbit.inclination_rad, 60.0 * kDegToRad);
  EXPECT_EQ(c.StepCount(), 200);
  EXPECT_EQ(c.StepsPerControlSample(), 1);  // control_period_s defaults to the step
  EXPECT_EQ(c.controller.derivative_on, DerivativeOn::kMeasurement);
  EXPECT_TRUE(std::isinf(c.actuators.max_rod_dipole_Am2[0]));
  EXPECT_DOUBLE_EQ(c.controller.gains[1].N_rad_s, 1.0);
}

TEST_F(ConfigFile, UnknownKeyNamesFileLineColumnAndKey) {
  const std::string msg = ErrorOf(Replace(kMinimal, "  inclination_deg: 60\n", "  inclination_deg: 60\n  altitud_km: 3\n"));
  EXPECT_NE(msg.find(path_ + ":7:3: orbit.altitud_km: unknown key"), std::string::npos) << msg;
}

TEST_F(ConfigFile, WrongTypeNamesLineKeyValueAndRule) {
  const std::string msg = ErrorOf(Replace(kMinimal, "altitude_km: 500", "altitude_km: high"));
  EXPECT_NE(msg.find(path_ + ":5:16: orbit.altitude_km = high: must be a number"), std::string::npos) << msg;
}

TEST_F(ConfigFile, NegativeGainIsRejectedWithItsPath) {
  const std::string msg = ErrorOf(Replace(kMinimal, "P: 0.001", "P: -1"));
  EXPECT_NE(msg.find(":8:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("controller.roll.P = -1: must be within [0, 1e6] N·m/rad"), std::string::npos) << msg;
}

// The metrics section: a rate bound that is not positive names file:line:col, the key and its range.
TEST_F(ConfigFile, NonPositiveRateBoundIsRejectedWithItsPath) {
  const std::string msg = ErrorOf(kMinimal + "metrics:\n  max_rate_deg_s: 0\n");
  EXPECT_NE(msg.find(path_ + ":18:19: metrics.max_rate_deg_s = 0: must be"), std::string::npos) << msg;
  EXPECT_EQ(ErrorOf(kMinimal + "metrics:\n  max_rate_deg_s: .inf\n"), "");  // .inf: no bound
}

TEST_F(ConfigFile, MissingRequiredKey) {
  const std::string msg = ErrorOf(Replace(kMinimal, "duration_s: 100\n", ""));
  EXPECT_NE(msg.find("duration_s = (empty): is required"), std::string::npos) << msg;
}

// A key missing from a section that is itself missing (here `roll` misfiled under `gains:`) points
// at the start of the nearest enclosing map that exists: line 8, column 3 of `controller:`'s body.
TEST_F(ConfigFile, MissingKeyOfAMissingSectionPointsAtTheEnclosingSection) {
  const std::string msg = ErrorOf(Replace(kMinimal, "  roll: {P: 0.001, D_s: 2000, N_rad_s: 1}\n",
                                          "  gains:\n    roll: {P: 0.001, D_s: 2000, N_rad_s: 1}\n"));
  EXPECT_NE(msg.find(path_ + ":8:3: controller.roll.P = (empty): is required"), std::string::npos) << msg;
}

TEST_F(ConfigFile, DurationMustBeWholeNumberOfSteps) {
  const std::string msg = ErrorOf(Replace(kMinimal, "duration_s: 100", "duration_s: 100.2"));
  EXPECT_NE(msg.find(":2:13: duration_s = 100.2: must be a whole multiple of step_s"), std::string::npos) << msg;
}

TEST_F(ConfigFile, BadEpoch) {
  const std::string msg = ErrorOf(Replace(kMinimal, "2016-01-01T00:00:00Z", "2016-13-01T00:00:00Z"));
  EXPECT_NE(msg.find(":1:8: epoch = 2016-13-01T00:00:00Z: expected a UTC ISO-8601 time"), std::string::npos) << msg;
}

TEST_F(ConfigFile, SunSynchronousConflictsWithAnExplicitInclination) {
  const std::string msg =
      ErrorOf(Replace(kMinimal, "  inclination_deg: 60\n", "  inclination_deg: 60\n  sun_synchronous: true\n"));
  EXPECT_NE(msg.find("orbit.inclination_deg = 60: conflicts with sun_synchronous: true"), std::string::npos) << msg;
}

TEST_F(ConfigFile, AllocationLoopNeedsAModelAndNamesAreUnique) {
  std::string msg = ErrorOf(kMinimal + "  - {name: igrf, actuation: allocation}\n");
  EXPECT_NE(msg.find(":17:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("loops[1].model = (empty): an allocation loop needs its on-board field model"), std::string::npos)
      << msg;
  msg = ErrorOf(kMinimal + "  - {name: ideal, actuation: ideal}\n");
  EXPECT_NE(msg.find("loops[1].name = ideal: must be unique"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal + "  - {name: q, model: {model: IGRF12, kind: quadrupol}}\n");
  EXPECT_NE(msg.find("loops[1].model.kind = quadrupol: must be one of reference, centered_dipole"), std::string::npos)
      << msg;
}

TEST_F(ConfigFile, YamlSyntaxErrorHasLineAndColumn) {
  const std::string msg = ErrorOf(Replace(kMinimal, "  altitude_km: 500\n", "  altitude_km: [500\n"));
  EXPECT_NE(msg.find(path_ + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
}

TEST_F(ConfigFile, SetOverridesReachTheConfiguration) {
  const std::string p = Write(kMinimal);
  const ScenarioConfig c = LoadScenarioConfig(
      p, {"orbit.altitude_km=600", "actuators.rods.max_dipole_Am2=30", "disturbances.gravity_gradient=true",
          "orbit.raan_deg=45"});
  EXPECT_DOUBLE_EQ(c.orbit.altitude_m, 600e3);
  EXPECT_DOUBLE_EQ(c.actuators.max_rod_dipole_Am2[0], 30.0);
  EXPECT_TRUE(c.disturbances.gravity_gradient);
  EXPECT_DOUBLE_EQ(c.orbit.raan_rad, 45.0 * kDegToRad);
}

TEST_F(ConfigFile, BadEntryOfAnOverriddenListNamesTheFlag) {
  const std::string flag = "loops=[{name: q, model: {model: IGRF12, kind: quadrupol}}]";
  const std::string msg = ErrorOf(kMinimal, {flag});
  EXPECT_NE(msg.find("--set " + flag + ": loops[0].model.kind = quadrupol: must be one of"), std::string::npos) << msg;
}

// The full 3-2-1 range (docs/conventions.md): roll and yaw within ±180° (both ends: the same angle),
// pitch strictly within ±90°. Truth: the range of the 3-2-1 parametrisation itself.
TEST_F(ConfigFile, CommandAngleOutOfRangeNamesItsOwnKey) {
  std::string msg = ErrorOf(Replace(kMinimal, "yaw_deg: -3", "yaw_deg: -180.5"));
  EXPECT_NE(msg.find(":12:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("commands[0].yaw_deg = -180.5: yaw must be within ±180°"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal, {"commands=[{time_s: 0, roll_deg: 181, pitch_deg: 0, yaw_deg: 0}]"});
  EXPECT_NE(msg.find("commands[0].roll_deg = 181: roll must be within ±180°"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal, {"commands=[{time_s: 0, roll_deg: 0, pitch_deg: 90, yaw_deg: 0}]"});
  EXPECT_NE(msg.find("commands[0].pitch_deg = 90: pitch must be strictly within ±90°"), std::string::npos) << msg;
}

TEST_F(ConfigFile, CommandsAcceptTheFullEulerRange) {
  const ScenarioConfig c = LoadScenarioConfig(
      Write(kMinimal), {"commands=[{time_s: 0, roll_deg: -180, pitch_deg: -89.9, yaw_deg: 180}, "
                        "{time_s: 10, roll_deg: 135, pitch_deg: 89.9, yaw_deg: -95}]"});
  ASSERT_EQ(c.commands.size(), 2u);
  EXPECT_DOUBLE_EQ(c.commands[0].angles_rad[0], -kPi);
  EXPECT_DOUBLE_EQ(c.commands[0].angles_rad[2], kPi);
  EXPECT_DOUBLE_EQ(c.commands[1].angles_rad[1], 89.9 * kDegToRad);
  EXPECT_DOUBLE_EQ(c.commands[1].angles_rad[2], -95 * kDegToRad);
}

TEST_F(ConfigFile, LogDigitsDefaultAndRange) {
  EXPECT_EQ(LoadScenarioConfig(Write(kMinimal)).log_digits, 9);
  EXPECT_EQ(LoadScenarioConfig(Write(kMinimal), {"output.log_digits=17"}).log_digits, 17);
  std::string msg = ErrorOf(kMinimal + "output:\n  log_digits: 18\n");
  EXPECT_NE(msg.find(path_ + ":18:15: output.log_digits = 18: must be an integer within [1, 17]"), std::string::npos)
      << msg;
  msg = ErrorOf(kMinimal, {"output.log_digits=0"});
  EXPECT_NE(msg.find("--set output.log_digits=0: output.log_digits = 0: must be an integer within [1, 17]"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal, {"output.log_digits=9.5"});
  EXPECT_NE(msg.find("output.log_digits = 9.5: must be an integer"), std::string::npos) << msg;
}

// The outer surface (spacecraft.surfaces / spacecraft.box), the atmosphere and the surface-force
// switches: the documented rules of dynamics/disturbances/surfaces_config.hpp,
// environment/environment_config.hpp and ScenarioConfig::Validate, each at its key.
const std::string kPlate =
    "spacecraft:\n"                                                         // line 17
    "  surfaces:\n"                                                         // line 18
    "    - {area_m2: 0.1, normal_B: [1, 0, 0], cp_B_m: [-0.1, 0, 0.02]}\n"  // line 19
    "disturbances:\n"                                                       // line 20
    "  aerodynamic: true\n";                                                // line 21

TEST_F(ConfigFile, SurfacesBoxAndAtmosphereLoadWithTheirDefaults) {
  ScenarioConfig c = LoadScenarioConfig(Write(kMinimal + kPlate));
  ASSERT_EQ(c.spacecraft.surface.Facets().size(), 1u);
  EXPECT_EQ(c.spacecraft.surface.Facets()[0].r_cp_B_m, Eigen::Vector3d(-0.1, 0, 0.02));
  EXPECT_DOUBLE_EQ(c.spacecraft.surface.Facets()[0].drag_coefficient, 2.2);
  EXPECT_TRUE(c.disturbances.aerodynamic);
  EXPECT_EQ(c.environment.atmosphere, AtmosphereModel::kExponential);
  c = LoadScenarioConfig(Write(kMinimal + "spacecraft:\n  box: {dimensions_m: [0.1, 0.1, 0.34], com_offset_B_m: [0, 0, 0.01]}\n"
                                          "disturbances: {solar_radiation: true}\n"
                                          "environment: {atmosphere: harris_priester}\n"));
  EXPECT_EQ(c.spacecraft.surface.Facets().size(), 6u);
  // by_inclination (the default): n = 2 + 4 sin²(60°) = 5 for a 60° orbit.
  EXPECT_TRUE(c.environment.HarrisPriesterByInclination());
  EXPECT_NEAR(c.environment.Atmosphere(60.0 * kDegToRad).harris_priester.cosine_exponent, 5.0, 1e-12);
  c = LoadScenarioConfig(Write(kMinimal + kPlate + "environment: {atmosphere: harris_priester, harris_priester_exponent: 3}\n"));
  EXPECT_EQ(c.environment.Atmosphere(60.0 * kDegToRad).harris_priester.cosine_exponent, 3.0);
  c = LoadScenarioConfig(
      Write(kMinimal + kPlate + "environment: {atmosphere: harris_priester, harris_priester_exponent: by_inclination}\n"));
  EXPECT_NEAR(c.environment.Atmosphere(90.0 * kDegToRad).harris_priester.cosine_exponent, 6.0, 1e-12);
  c = LoadScenarioConfig(Write(kMinimal + kPlate + "environment: {atmosphere: constant, density_kg_m3: 1.0e-12}\n"));
  EXPECT_EQ(c.environment.Atmosphere(0.0).model, AtmosphereModel::kConstant);
  EXPECT_DOUBLE_EQ(c.environment.Atmosphere(0.0).constant_density_kg_m3, 1e-12);
}

TEST_F(ConfigFile, BadSurfaceAndAtmosphereKeysNameTheKeyAndRule) {
  std::string msg = ErrorOf(Replace(kMinimal + kPlate, "normal_B: [1, 0, 0]", "normal_B: [1, 0.1, 0]"));
  EXPECT_NE(msg.find(path_ + ":19:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("spacecraft.surfaces[0].normal_B = "), std::string::npos) << msg;
  EXPECT_NE(msg.find("must be a unit vector (|n| = 1 within 1e-6)"), std::string::npos) << msg;
  msg = ErrorOf(Replace(kMinimal + kPlate, "area_m2: 0.1", "area_m2: -0.1"));
  EXPECT_NE(msg.find("spacecraft.surfaces[0].area_m2 = -0.1: must be within (0, 100] m²"), std::string::npos) << msg;
  msg = ErrorOf(Replace(kMinimal + kPlate, "cp_B_m: [-0.1, 0, 0.02]", "cp_B_m: [-0.1, 0, 0.02], specular: 0.7, diffuse: 0.5"));
  EXPECT_NE(msg.find("spacecraft.surfaces[0].diffuse = 0.5: specular + diffuse must not exceed 1"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal + "disturbances: {aerodynamic: true}\n");
  EXPECT_NE(msg.find("disturbances.aerodynamic = true: needs the spacecraft's outer surface"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal + "disturbances: {solar_radiation: true}\n");
  EXPECT_NE(msg.find("disturbances.solar_radiation = true: needs the spacecraft's outer surface"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal + kPlate + "environment: {atmosphere: msis}\n");
  EXPECT_NE(msg.find(path_ + ":22:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("environment.atmosphere = msis: must be one of exponential, harris_priester, constant"), std::string::npos)
      << msg;
  msg = ErrorOf(kMinimal + kPlate + "environment: {density_kg_m3: 1.0e-12}\n");
  EXPECT_NE(msg.find("environment.density_kg_m3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("atmosphere: constant"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal + kPlate + "environment: {atmosphere: harris_priester, harris_priester_exponent: 7}\n");
  EXPECT_NE(msg.find("environment.harris_priester_exponent = 7: must be within [2, 6], or by_inclination"), std::string::npos)
      << msg;
  msg = ErrorOf(Replace(kMinimal + kPlate, "  surfaces:\n", "  box: {dimensions_m: [0.1, 0.1, 0.34]}\n  surfaces:\n"));
  EXPECT_NE(msg.find("spacecraft.box"), std::string::npos) << msg;
  EXPECT_NE(msg.find("give spacecraft.surfaces or spacecraft.box, not both"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal + "spacecraft:\n  box: {dimensions_m: [0.1, 0.1, 0.34], com_offset_B_m: [0.06, 0, 0]}\n");
  EXPECT_NE(msg.find("spacecraft.box.com_offset_B_m = "), std::string::npos) << msg;
  EXPECT_NE(msg.find("the centre of mass must lie inside the box"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal + "spacecraft:\n  box: {dimensions_m: [0.1, 0.1, 0.34], specular: 0.6, diffuse: 0.6}\n");
  EXPECT_NE(msg.find("spacecraft.box.diffuse = 0.6: specular + diffuse must not exceed 1"), std::string::npos) << msg;
}

TEST_F(ConfigFile, BadSetValueNamesTheFlag) {
  std::string msg = ErrorOf(kMinimal, {"orbit.altitude_km=abc"});
  EXPECT_NE(msg.find("--set orbit.altitude_km=abc: orbit.altitude_km = abc: must be a number"), std::string::npos)
      << msg;
  msg = ErrorOf(kMinimal, {"orbit.altitude_km"});
  EXPECT_NE(msg.find("--set orbit.altitude_km: expected KEY=VALUE"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal, {"orbit.altitude_km.x=3"});
  EXPECT_NE(msg.find("altitude_km is not a section"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal, {"orbit.nonsense=3"});
  EXPECT_NE(msg.find("--set orbit.nonsense=3: orbit.nonsense: unknown key"), std::string::npos) << msg;
}

// List entries are addressed by index in --set, nested too; a bad index or a key of an entry names
// the flag (truth: the values read back, and the flag text in each message).
TEST_F(ConfigFile, SetIndexesIntoLists) {
  const std::string p = Write(kMinimal + "  - {name: q, model: {model: IGRF12, kind: quadrupole}}\n");
  const ScenarioConfig c = LoadScenarioConfig(p, {"loops[1].model.kind=degree", "loops[1].model.degree=3",
                                                  "commands[0].yaw_deg=5", "loops[0].name=truth_only"});
  EXPECT_EQ(c.loops[1].model.kind, FieldModelKind::kDegree);
  EXPECT_EQ(c.loops[1].model.degree, 3);
  EXPECT_DOUBLE_EQ(c.commands[0].angles_rad[2], 5.0 * kDegToRad);
  EXPECT_EQ(c.loops[0].name, "truth_only");
  std::string msg = ErrorOf(kMinimal, {"loops[7].model.degree=3"});
  EXPECT_NE(msg.find("--set loops[7].model.degree=3: loops has 1 entries: index 7 is outside 0..0"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal, {"orbit[0].x=1"});
  EXPECT_NE(msg.find("--set orbit[0].x=1: orbit is not a list in the configuration"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal, {"loops[one].name=x"});
  EXPECT_NE(msg.find("--set loops[one].name=x: loops[one]: a list index is written [N]"), std::string::npos) << msg;
  msg = ErrorOf(kMinimal + "  - {name: q, model: {model: IGRF12, kind: quadrupole}}\n", {"loops[1].model.degre=3"});
  EXPECT_NE(msg.find("--set loops[1].model.degre=3: loops[1].model.degre: unknown key"), std::string::npos) << msg;
}

TEST(PaperConfig, LoadsWithTheSectionFourFiveValues) {
  const ScenarioConfig c = LoadScenarioConfig(kPaperConfig);
  // Paper Section 4.5: I = diag(30, 40, 20), 500 km sun-synchronous, gains, commands roll 5°, yaw −3°.
  EXPECT_EQ(c.spacecraft.inertia_kgm2, (std::array<double, 9>{30, 0, 0, 0, 40, 0, 0, 0, 20}));
  EXPECT_DOUBLE_EQ(c.orbit.altitude_m, 500e3);
  EXPECT_TRUE(c.orbit.sun_synchronous);
  EXPECT_NEAR(c.orbit.circular.inclination_rad * kRadToDeg, 97.40, 0.01);
  EXPECT_DOUBLE_EQ(c.controller.gains[0].P, 0.001);
  EXPECT_DOUBLE_EQ(c.controller.gains[0].D_s, 2000);
  EXPECT_DOUBLE_EQ(c.controller.gains[2].P, 0.0015);
  EXPECT_DOUBLE_EQ(c.controller.gains[2].D_s, 1100);
  ASSERT_EQ(c.commands.size(), 1u);
  EXPECT_NEAR(c.commands[0].angles_rad[0] * kRadToDeg, 5.0, 1e-12);
  EXPECT_NEAR(c.commands[0].angles_rad[2] * kRadToDeg, -3.0, 1e-12);
  ASSERT_EQ(c.loops.size(), 3u);
  EXPECT_EQ(c.loops[1].model.kind, FieldModelKind::kDipole);
  EXPECT_EQ(c.field.truth.model, "IGRF12");
}

}  // namespace
}  // namespace magsim
