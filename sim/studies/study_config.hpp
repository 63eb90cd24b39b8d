#pragma once
/// YAML readers shared by the study configurations (docs/studies.md lists every key). All readers
/// convert the edge units (km, deg, ISO-8601) to SI once and fail with file:line:column, key and rule.
#include <memory>
#include <string>
#include <vector>

#include "core/time.hpp"
#include "environment/track_fields.hpp"
#include "sim/io/yaml_reader.hpp"

namespace magsim {

/// Keys `model` (coefficient file name or path), `epoch` (UTC ISO-8601) and `data_dir`.
struct StudyFieldConfig {
  std::string model_name;
  std::string epoch_text;
  UtcTime epoch;
  std::shared_ptr<const ModelSet> models;  ///< the file at DecimalYear(epoch)
};

/// Reads the three keys (defaults given) and loads the model, failing at `epoch` when the epoch is
/// outside the model's validity window.
StudyFieldConfig ReadStudyField(YamlReader& r, const std::string& default_model, const std::string& default_epoch);

/// Loads the coefficient file `model_name` (searched as LoadModel does, `data_dir` first) and its
/// coefficients at `decimal_year`. A file that cannot be found or read fails at key `model`; a
/// time outside the model's validity window fails at `time_key`.
std::shared_ptr<const ModelSet> LoadStudyModels(YamlReader& r, const std::string& model_name,
                                                const std::string& data_dir, double decimal_year,
                                                const std::string& time_key);

/// A sweep `key: {from: A, to: B, step: S}` in the key's unit; the values A, A+S, …, B (B − A must
/// be a whole number of steps). Each value must lie in [lower, upper]; at most max_count values.
std::vector<double> ReadRange(YamlReader& r, const std::string& key, double from, double to, double step,
                              double lower, double upper, std::size_t max_count = 100000);

/// A list `key: [v1, v2, …]` of finite numbers, each within [lower, upper], at most max_count of
/// them (an empty list is allowed); `fallback` when the key is absent.
std::vector<double> ReadNumberList(YamlReader& r, const std::string& key, const std::vector<double>& fallback,
                                   double lower, double upper, std::size_t max_count);

/// A number within [lower, upper].
double ReadBounded(YamlReader& r, const std::string& key, double fallback, double lower, double upper);

/// An integer within [lower, upper].
int ReadBoundedInteger(YamlReader& r, const std::string& key, int fallback, int lower, int upper);

}  // namespace magsim
