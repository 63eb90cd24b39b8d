#pragma once
/// Distribution summaries of penalty samples: moments, order statistics and a histogram.
#include <string>
#include <vector>

namespace magsim {
class JsonWriter;
}

namespace magsim::mc {

struct Distribution {
  long long count{0};
  double mean{0}, std_dev{0}, min{0}, p5{0}, p25{0}, median{0}, p75{0}, p95{0}, max{0};  ///< NaN when count = 0
};

/// Quantile of sorted values by linear interpolation between order statistics (Hyndman & Fan type
/// 7, numpy's default): position q·(n−1). `sorted` must be non-empty.
double Quantile(const std::vector<double>& sorted, double q);

/// Mean, sample standard deviation (n − 1; 0 for one value) and quantiles. Non-finite values must
/// have been removed by the caller (it decides what a failed run is).
Distribution Describe(std::vector<double> values);

/// Writes `key: {count, mean, std, min, p5, p25, median, p75, p95, max}` (NaN as null), as the
/// summary.json files of `mc` and of the `sensor_sweep` study show a distribution.
void WriteDistribution(JsonWriter& j, const std::string& key, const Distribution& d);

/// Equal-width bins over [p1, p99] of the values, with the outliers counted below/above the range
/// (a diverging loop's penalty of thousands of percent would otherwise squash every bin into one).
struct Histogram {
  double low{0}, high{0};
  std::vector<long long> counts;
  long long below{0}, above{0};
};
Histogram MakeHistogram(const std::vector<double>& values, int bins);

}  // namespace magsim::mc
