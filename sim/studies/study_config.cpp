#include "study_config.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/input_error.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "sim/io/general_format.hpp"

namespace magsim {

StudyFieldConfig ReadStudyField(YamlReader& r, const std::string& default_model, const std::string& default_epoch) {
  StudyFieldConfig c;
  c.model_name = r.String("model", default_model);
  c.epoch_text = r.String("epoch", default_epoch);
  const std::string data_dir = r.String("data_dir", "");
  try {
    c.epoch = ParseUtcIso8601(c.epoch_text, "epoch");
  } catch (const InputError&) {
    r.Fail("epoch", "expected a UTC ISO-8601 time such as 2016-01-01T00:00:00Z");
  }
  c.models = LoadStudyModels(r, c.model_name, data_dir, DecimalYear(c.epoch), "epoch");
  return c;
}

std::shared_ptr<const ModelSet> LoadStudyModels(YamlReader& r, const std::string& model_name,
                                                const std::string& data_dir, double decimal_year,
                                                const std::string& time_key) {
  std::shared_ptr<const CoefficientModel> file;
  try {
    file = LoadModel(model_name, data_dir);
  } catch (const InputError& e) {
    r.Fail("model", e.what());
  }
  try {
    return std::make_shared<const ModelSet>(file, decimal_year);
  } catch (const InputError& e) {
    r.Fail(time_key, e.what());
  }
}

namespace {

// "[lower, upper]" for messages. Appended piece by piece: GCC 12 gives a false -Wrestrict warning
// for `"[" + std::string&&` once inlined here.
std::string Interval(double lower, double upper) {
  std::string text = "[";
  text += FormatDouble(lower);
  text += ", ";
  text += FormatDouble(upper);
  text += "]";
  return text;
}

}  // namespace

std::vector<double> ReadRange(YamlReader& r, const std::string& key, double from, double to, double step,
                              double lower, double upper, std::size_t max_count) {
  YamlReader s = r.Section(key);
  from = s.Number("from", from);
  to = s.Number("to", to);
  step = s.Number("step", step);
  s.RejectUnknownKeys();
  s.Require(std::isfinite(from) && from >= lower && from <= upper, "from", "must be within " + Interval(lower, upper));
  s.Require(std::isfinite(to) && to >= from && to <= upper, "to", "must be within [from, " + FormatDouble(upper) + "]");
  s.Require(std::isfinite(step) && step > 0.0, "step", "must be > 0");
  const double steps = std::round((to - from) / step);
  s.Require(std::fabs(steps * step - (to - from)) <= 1e-9 * std::max(1.0, std::fabs(to)), "step",
            "to − from must be a whole number of steps");
  s.Require(steps + 1 <= static_cast<double>(max_count), "step", "gives more than " + std::to_string(max_count) + " values");
  std::vector<double> values;
  for (long long k = 0; k <= static_cast<long long>(steps); ++k) values.push_back(from + static_cast<double>(k) * step);
  return values;
}

std::vector<double> ReadNumberList(YamlReader& r, const std::string& key, const std::vector<double>& fallback,
                                   double lower, double upper, std::size_t max_count) {
  if (!r.Has(key)) {
    r.StringList(key, {});  // marks the key as read
    return fallback;
  }
  const std::string rule = "must be a list of numbers, e.g. [0, 10, 30]";
  r.Require(r.IsList(key), key, rule);
  // Number-typed scalars only: an element that is a list, a map, quoted or tagged !!str fails.
  const std::vector<std::string> items = r.NumberTexts(key, rule);
  r.Require(items.size() <= max_count, key, "has more than " + std::to_string(max_count) + " values");
  std::vector<double> values;
  for (const std::string& text : items) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    r.Require(ec == std::errc() && end == text.data() + text.size() && std::isfinite(v), key,
              "must be a list of finite numbers (" + QuoteForMessage(text) + " is not one)");
    r.Require(v >= lower && v <= upper, key, "every value must be within " + Interval(lower, upper));
    values.push_back(v);
  }
  return values;
}

double ReadBounded(YamlReader& r, const std::string& key, double fallback, double lower, double upper) {
  const double v = r.Number(key, fallback);
  r.Require(std::isfinite(v) && v >= lower && v <= upper, key,
            "must be within " + Interval(lower, upper));
  return v;
}

int ReadBoundedInteger(YamlReader& r, const std::string& key, int fallback, int lower, int upper) {
  const int v = r.Integer(key, fallback);
  r.Require(v >= lower && v <= upper, key, "must be an integer within [" + std::to_string(lower) + ", " + std::to_string(upper) + "]");
  return v;
}

}  // namespace magsim
