// The slowest configurations the checked YAML reader (sim/io/yaml_document.hpp) accepts or refuses:
// the bound behind "every configuration up to the cap is accepted or refused within a fraction of a
// second" (README, Guarantees).
//   BM_YamlDocument/0   one plain scalar filling the 256 KiB cap (accepted: yaml-cpp's slowest
//                       scan per byte)
//   BM_YamlDocument/1   a list of 19 999 numbers, 20 000 nodes: the node budget (accepted)
//   BM_YamlDocument/2   ten levels of ten aliases each, 10^10 nodes expanded (refused at the budget)
//   BM_YamlDocument/3   a 256 KiB list of numbers, 131 000 nodes (refused at the budget)
//   BM_YamlLoad/0..3    the comparator in the same process: yaml-cpp's YAML::Load of the same text
//                       without the check (for /2 it builds the shared graph; the walks that follow
//                       are what never ends). Check cost = the ratio of the medians.
#include <benchmark/benchmark.h>

#include <string>

#include "core/input_error.hpp"
#include "core/input_file.hpp"
#include "sim/io/yaml_document.hpp"

namespace {

std::string Document(int kind) {
  switch (kind) {
    case 0: return "x: " + std::string(magsim::kMaxConfigFileBytes - 4, 'a') + "\n";
    case 1: {
      std::string t = "[";
      for (int i = 0; i < 19999; ++i) t += i ? ",1" : "1";
      return t + "]\n";
    }
    case 2: {
      std::string t = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
      for (int level = 1; level <= 10; ++level) {
        // Appends only: GCC 12 warns falsely (-Wrestrict) on "a" + std::string once inlined.
        const std::string name = std::to_string(level), previous = std::to_string(level - 1);
        t.append("a").append(name).append(": &a").append(name).append(" [");
        for (int k = 0; k < 10; ++k) t.append(k ? ", *a" : "*a").append(previous);
        t += "]\n";
      }
      return t;
    }
    default: {
      std::string t = "[1";
      while (t.size() + 3 < magsim::kMaxConfigFileBytes) t += ",1";
      return t + "]\n";
    }
  }
}

void BM_YamlDocument(benchmark::State& state) {
  const std::string text = Document(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(magsim::ParseYamlDocument(text, "bench.yaml").IsDefined());
    } catch (const magsim::InputError&) {
    }
  }
}
BENCHMARK(BM_YamlDocument)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_YamlLoad(benchmark::State& state) {
  const std::string text = Document(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(YAML::Load(text).IsDefined());
}
BENCHMARK(BM_YamlLoad)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
