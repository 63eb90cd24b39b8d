// The resolved-configuration echo (sim/config/yaml_echo.hpp, OUT/scenario.yaml) and the schema's
// other readers. Truths: re-running the echo reproduces the run's logs and summary byte for byte
// (the property the echo exists for), the echo of the echo is the same text (a fixed point), a
// written number reads back to the same SI bits (over random values and units), and the generated
// reference lists every key of every case.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "core/units.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/config/written_number.hpp"
#include "sim/outputs/run_writer.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

namespace fs = std::filesystem;
using magsim_test::ReadText;
using magsim_test::TempDir;

std::string Config(const std::string& name) { return std::string(MAGSIM_SOURCE_DIR) + "/configs/" + name; }

// Every file the first run wrote except summary.json (its wall time differs) and the echo itself,
// which is compared separately.
void ExpectRerunReproduces(const std::string& config, const std::vector<std::string>& sets) {
  const TempDir dir;
  const fs::path first = dir.path() / "first", second = dir.path() / "second";
  RunAndWrite(LoadScenarioConfig(config, sets), first.string());
  const std::string echo = (first / "scenario.yaml").string();
  RunAndWrite(LoadScenarioConfig(echo), second.string());
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(first)) {
    const std::string name = entry.path().filename().string();
    if (name == "summary.json") continue;
    EXPECT_EQ(ReadText(entry.path().string()), ReadText((second / name).string())) << config << ": " << name;
    ++compared;
  }
  EXPECT_GE(compared, 3) << config;  // at least the echo, summary.csv and one log
}

TEST(ScenarioEcho, RerunningTheEchoReproducesEveryShippedScenario) {
  ExpectRerunReproduces(Config("paper_maneuver.yaml"), {"duration_s=600"});
  ExpectRerunReproduces(Config("cubesat_detumble.yaml"), {"duration_s=600"});
  ExpectRerunReproduces(Config("detumble_then_point.yaml"), {"duration_s=600"});
  ExpectRerunReproduces(Config("wheel_unloading.yaml"), {"duration_s=600"});
  ExpectRerunReproduces(Config("cubesat_3u_disturbances.yaml"), {"duration_s=600"});
  ExpectRerunReproduces(Config("microsat_disturbances.yaml"), {"duration_s=600"});
  // The acquisition exits and sections (spin_up, momentum_bias): 2 h reaches the capture mode.
  ExpectRerunReproduces(Config("momentum_bias_acquisition.yaml"), {"duration_s=7200"});
  // Harris–Priester with its exponent by inclination, a facet list and a constant density.
  ExpectRerunReproduces(Config("microsat_disturbances.yaml"), {"duration_s=300", "environment.atmosphere=harris_priester"});
  ExpectRerunReproduces(Config("cubesat_3u_disturbances.yaml"),
                        {"duration_s=300", "spacecraft.box=null", "environment.atmosphere=constant",
                         "environment.density_kg_m3=1e-12",
                         "spacecraft.surfaces=[{area_m2: 0.03, normal_B: [0, 0.6, 0.8], cp_B_m: [0, 0.1, 0], specular: 0.5}]"});
}

TEST(ScenarioEcho, RerunningTheEchoReproducesEveryOrbitTypeAndSensorErrors) {
  // Keplerian with a mean anomaly (converted on load: the echo keeps the key as given).
  ExpectRerunReproduces(Config("paper_maneuver.yaml"),
                        {"duration_s=300", "orbit={type: keplerian, altitude_km: 480.5, eccentricity: 0.013, "
                                           "inclination_deg: 51.6, raan_deg: 33.3, mean_anomaly_deg: 201.7}"});
  // A TLE from a catalogue file, relative to the configuration (the echo writes its absolute path).
  ExpectRerunReproduces(Config("paper_maneuver.yaml"),
                        {"duration_s=300", "epoch=2006-06-27T00:00:00Z",
                         "orbit={type: tle, tle_file: leo_sample.tle, tle_name: CBERS 2}"});
  // Sensor errors with a noise seed, a magnetometer loop, quantised duty-cycled rods.
  ExpectRerunReproduces(Config("paper_maneuver.yaml"),
                        {"duration_s=300", "seed=18446744073709551615", "sensors.magnetometer.noise_nT=137.3",
                         "sensors.magnetometer.misalignment_deg=[0.3, -0.17, 1]", "sensors.attitude.noise_deg=0.01",
                         "actuators.rods.max_dipole_Am2=[30, 20, 10.5]", "actuators.rods.resolution_Am2=0.01",
                         "actuators.rods.duty_cycle=0.8", "controller.control_period_s=1",
                         "loops=[{name: dipole, model: {model: IGRF12, kind: dipole}}, "
                         "{name: igrf, model: {model: IGRF12, kind: degree, degree: 9}}, {name: mag, field: magnetometer}]"});
}

TEST(ScenarioEcho, TheEchoOfTheEchoIsTheSameText) {
  for (const char* name : {"paper_maneuver.yaml", "detumble_then_point.yaml", "wheel_unloading.yaml", "cubesat_detumble.yaml",
                           "momentum_bias_acquisition.yaml"}) {
    const TempDir dir;
    const ScenarioConfig c = LoadScenarioConfig(Config(name));
    const std::string echo = dir.Write("echo.yaml", ScenarioYaml(c));
    EXPECT_EQ(ScenarioYaml(LoadScenarioConfig(echo)), ReadText(echo)) << name;
  }
}

// value_SI = text · to_si must give the same bits for every configured value: 2·10⁴ random values
// over twelve decades in each unit that converts (degrees, nT, km) and in SI.
TEST(ScenarioEcho, WrittenNumbersReadBackToTheSameSiBits) {
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-6, 6);
  int checked = 0;
  for (const schema::Unit& unit : {units::kDegrees, units::kNanotesla, units::kKilometres, units::kSeconds}) {
    for (int i = 0; i < 5000; ++i) {
      const double typed = mantissa(rng) * std::pow(10.0, exponent(rng));
      const double si = typed * unit.to_si;  // what the loader stores
      const std::string text = config::WrittenNumber(si, unit.to_si);
      ASSERT_EQ(std::strtod(text.c_str(), nullptr) * unit.to_si, si) << typed << " " << unit.text << " → " << text;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 20000);
  // Typed values come back as typed, not as rad·180/π.
  EXPECT_EQ(config::WrittenNumber(30.0 * kDegToRad, kDegToRad), "30");
  EXPECT_EQ(config::WrittenNumber(-3.0 * kDegToRad, kDegToRad), "-3");
  EXPECT_EQ(config::WrittenNumber(500.0 * 1000.0, 1000.0), "500");
  EXPECT_EQ(config::WrittenNumber(std::numeric_limits<double>::infinity(), 1.0), ".inf");
}

TEST(ScenarioEcho, AKeyOfAnotherCaseNamesThatCase) {
  const auto error = [](const std::vector<std::string>& sets) {
    try {
      LoadScenarioConfig(Config("paper_maneuver.yaml"), sets);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error({"orbit.eccentricity=0.1"}).find("orbit.eccentricity: is used only with orbit.type: keplerian"),
            std::string::npos);
  EXPECT_NE(error({"loops=[{name: a, actuation: ideal, field: model}]"}).find("loops[0].field: is used only with actuation: allocation"),
            std::string::npos);
  EXPECT_NE(error({"field.truth.degree=3"}).find("field.truth.degree: is used only with kind: degree"), std::string::npos);
  EXPECT_EQ(error({"orbit.eccentricity=0.1"}).rfind("--set orbit.eccentricity=0.1: ", 0), 0u);
}

TEST(ScenarioEcho, TheReferenceListsEveryKeyOfEveryCase) {
  const std::string doc = ConfigurationReference();
  for (const char* key : {"`epoch`", "`orbit.type`", "`orbit.eccentricity`", "`orbit.tle_file`", "`orbit.altitude_km`",
                          "`spacecraft.inertia_kgm2`", "`controller.roll.P`", "`commands[].yaw_deg`",
                          "`actuators.rods.max_dipole_Am2`", "`actuators.wheel.max_momentum_Nms`", "`allocation.method`",
                          "`sensors.magnetometer.noise_nT`", "`sensors.attitude.noise_deg`", "`disturbances.gravity_gradient`",
                          "`field.truth.kind`", "`loops[].model.degree`", "`modes[].exit.rate_below_deg_s`", "`bdot.gain`",
                          "`unloading.max_offset_deg`", "`penalty.reference`", "`output.log_digits`", "`metrics.settling_band_deg`"}) {
    EXPECT_NE(doc.find(key), std::string::npos) << key;
  }
  EXPECT_NE(doc.find("(with `orbit.type: keplerian`)"), std::string::npos);
  EXPECT_NE(doc.find("`eq24`: paper Eq. 24"), std::string::npos);  // registry entries with their doc lines
}

}  // namespace
}  // namespace magsim
