// Attitude-determination speed. Target: a 24 h MEKF loop at 1 Hz ≤ 1 s for three loops.
//   BM_MekfStep             one filter step: gyro propagation + a sun-sensor and a magnetometer
//                           unit-vector update (Joseph form), inputs precomputed
//   BM_MekfDayThreeLoops    three filters × 86 400 steps (24 h at 1 Hz), the target case
//   BM_Quest/N, BM_DavenportQ/N, BM_Triad   the snapshot solvers on N noisy vectors
//   BM_QuestHalfTurn/2      QUEST beyond 145°, where it solves again in three turned frames
//   BM_GyroSample, BM_CoarseSunRead, BM_FineSunRead   the sensor models per sample
// The comparator in the same process is BM_DetumbleThenPoint (bench/modes_bench.cpp): a whole 24 h
// three-loop closed-loop run; BM_MekfDayThreeLoops / BM_DetumbleThenPoint is what three filters
// would add to such a run. The inputs come from a tumbling truth with noisy sensors, made once.
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "core/random_stream.hpp"
#include "core/rotation_vector.hpp"
#include "estimation/mekf.hpp"
#include "estimation/quest.hpp"
#include "estimation/triad.hpp"
#include "sensors/gyro.hpp"
#include "sensors/sun_sensor.hpp"

namespace {

constexpr int kDaySteps = 86400;

struct StepInputs {
  Eigen::Vector3d w_meas_B_rad_s;
  magsim::VectorObservation sun;
  magsim::VectorObservation field;
};

Eigen::Vector3d Noisy(const Eigen::Vector3d& b, double sigma, magsim::RandomStream& rng) {
  const Eigen::Vector3d n(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
  return (b + sigma * (n - n.dot(b) * b)).normalized();
}

/// 24 h of 1 Hz inputs: a body tumbling at 0.02 rad/s, a gyro with ARW 0.1 °/√h and RRW 1 °/h^1.5,
/// a sun vector (σ 2 mrad) and a field vector (σ 10 mrad) with fixed references.
const std::vector<StepInputs>& DayInputs() {
  static const std::vector<StepInputs> inputs = [] {
    magsim::RandomStream rng(1, "bench_truth"), gyro_noise(1, "gyro");
    magsim::GyroConfig gc;
    gc.arw_deg_per_sqrt_h = 0.1;
    gc.rrw_deg_per_h_1p5 = 1.0;
    gc.initial_bias_deg_h = {20.0, -10.0, 5.0};
    gc.sample_period_s = 1.0;
    magsim::Gyro gyro(gc);
    Eigen::Quaterniond q = Eigen::Quaterniond(0.3, -0.5, 0.2, 0.8).normalized();
    const Eigen::Vector3d w(0.012, -0.01, 0.0125);
    const Eigen::Vector3d sun_I = Eigen::Vector3d(0.3, 0.9, -0.2).normalized();
    const Eigen::Vector3d field_I = Eigen::Vector3d(-0.6, 0.1, 0.75).normalized();
    std::vector<StepInputs> v;
    v.reserve(kDaySteps);
    for (int k = 0; k < kDaySteps; ++k) {
      q = (q * magsim::QuaternionFromRotationVector(w)).normalized();
      const magsim::GyroReading g = gyro.Sample(k + 1.0, w, gyro_noise);
      v.push_back({g.w_B_rad_s, {Noisy(q.conjugate() * sun_I, 2e-3, rng), sun_I, 2e-3},
                   {Noisy(q.conjugate() * field_I, 1e-2, rng), field_I, 1e-2}});
    }
    return v;
  }();
  return inputs;
}

magsim::Mekf StartedFilter() {
  magsim::MekfConfig c;
  c.gyro_arw_rad_per_sqrt_s = magsim::RadPerSqrtSFromDegPerSqrtH(0.1);
  c.gyro_rrw_rad_per_s_1p5 = magsim::RadPerS1p5FromDegPerH1p5(1.0);
  c.magnetometer_model_error_sigma_rad = 5e-3;
  magsim::Mekf filter(c);
  const StepInputs& first = DayInputs().front();
  filter.InitialiseFromTriad(first.sun, first.field);
  return filter;
}

inline void Step(magsim::Mekf& filter, const StepInputs& in) {
  filter.Propagate(in.w_meas_B_rad_s, 1.0);
  filter.UpdateVector(in.sun);
  filter.UpdateMagnetometer(in.field);
}

void BM_MekfStep(benchmark::State& state) {
  const std::vector<StepInputs>& inputs = DayInputs();
  magsim::Mekf filter = StartedFilter();
  std::size_t k = 0;
  for (auto _ : state) {
    Step(filter, inputs[k]);
    benchmark::DoNotOptimize(filter.q_IB().coeffs().data());
    if (++k == inputs.size()) k = 0;
  }
}
BENCHMARK(BM_MekfStep);

void BM_MekfDayThreeLoops(benchmark::State& state) {
  const std::vector<StepInputs>& inputs = DayInputs();
  for (auto _ : state) {
    for (int loop = 0; loop < 3; ++loop) {
      magsim::Mekf filter = StartedFilter();
      for (const StepInputs& in : inputs) Step(filter, in);
      benchmark::DoNotOptimize(filter.q_IB().coeffs().data());
    }
  }
  state.counters["ns_per_step"] = benchmark::Counter(3.0 * kDaySteps * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MekfDayThreeLoops)->Unit(benchmark::kMillisecond)->UseRealTime();

/// n noisy vectors seen at an attitude 100° from the reference frame (|q_4| = 0.65), or 168° from it
/// (|q_4| = 0.10 < kQuestMinScalar: QUEST solves in three more frames).
std::vector<magsim::VectorObservation> SnapshotObservations(int n, bool half_turn = false) {
  magsim::RandomStream rng(2, "bench_snapshot");
  const Eigen::Quaterniond q = Eigen::Quaterniond(half_turn ? 0.1 : 0.82, 0.7, -0.3, 0.6).normalized();
  std::vector<magsim::VectorObservation> obs;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d r = Eigen::Vector3d(rng.Gaussian(), rng.Gaussian(), rng.Gaussian()).normalized();
    obs.push_back({Noisy(q.conjugate() * r, 1e-3 * (i + 1), rng), r, 1e-3 * (i + 1)});
  }
  return obs;
}

void BM_Quest(benchmark::State& state) {
  const std::vector<magsim::VectorObservation> obs = SnapshotObservations(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(magsim::Quest(obs));
}
BENCHMARK(BM_Quest)->Arg(2)->Arg(4);

void BM_QuestHalfTurn(benchmark::State& state) {
  const std::vector<magsim::VectorObservation> obs = SnapshotObservations(static_cast<int>(state.range(0)), true);
  for (auto _ : state) benchmark::DoNotOptimize(magsim::Quest(obs));
}
BENCHMARK(BM_QuestHalfTurn)->Arg(2);

void BM_DavenportQ(benchmark::State& state) {
  const std::vector<magsim::VectorObservation> obs = SnapshotObservations(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(magsim::DavenportQ(obs));
}
BENCHMARK(BM_DavenportQ)->Arg(2)->Arg(4);

void BM_Triad(benchmark::State& state) {
  const std::vector<magsim::VectorObservation> obs = SnapshotObservations(2);
  for (auto _ : state) benchmark::DoNotOptimize(magsim::Triad(obs[0], obs[1]));
}
BENCHMARK(BM_Triad);

void BM_GyroSample(benchmark::State& state) {
  magsim::GyroConfig c;
  c.arw_deg_per_sqrt_h = 0.1;
  c.rrw_deg_per_h_1p5 = 1.0;
  c.resolution_deg_s = 1e-4;
  magsim::Gyro gyro(c);
  magsim::RandomStream noise(3, "gyro");
  const Eigen::Vector3d w(0.01, -0.02, 0.03);
  double t = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(gyro.Sample(t += 0.1, w, noise));
}
BENCHMARK(BM_GyroSample);

void BM_CoarseSunRead(benchmark::State& state) {
  magsim::CoarseSunSensorConfig c;
  c.head_normals_B = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                      -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
  c.noise = 0.01;
  const magsim::CoarseSunSensor sensor(c);
  magsim::RandomStream noise(4, "css");
  const Eigen::Vector3d s = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (auto _ : state) benchmark::DoNotOptimize(sensor.Read(0.0, s, 1.0, noise));
}
BENCHMARK(BM_CoarseSunRead);

void BM_FineSunRead(benchmark::State& state) {
  magsim::FineSunSensorConfig c;
  c.noise_rad = 1e-4;
  c.resolution_rad = 1e-5;
  const magsim::FineSunSensor sensor(c);
  magsim::RandomStream noise(5, "fss");
  const Eigen::Vector3d s = Eigen::Vector3d(0.1, -0.2, 0.9).normalized();
  for (auto _ : state) benchmark::DoNotOptimize(sensor.Read(0.0, s, 1.0, noise));
}
BENCHMARK(BM_FineSunRead);

}  // namespace
