#include "campaign_spec.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "orbits/sgp4.hpp"
#include "orbits/tle.hpp"
#include "core/input_error.hpp"
#include "core/input_file.hpp"
#include "sim/io/general_format.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/io/yaml_document.hpp"
#include "sim/io/yaml_reader.hpp"

namespace magsim::mc {
namespace {

namespace fs = std::filesystem;

// A YAML value as runs.csv shows it: scalars as written, sequences in flow style ([1, 2, 3]);
// nothing for a map.
std::optional<std::string> ValueText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  if (n.IsSequence()) {
    YAML::Emitter e;
    e << YAML::Flow << n;
    return std::string(e.c_str());
  }
  return std::nullopt;
}

// A YAML value as `--set` text, which the scenario parses again: a quoted or tagged scalar keeps its
// quotes or tag, so that the scenario's type rule sees what the file said ("100" stays text).
std::optional<std::string> OverrideText(const YAML::Node& n) {
  if (!n.IsScalar() || n.Tag() == "?") return ValueText(n);
  if (n.Tag() == "!") {  // quoted: single quotes, an embedded ' doubled
    std::string quoted = "'";
    for (char c : n.Scalar()) quoted += c == '\'' ? std::string("''") : std::string(1, c);
    return quoted + "'";
  }
  return YamlTagText(n) + " " + n.Scalar();
}

const char* const kScalarRule = "must be a scalar or a list of scalars";

// A required non-empty text: the Monte Carlo spec's file names, labels and keys.
std::string RequiredText(YamlReader& r, const std::string& key) {
  const std::string t = r.String(key, "");
  if (t.empty()) r.Fail(key, "must be a non-empty text");
  return t;
}

// One value of a choice or grid: a plain value of the entry's `key`, or a {label, set} group.
ChoiceValue ReadChoiceValue(YamlReader& item, const std::string& key) {
  ChoiceValue v;
  if (item.node().IsMap()) {
    item.RequireOnlyKeys({"label", "set"});
    if (!item.Has("label")) item.FailHere("a group of overrides needs a label (it is what runs.csv records)");
    v.label = RequiredText(item, "label");
    const std::string set_rule = "must be a non-empty map of dotted keys to values";
    if (!item.Has("set")) item.Fail("set", set_rule);
    YamlReader set = item.Section("set");
    const std::vector<std::string> keys = set.Keys();
    if (keys.empty()) item.Fail("set", set_rule);
    for (const std::string& k : keys) {
      const std::optional<std::string> text = OverrideText(set.node()[k]);
      if (!text) set.Fail(k, kScalarRule);
      v.overrides.push_back(k + "=" + *text);
    }
    return v;
  }
  if (key.empty()) item.FailHere("a plain value needs the entry's `key` (or give {label, set: {key: value, …}})");
  const std::optional<std::string> label = ValueText(item.node()), text = OverrideText(item.node());
  if (!label || !text) item.FailHere(kScalarRule);
  v.label = *label;
  v.overrides.push_back(key + "=" + *text);
  return v;
}

// A whole number in [lo, hi]; `fallback` when the key is absent.
long long WholeNumber(YamlReader& r, const std::string& key, long long fallback, long long lo, long long hi) {
  if (!r.Has(key)) return fallback;
  const double n = r.Number(key, 0.0);
  if (n != std::floor(n) || n < static_cast<double>(lo) || n > static_cast<double>(hi)) {
    r.Fail(key, "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<long long>(n);
}

double NormalMass(double mean, double sd, double lo, double hi) {
  const auto cdf = [&](double x) { return 0.5 * std::erfc(-(x - mean) / (sd * std::sqrt(2.0))); };
  return cdf(hi) - cdf(lo);
}

// `base_dir`: the directory relative file names (a tle_catalog's file) are taken from.
Dispersion ReadDispersion(YamlReader& w, const std::string& base_dir) {
  static const std::vector<std::string> kKinds = {"choice", "date_uniform", "grid", "normal", "tle_catalog", "uniform"};
  std::vector<std::string> allowed = kKinds;
  allowed.insert(allowed.end(), {"key", "name"});
  w.RequireOnlyKeys(allowed);
  Dispersion d;
  d.location = w.Position();
  if (w.Has("key")) d.key = RequiredText(w, "key");
  std::string kind;
  for (const auto& k : kKinds) {
    if (!w.Has(k)) continue;
    if (!kind.empty()) w.Fail(k, "an entry has exactly one distribution (also has " + kind + ")");
    kind = k;
  }
  if (kind.empty()) w.FailHere("needs one distribution: uniform, normal, choice, grid, date_uniform or tle_catalog");
  if (kind != "choice" && kind != "grid" && kind != "tle_catalog" && d.key.empty()) {
    w.FailHere("needs `key`, the dotted scenario key it sets");
  }
  if (kind == "choice" || kind == "grid") {
    d.kind = kind == "grid" ? DispersionKind::kGrid : DispersionKind::kChoice;
    const std::string rule = "must be a non-empty list of values or {label, set} groups";
    std::vector<YamlReader> items = w.Elements(kind, rule);
    if (items.empty()) w.Fail(kind, rule);
    std::set<std::string> labels;
    for (YamlReader& item : items) {
      d.values.push_back(ReadChoiceValue(item, d.key));
      if (!labels.insert(d.values.back().label).second) item.FailHere("duplicate label");
    }
  } else {
    YamlReader s = w.Section(kind);
    if (kind == "uniform") {
      d.kind = DispersionKind::kUniform;
      s.RequireOnlyKeys({"min", "max", "size"});
      d.min = s.RequiredNumber("min");
      d.max = s.RequiredNumber("max");
      if (!(std::isfinite(d.min) && std::isfinite(d.max) && d.min < d.max)) s.Fail("max", "must be finite and > min");
      d.size = static_cast<int>(WholeNumber(s, "size", 1, 1, 16));
    } else if (kind == "normal") {
      d.kind = DispersionKind::kNormal;
      s.RequireOnlyKeys({"mean", "std", "min", "max", "size"});
      d.mean = s.RequiredNumber("mean");
      d.std_dev = s.RequiredNumber("std");
      if (!(std::isfinite(d.mean))) s.Fail("mean", "must be finite");
      if (!(std::isfinite(d.std_dev) && d.std_dev > 0)) s.Fail("std", "must be finite and > 0");
      d.min = s.Number("min", -INFINITY);
      d.max = s.Number("max", INFINITY);
      if (!(d.min < d.max)) s.Fail("max", "must be > min");
      // Truncation redraws; a window holding almost none of the distribution is a spec mistake.
      if (NormalMass(d.mean, d.std_dev, d.min, d.max) < 0.01) {
        s.FailHere("the truncation [min, max] keeps less than 1 % of the normal distribution");
      }
      d.size = static_cast<int>(WholeNumber(s, "size", 1, 1, 16));
    } else if (kind == "date_uniform") {
      d.kind = DispersionKind::kDateUniform;
      s.RequireOnlyKeys({"from", "to"});
      try {
        d.from = ParseUtcIso8601(RequiredText(s, "from"), "from");
        d.to = ParseUtcIso8601(RequiredText(s, "to"), "to");
      } catch (const InputError&) {
        s.FailHere("from/to must be UTC ISO-8601 dates such as 2015-01-01 or 2015-01-01T00:00:00Z");
      }
      if (!(d.from.seconds_since_j2000 < d.to.seconds_since_j2000)) s.Fail("to", "must be after from");
    } else {  // tle_catalog
      // Every entry of a TLE file (orbits/tle.hpp), as a choice (or with grid: true, a grid) of groups
      // {orbit.type: tle, orbit.tle_file: FILE, orbit.tle_name: NAME}; FILE is relative to this file.
      // Each entry is checked here once (its name, and that SGP4 accepts it: no deep-space set), and
      // only the first is tried against the whole scenario (Probes): the entries differ in nothing
      // else, and trying each would read the scenario and the catalogue once per entry.
      s.RequireOnlyKeys({"file", "grid"});
      d.kind = s.Bool("grid", false) ? DispersionKind::kGrid : DispersionKind::kChoice;
      d.from_tle_catalog = true;
      fs::path path(RequiredText(s, "file"));
      if (path.is_relative()) path = fs::path(base_dir) / path;
      // The absolute path the runs' overrides name: the catalogue is parsed once for all of them.
      const std::string absolute = fs::absolute(path).lexically_normal().string();
      std::shared_ptr<const TleCatalog> catalog;
      try {
        catalog = ReadTleCatalog(absolute);
      } catch (const InputError& e) {
        s.Fail("file", e.what());
      }
      const std::string file_override = "orbit.tle_file='" + absolute + "'";
      std::set<std::string_view> labels;
      d.values.reserve(catalog->entries.size());
      for (const TwoLineElements& t : catalog->entries) {
        const std::string entry = ClipForMessage(catalog->path) + ":" + std::to_string(t.line_number) + " " +
                                  QuoteForMessage(t.name);
        if (t.name.empty() || t.name.find_first_of(",\"'\t") != std::string::npos || !labels.insert(t.name).second) {
          s.Fail("file", "entry " + entry + ": tle_catalog needs unique, non-empty names without , \" or '");
        }
        try {
          const Sgp4 sgp4(t, entry);
        } catch (const InputError& e) {
          s.Fail("file", e.what());
        }
        d.values.push_back({t.name, {"orbit.type=tle", file_override, "orbit.tle_name='" + t.name + "'"}});
      }
      if (!w.Has("name")) d.name = "tle_name";
    }
  }
  d.name = w.Has("name") ? RequiredText(w, "name") : d.name.empty() ? d.key : d.name;
  if (d.name.empty()) w.FailHere("a choice/grid of groups needs a `name` (its runs.csv column)");
  for (char c : d.name) {
    if (c == ',' || c == '"' || c == '\n' || c == '\t') w.Fail("name", "must not contain , \" tab or newline");
  }
  return d;
}

// Override strings that exercise a dispersion's extremes (bounds, every listed value), used to
// check at load time that the key exists and the scenario accepts the values.
std::vector<std::vector<std::string>> Probes(const Dispersion& d) {
  const auto num = [&](double v) {
    std::string t = FormatDouble(v);
    if (d.size > 1) {
      std::string list = "[";
      for (int i = 0; i < d.size; ++i) list += (i ? ", " : "") + t;
      t = list + "]";
    }
    return std::vector<std::string>{d.key + "=" + t};
  };
  switch (d.kind) {
    case DispersionKind::kUniform: return {num(d.min), num(d.max)};
    case DispersionKind::kNormal: {
      std::vector<std::vector<std::string>> p{num(d.mean)};
      if (std::isfinite(d.min)) p.push_back(num(d.min));
      if (std::isfinite(d.max)) p.push_back(num(d.max));
      return p;
    }
    case DispersionKind::kDateUniform:
      return {{d.key + "=" + FormatUtcIso8601(d.from)}, {d.key + "=" + FormatUtcIso8601(d.to)}};
    case DispersionKind::kChoice:
    case DispersionKind::kGrid: {
      if (d.from_tle_catalog) return {d.values.front().overrides};  // the others were checked when read
      std::vector<std::vector<std::string>> p;
      for (const auto& v : d.values) p.push_back(v.overrides);
      return p;
    }
  }
  return {};
}

std::string OverrideKey(const std::string& flag) { return flag.substr(0, flag.find('=')); }

}  // namespace

long long CampaignSpec::GridCells() const {
  long long cells = 1;
  for (const auto& d : dispersions) {
    if (d.kind != DispersionKind::kGrid) continue;
    const auto size = static_cast<long long>(d.values.size());  // ≥ 1: the loader rejects an empty grid
    if (cells > kMaxCampaignRuns / size) {  // cells · size > the limit, tested without forming the product
      throw InputError(d.location + ": " + ClipForMessage(d.name) + ": the full-factorial grid has more than " +
                       std::to_string(kMaxCampaignRuns) + " cells (the product of the grid sizes up to this entry " +
                       "exceeds the most runs a campaign may have)");
    }
    cells *= size;
  }
  return cells;
}

std::vector<std::string> CampaignSpec::GroupColumns() const {
  std::vector<std::string> names;
  for (const auto& d : dispersions) {
    if (d.kind == DispersionKind::kChoice || d.kind == DispersionKind::kGrid) names.push_back(d.name);
  }
  return names;
}

std::string HashHex(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

CampaignSpec LoadCampaignSpec(const std::string& path, const std::vector<std::string>& cli_overrides,
                              std::optional<long long> runs) {
  const std::string text = ReadConfigText(path);
  const std::string file = ClipForMessage(path);  // messages quote at most 80 bytes of the path
  const YAML::Node root = ParseYamlDocument(text, file);
  RejectDuplicateKeys(root, file);
  return LoadCampaignSpecFromNode(root, {path, fs::path(path).parent_path().string(), text}, cli_overrides, runs);
}

CampaignSpec LoadCampaignSpecFromNode(const YAML::Node& root, const CampaignSource& source,
                                      const std::vector<std::string>& cli_overrides, std::optional<long long> runs) {
  const std::string& path = source.file;
  const std::string& text = source.text;
  const std::string file = ClipForMessage(path);
  YamlReader top(root.IsMap() ? root : YAML::Node(YAML::NodeType::Undefined), "",
                 std::make_shared<const YamlSource>(YamlSource{file, {}}));
  if (!root.IsMap()) throw InputError(file + ": a campaign spec must be a YAML map (base, runs, seed, set, dispersions)");
  top.RequireOnlyKeys({"base", "runs", "seed", "set", "dispersions"});
  CampaignSpec spec;
  spec.config_path = path;

  if (!top.Has("base")) top.Fail("base", "is required (the `magsim run` scenario the campaign disperses)");
  const fs::path base = RequiredText(top, "base");
  spec.base_path = base.is_absolute() ? base.string() : (fs::path(source.base_dir) / base).lexically_normal().string();

  if (runs) {
    if (*runs < 1 || *runs > kMaxCampaignRuns) {
      throw InputError("--runs " + std::to_string(*runs) + ": must be a whole number in [1, " +
                       std::to_string(kMaxCampaignRuns) + "]");
    }
    spec.runs = *runs;
  } else {
    if (!top.Has("runs")) top.Fail("runs", "is required (or give --runs)");
    spec.runs = WholeNumber(top, "runs", 0, 1, kMaxCampaignRuns);
  }
  if (!top.Has("seed")) top.Fail("seed", "is required (the master seed; every run's seed derives from it)");
  {
    const YAML::Node& seed = top.node()["seed"];
    const std::string t = IsNumberScalar(seed) ? seed.Scalar() : std::string();
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 18) {
      top.Fail("seed", "must be a whole number in [0, 1e18)" + YamlTypeNote(seed, IsNumberScalar));
    }
    spec.seed = std::stoull(t);
  }
  for (YamlReader& item : top.Elements("set", "must be a list of \"dotted.key=VALUE\" texts, as for --set")) {
    const std::string flag = IsTextScalar(item.node()) ? item.node().Scalar() : std::string();
    if (flag.find('=') == std::string::npos || flag.front() == '=') item.FailHere("expected \"dotted.key=VALUE\"");
    spec.fixed_overrides.push_back(flag);
  }
  spec.fixed_overrides.insert(spec.fixed_overrides.end(), cli_overrides.begin(), cli_overrides.end());

  {
    std::set<std::string> names;
    for (YamlReader& entry : top.Elements("dispersions", "must be a list of {key, <distribution>} entries")) {
      spec.dispersions.push_back(ReadDispersion(entry, source.base_dir));
      if (!names.insert(spec.dispersions.back().name).second) {
        entry.FailHere("duplicate name " + QuoteForMessage(spec.dispersions.back().name));
      }
    }
  }

  spec.GridCells();  // throws when the grid's cell count is out of range, before any run is planned

  std::vector<std::vector<std::vector<std::string>>> probes;  // per dispersion, its probe overrides
  for (const auto& d : spec.dispersions) probes.push_back(Probes(d));

  // Fixed overrides and dispersions must not fight over a key: which one won would be an accident
  // of ordering.
  std::set<std::string> dispersed;
  for (const auto& dispersion_probes : probes) {
    for (const auto& probe : dispersion_probes) {
      for (const auto& o : probe) dispersed.insert(OverrideKey(o));
    }
  }
  for (const auto& o : spec.fixed_overrides) {
    if (dispersed.contains(OverrideKey(o))) {
      throw InputError("--set " + ClipForMessage(o) + ": " + ClipForMessage(OverrideKey(o)) + " is dispersed by " + file + "; remove one of them");
    }
  }

  // Validate: the base with the fixed overrides and the first probe of every dispersion (a dispersion
  // may supply a key the base needs, e.g. inclination_deg once sun_synchronous is false), then each
  // probe of each dispersion on top of the others' first probes.
  const auto sets_with = [&](std::size_t replaced, const std::vector<std::string>& probe) {
    std::vector<std::string> sets = spec.fixed_overrides;
    for (std::size_t j = 0; j < probes.size(); ++j) {
      const auto& p = j == replaced ? probe : probes[j].front();
      sets.insert(sets.end(), p.begin(), p.end());
    }
    return sets;
  };
  const auto rejected = [&](std::size_t i, const InputError& e) {
    return InputError(spec.dispersions[i].location + ": dispersions[" + std::to_string(i) + "] (" +
                      ClipForMessage(spec.dispersions[i].name) + "): the scenario rejects a value of this dispersion: " +
                      e.what());
  };
  ScenarioConfig base_config;
  try {
    base_config = LoadScenarioConfig(spec.base_path, sets_with(probes.size(), {}));
  } catch (const InputError& e) {
    // The scenario names an overridden key by its flag: blame the dispersion that set it.
    const std::string what = e.what();
    for (std::size_t i = 0; i < probes.size(); ++i) {
      for (const auto& o : probes[i].front()) {
        if (what.rfind("--set " + ClipForMessage(o) + ":", 0) == 0) throw rejected(i, e);
      }
    }
    throw InputError(top.Position("base") + ": base scenario " + ClipForMessage(spec.base_path) +
                     " (with the first value of every dispersion): " + what);
  }
  for (const auto& loop : base_config.loops) spec.loop_names.push_back(loop.name);
  spec.has_modes = !base_config.flight.modes.empty();
  for (const auto& m : base_config.flight.modes) spec.mode_names.push_back(m.name);
  spec.penalty_reference = base_config.penalty_reference;
  for (const auto& loop : base_config.loops) {
    if (loop.ideal()) {
      if (spec.ideal_loop.empty()) spec.ideal_loop = loop.name;
      continue;
    }
    spec.allocation_loops.push_back(loop.name);
    if (loop.name != spec.penalty_reference) spec.compared_loops.push_back(loop.name);
  }
  for (std::size_t i = 0; i < spec.dispersions.size(); ++i) {
    for (const auto& probe : probes[i]) {
      const std::vector<std::string> sets = sets_with(i, probe);
      try {
        LoadScenarioConfig(spec.base_path, sets);
      } catch (const InputError& e) {
        throw rejected(i, e);
      }
    }
  }

  std::string identity = "magsim-mc-v1\n" + text + "\n--base--\n" + ReadConfigText(spec.base_path) + "\n--runs--\n" +
                         std::to_string(spec.runs) + "\n--set--\n";
  for (const auto& o : cli_overrides) identity += o + "\n";
  // The TLE files the runs read belong to the campaign too: an edited file must not be resumed
  // or merged into rows flown from its old contents.
  std::set<std::string> tle_files;
  if (!base_config.orbit.tle_file.empty()) tle_files.insert(base_config.orbit.tle_file);
  const std::string tle_key = "orbit.tle_file=";
  for (const Dispersion& d : spec.dispersions) {
    for (const ChoiceValue& v : d.values) {
      for (const std::string& o : v.overrides) {
        if (o.rfind(tle_key, 0) != 0) continue;
        std::string file = o.substr(tle_key.size());
        if (file.size() >= 2 && (file.front() == '\'' || file.front() == '"')) file = file.substr(1, file.size() - 2);
        if (fs::path(file).is_absolute()) tle_files.insert(file);
      }
    }
  }
  for (const std::string& tle_file : tle_files) {
    identity += "--tle " + tle_file + "--\n" + ReadInputFile(tle_file, kMaxInputFileBytes, "TLE file") + "\n";
  }
  spec.fingerprint = HashHex(identity);
  return spec;
}

}  // namespace magsim::mc
