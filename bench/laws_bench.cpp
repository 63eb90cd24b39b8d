// Per-call cost of the control/laws kernels next to the paper's PD law (control/pd_attitude_law.hpp),
// the comparator, all in one process. Each call works on the next of 1024 precomputed random
// inputs so that nothing is constant-folded and the inputs stay in cache for every benchmark alike.
// scripts/laws_bench_table.py runs them with repetitions and prints medians and ratios.
//   BM_LawsPdAttitudeLaw          the paper's filtered PD: PdAttitudeLaw::Sample (comparator)
//   BM_LawsQuaternionPd           QuaternionPdLaw::Evaluate, no compensation, reference given
//   BM_LawsQuaternionPdCompensated  the same with the gyroscopic compensation
//   BM_LawsOrbitalTarget          OrbitalTarget::At (a 3-2-1 offset) from R_OI and w_OI_O
//   BM_LawsTwoVectorTarget        NadirDirections + TwoVectorTarget::At (rate analytic)
//   BM_LawsMagneticOnlyDipole     MagneticOnlyDipole_B_Am2
//   BM_LawsMomentumBiasPointing   MomentumBiasPointing (roll/yaw through the bias, pitch by the wheel)
//   BM_LawsSpinUpWheelTorque      SpinUpWheelTorque_Nm
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/laws/attitude_targets.hpp"
#include "control/laws/magnetic_only.hpp"
#include "control/laws/momentum_bias.hpp"
#include "control/laws/quaternion_pd.hpp"
#include "control/laws/pd_attitude_law.hpp"
#include "core/constants.hpp"
#include "sensors/measurement.hpp"

namespace {

constexpr std::size_t kInputs = 1024;  // a power of two: the index wraps with a mask

struct Inputs {
  std::vector<Eigen::Quaterniond> q;
  std::vector<Eigen::Vector3d> w, b, T, r, v, angles;
  std::vector<double> h;
  Inputs() {
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::size_t i = 0; i < kInputs; ++i) {
      q.push_back(Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized());
      w.emplace_back(0.01 * g(rng), 0.01 * g(rng), 0.01 * g(rng));
      b.emplace_back(3e-5 * g(rng), 3e-5 * g(rng), 3e-5 * g(rng));
      T.emplace_back(1e-4 * g(rng), 1e-4 * g(rng), 1e-4 * g(rng));
      const Eigen::Vector3d r_hat = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      const Eigen::Vector3d t_hat = r_hat.cross(Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
      r.push_back(6.9e6 * r_hat);
      v.push_back(7.6e3 * t_hat);
      angles.emplace_back(0.1 * g(rng), 0.1 * g(rng), 0.1 * g(rng));
      h.push_back(-0.5 + 0.01 * g(rng));
    }
  }
};

const Inputs& Data() {
  static const Inputs inputs;
  return inputs;
}

const Eigen::Matrix3d kInertia = Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal();

/// The timed loop of every benchmark: call(i) on input i = 0, 1, … (wrapping), result kept.
template <class Call>
void CycleInputs(benchmark::State& state, Call&& call) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(call(i));
    i = (i + 1) & (kInputs - 1);
  }
}

void BM_LawsPdAttitudeLaw(benchmark::State& state) {
  const Inputs& d = Data();
  const std::array<magsim::PdGains, 3> gains{{{0.001, 2000.0, 1.0}, {0.0015, 1100.0, 1.0}, {0.0015, 1100.0, 1.0}}};
  magsim::PdAttitudeLaw law(gains, 0.5, false, Eigen::Vector3d::Zero());
  magsim::Measurement m;
  const Eigen::Vector3d command = Eigen::Vector3d::Zero();
  CycleInputs(state, [&](std::size_t i) {
    m.attitude_est_rad = d.angles[i];
    return law.Sample(m, command, 0.0);
  });
}

void QuaternionPd(benchmark::State& state, bool compensation) {
  const Inputs& d = Data();
  magsim::QuaternionPdConfig config;
  config.gyroscopic_compensation = compensation;
  const magsim::QuaternionPdLaw law(config, kInertia);
  magsim::QuaternionPdInput in;
  in.reference.w_RI_R_rad_s = Eigen::Vector3d(0.0, -1.1e-3, 0.0);
  CycleInputs(state, [&](std::size_t i) {
    in.q_IB = d.q[i];
    in.w_BI_B_rad_s = d.w[i];
    in.reference.q_IR = d.q[(i + 1) & (kInputs - 1)];
    return law.Evaluate(in);
  });
}
void BM_LawsQuaternionPd(benchmark::State& state) { QuaternionPd(state, false); }
void BM_LawsQuaternionPdCompensated(benchmark::State& state) { QuaternionPd(state, true); }

void BM_LawsOrbitalTarget(benchmark::State& state) {
  const Inputs& d = Data();
  magsim::OrbitalTargetConfig config;
  config.yaw_rad = 2.0;
  config.pitch_rad = -0.3;
  const magsim::OrbitalTarget target(config);
  std::vector<magsim::OrbitalFrame> frames;
  for (std::size_t k = 0; k < kInputs; ++k) {
    frames.push_back(magsim::OrbitalFrame{d.q[k].toRotationMatrix(), Eigen::Vector3d(0.0, -1.1e-3, 0.0)});
  }
  CycleInputs(state, [&](std::size_t i) { return target.At(frames[i]); });
}

void BM_LawsTwoVectorTarget(benchmark::State& state) {
  const Inputs& d = Data();
  const magsim::TwoVectorTarget target(magsim::TwoVectorTargetConfig{});
  CycleInputs(state, [&](std::size_t i) {
    const Eigen::Vector3d a = -magsim::kEarthMu_m3_s2 / std::pow(d.r[i].norm(), 3) * d.r[i];
    return target.At(magsim::NadirDirections(d.r[i], d.v[i], a));
  });
}

void BM_LawsMagneticOnlyDipole(benchmark::State& state) {
  const Inputs& d = Data();
  CycleInputs(state, [&](std::size_t i) { return magsim::MagneticOnlyDipole_B_Am2(d.T[i], d.b[i]); });
}

void BM_LawsMomentumBiasPointing(benchmark::State& state) {
  const Inputs& d = Data();
  const magsim::MomentumBiasPointingConfig config;
  CycleInputs(state, [&](std::size_t i) {
    return magsim::MomentumBiasPointing(config, magsim::MomentumBiasInput{d.q[i], d.w[i]});
  });
}

void BM_LawsSpinUpWheelTorque(benchmark::State& state) {
  const Inputs& d = Data();
  const magsim::WheelSpinUpConfig config;
  CycleInputs(state, [&](std::size_t i) { return magsim::SpinUpWheelTorque_Nm(config, d.h[i]); });
}

BENCHMARK(BM_LawsPdAttitudeLaw);
BENCHMARK(BM_LawsQuaternionPd);
BENCHMARK(BM_LawsQuaternionPdCompensated);
BENCHMARK(BM_LawsOrbitalTarget);
BENCHMARK(BM_LawsTwoVectorTarget);
BENCHMARK(BM_LawsMagneticOnlyDipole);
BENCHMARK(BM_LawsMomentumBiasPointing);
BENCHMARK(BM_LawsSpinUpWheelTorque);

}  // namespace
