#include "statistics.hpp"

#include <algorithm>
#include <cmath>

#include "sim/io/json_writer.hpp"

namespace magsim::mc {

void WriteDistribution(JsonWriter& j, const std::string& key, const Distribution& d) {
  j.BeginObject(key)
      .Integer("count", d.count)
      .Number("mean", d.mean)
      .Number("std", d.std_dev)
      .Number("min", d.min)
      .Number("p5", d.p5)
      .Number("p25", d.p25)
      .Number("median", d.median)
      .Number("p75", d.p75)
      .Number("p95", d.p95)
      .Number("max", d.max)
      .EndObject();
}

double Quantile(const std::vector<double>& sorted, double q) {
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= sorted.size()) return sorted.back();
  const double frac = pos - static_cast<double>(i);
  return sorted[i] + frac * (sorted[i + 1] - sorted[i]);
}

Distribution Describe(std::vector<double> values) {
  Distribution d;
  d.count = static_cast<long long>(values.size());
  if (values.empty()) {
    const double nan = std::nan("");
    d.mean = d.std_dev = d.min = d.p5 = d.p25 = d.median = d.p75 = d.p95 = d.max = nan;
    return d;
  }
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (double v : values) sum += v;
  d.mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (double v : values) squares += (v - d.mean) * (v - d.mean);
  d.std_dev = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
  d.min = values.front();
  d.max = values.back();
  d.p5 = Quantile(values, 0.05);
  d.p25 = Quantile(values, 0.25);
  d.median = Quantile(values, 0.5);
  d.p75 = Quantile(values, 0.75);
  d.p95 = Quantile(values, 0.95);
  return d;
}

Histogram MakeHistogram(const std::vector<double>& values, int bins) {
  Histogram h;
  if (values.empty()) return h;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  h.low = Quantile(sorted, 0.01);
  h.high = Quantile(sorted, 0.99);
  const int n = h.high > h.low ? bins : 1;
  h.counts.assign(static_cast<std::size_t>(n), 0);
  const double width = h.high > h.low ? (h.high - h.low) / n : 1.0;
  for (double v : sorted) {
    if (v < h.low) {
      ++h.below;
    } else if (v > h.high) {
      ++h.above;
    } else {
      const int bin = std::min(n - 1, static_cast<int>((v - h.low) / width));  // v = high goes in the last bin
      ++h.counts[static_cast<std::size_t>(bin)];
    }
  }
  return h;
}

}  // namespace magsim::mc
