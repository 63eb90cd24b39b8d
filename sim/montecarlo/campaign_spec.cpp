#include "campaign_spec.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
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

// Error context for one node of the mc file: "file:line:col: path = value: rule". The scenario's
// YamlReader cannot read the mixed scalar/map lists of `choice`, hence this small local twin.
struct Where {
  const std::string& file;
  std::string path;
  YAML::Node node;     // undefined for an absent key
  YAML::Mark mark;     // the node's position, or its parent's when it is absent

  std::string Location() const {  // the path clipped: messages quote at most 80 bytes of it
    if (mark.is_null() || mark.line < 0) return ClipForMessage(file);
    return ClipForMessage(file) + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }
  [[noreturn]] void Fail(const std::string& rule) const {
    std::string value = node.IsScalar() ? ClipForMessage(node.Scalar()) : node.IsDefined() && !node.IsNull() ? "(…)" : "(empty)";
    throw InputError(Location() + ": " + ClipForMessage(path) + " = " + value + ": " + rule);
  }
  // Const lookups: yaml-cpp's non-const operator[] would insert the key, or give a node that throws.
  Where Child(const std::string& key) const {
    const YAML::Node& self = node;
    YAML::Node child = self.IsMap() ? self[key] : YAML::Node(YAML::NodeType::Undefined);
    if (!child.IsDefined()) return {file, Join(key), YAML::Node(YAML::NodeType::Undefined), mark};
    return {file, Join(key), child, child.Mark()};
  }
  Where Item(std::size_t i) const {
    const YAML::Node& self = node;
    const YAML::Node item = self[i];
    return {file, path + "[" + std::to_string(i) + "]", item, item.Mark()};
  }
  bool Has(const std::string& key) const {
    const Where c = Child(key);
    return c.node.IsDefined() && !c.node.IsNull();
  }
  std::string Join(const std::string& key) const { return path.empty() ? key : path + "." + key; }

  double Number() const {
    double v = 0.0;
    if (!IsNumberScalar(node) || !YAML::convert<double>::decode(node, v) || std::isnan(v)) {
      Fail("must be a number" + YamlTypeNote(node, IsNumberScalar));
    }
    return v;
  }
  std::string Text() const {
    if (!IsTextScalar(node) || node.Scalar().empty()) Fail("must be a non-empty text" + YamlTypeNote(node, IsTextScalar));
    return node.Scalar();
  }
  void RequireMap(const std::set<std::string>& allowed) const {
    if (!node.IsMap()) Fail("must be a map");
    for (const auto& kv : node) {
      const std::string k = kv.first.Scalar();
      if (!allowed.contains(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        Where at_key = Child(k);
        at_key.mark = kv.first.Mark();  // point at the misspelt key, not its value
        at_key.Fail("unknown key (allowed: " + list + ")");  // Fail clips the key
      }
    }
  }
};

// A YAML value as runs.csv shows it: scalars as written, sequences in flow style ([1, 2, 3]).
std::string ValueText(const Where& w) {
  if (w.node.IsScalar()) return w.node.Scalar();
  if (w.node.IsSequence()) {
    YAML::Emitter e;
    e << YAML::Flow << w.node;
    return e.c_str();
  }
  w.Fail("must be a scalar or a list of scalars");
}

// A YAML value as `--set` text, which the scenario parses again: a quoted or tagged scalar keeps its
// quotes or tag, so that the scenario's type rule sees what the file said ("100" stays text).
std::string OverrideText(const Where& w) {
  if (!w.node.IsScalar() || w.node.Tag() == "?") return ValueText(w);
  if (w.node.Tag() == "!") {  // quoted: single quotes, an embedded ' doubled
    std::string quoted = "'";
    for (char c : w.node.Scalar()) quoted += c == '\'' ? std::string("''") : std::string(1, c);
    return quoted + "'";
  }
  return YamlTagText(w.node) + " " + w.node.Scalar();
}

ChoiceValue ReadChoiceValue(const Where& w, const std::string& key) {
  ChoiceValue v;
  if (w.node.IsMap()) {
    w.RequireMap({"label", "set"});
    if (!w.Has("label")) w.Fail("a group of overrides needs a label (it is what runs.csv records)");
    v.label = w.Child("label").Text();
    const Where set = w.Child("set");
    if (!set.node.IsMap() || set.node.size() == 0) set.Fail("must be a non-empty map of dotted keys to values");
    for (const auto& kv : set.node) {
      v.overrides.push_back(kv.first.Scalar() + "=" + OverrideText(set.Child(kv.first.Scalar())));
    }
    return v;
  }
  if (key.empty()) w.Fail("a plain value needs the entry's `key` (or give {label, set: {key: value, …}})");
  v.label = ValueText(w);
  v.overrides.push_back(key + "=" + OverrideText(w));
  return v;
}

int ReadSize(const Where& w) {
  if (!w.Has("size")) return 1;
  const double n = w.Child("size").Number();
  if (n != std::floor(n) || n < 1 || n > 16) w.Child("size").Fail("must be a whole number in [1, 16]");
  return static_cast<int>(n);
}

double NormalMass(double mean, double sd, double lo, double hi) {
  const auto cdf = [&](double x) { return 0.5 * std::erfc(-(x - mean) / (sd * std::sqrt(2.0))); };
  return cdf(hi) - cdf(lo);
}

Dispersion ReadDispersion(const Where& w) {
  static const std::set<std::string> kKinds = {"uniform", "normal", "choice", "grid", "date_uniform", "tle_catalog"};
  w.RequireMap({"key", "name", "uniform", "normal", "choice", "grid", "date_uniform", "tle_catalog"});
  Dispersion d;
  d.location = w.Location();
  if (w.Has("key")) d.key = w.Child("key").Text();
  std::string kind;
  for (const auto& k : kKinds) {
    if (!w.Has(k)) continue;
    if (!kind.empty()) w.Child(k).Fail("an entry has exactly one distribution (also has " + kind + ")");
    kind = k;
  }
  if (kind.empty()) w.Fail("needs one distribution: uniform, normal, choice, grid, date_uniform or tle_catalog");
  const Where s = w.Child(kind);
  if (kind != "choice" && kind != "grid" && kind != "tle_catalog" && d.key.empty()) {
    w.Fail("needs `key`, the dotted scenario key it sets");
  }
  if (kind == "uniform") {
    d.kind = DispersionKind::kUniform;
    s.RequireMap({"min", "max", "size"});
    d.min = s.Child("min").Number();
    d.max = s.Child("max").Number();
    if (!(std::isfinite(d.min) && std::isfinite(d.max) && d.min < d.max)) s.Child("max").Fail("must be finite and > min");
    d.size = ReadSize(s);
  } else if (kind == "normal") {
    d.kind = DispersionKind::kNormal;
    s.RequireMap({"mean", "std", "min", "max", "size"});
    d.mean = s.Child("mean").Number();
    d.std_dev = s.Child("std").Number();
    if (!(std::isfinite(d.mean))) s.Child("mean").Fail("must be finite");
    if (!(std::isfinite(d.std_dev) && d.std_dev > 0)) s.Child("std").Fail("must be finite and > 0");
    d.min = s.Has("min") ? s.Child("min").Number() : -INFINITY;
    d.max = s.Has("max") ? s.Child("max").Number() : INFINITY;
    if (!(d.min < d.max)) s.Child("max").Fail("must be > min");
    // Truncation redraws; a window holding almost none of the distribution is a spec mistake.
    if (NormalMass(d.mean, d.std_dev, d.min, d.max) < 0.01) {
      s.Fail("the truncation [min, max] keeps less than 1 % of the normal distribution");
    }
    d.size = ReadSize(s);
  } else if (kind == "date_uniform") {
    d.kind = DispersionKind::kDateUniform;
    s.RequireMap({"from", "to"});
    try {
      d.from = ParseUtcIso8601(s.Child("from").Text(), "from");
      d.to = ParseUtcIso8601(s.Child("to").Text(), "to");
    } catch (const InputError&) {
      s.Fail("from/to must be UTC ISO-8601 dates such as 2015-01-01 or 2015-01-01T00:00:00Z");
    }
    if (!(d.from.seconds_since_j2000 < d.to.seconds_since_j2000)) s.Child("to").Fail("must be after from");
  } else if (kind == "tle_catalog") {
    // Every entry of a TLE file (orbits/tle.hpp), as a choice (or with grid: true, a grid) of groups
    // {orbit.type: tle, orbit.tle_file: FILE, orbit.tle_name: NAME}; FILE is relative to this file.
    // Each entry is checked here once (its name, and that SGP4 accepts it: no deep-space set), and
    // only the first is tried against the whole scenario (Probes): the entries differ in nothing
    // else, and trying each would read the scenario and the catalogue once per entry.
    s.RequireMap({"file", "grid"});
    d.kind = s.Has("grid") && s.Child("grid").Text() == "true" ? DispersionKind::kGrid : DispersionKind::kChoice;
    d.from_tle_catalog = true;
    fs::path path(s.Child("file").Text());
    if (path.is_relative()) path = fs::path(w.file).parent_path() / path;
    // The absolute path the runs' overrides name: the catalogue is parsed once for all of them.
    const std::string absolute = fs::absolute(path).lexically_normal().string();
    std::shared_ptr<const TleCatalog> catalog;
    try {
      catalog = ReadTleCatalog(absolute);
    } catch (const InputError& e) {
      s.Child("file").Fail(e.what());
    }
    const std::string file_override = "orbit.tle_file='" + absolute + "'";
    std::set<std::string_view> labels;
    d.values.reserve(catalog->entries.size());
    for (const TwoLineElements& t : catalog->entries) {
      const std::string entry = ClipForMessage(catalog->path) + ":" + std::to_string(t.line_number) + " " +
                                QuoteForMessage(t.name);
      if (t.name.empty() || t.name.find_first_of(",\"'\t") != std::string::npos || !labels.insert(t.name).second) {
        s.Child("file").Fail("entry " + entry + ": tle_catalog needs unique, non-empty names without , \" or '");
      }
      try {
        const Sgp4 sgp4(t, entry);
      } catch (const InputError& e) {
        s.Child("file").Fail(e.what());
      }
      d.values.push_back({t.name, {"orbit.type=tle", file_override, "orbit.tle_name='" + t.name + "'"}});
    }
    if (!w.Has("name")) d.name = "tle_name";
  } else {
    d.kind = kind == "grid" ? DispersionKind::kGrid : DispersionKind::kChoice;
    if (!s.node.IsSequence() || s.node.size() == 0) s.Fail("must be a non-empty list of values or {label, set} groups");
    std::set<std::string> labels;
    for (std::size_t i = 0; i < s.node.size(); ++i) {
      d.values.push_back(ReadChoiceValue(s.Item(i), d.key));
      if (!labels.insert(d.values.back().label).second) s.Item(i).Fail("duplicate label");
    }
  }
  d.name = w.Has("name") ? w.Child("name").Text() : d.name.empty() ? d.key : d.name;
  if (d.name.empty()) w.Fail("a choice/grid of groups needs a `name` (its runs.csv column)");
  for (char c : d.name) {
    if (c == ',' || c == '"' || c == '\n' || c == '\t') w.Child("name").Fail("must not contain , \" tab or newline");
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
  const Where top{path, "", root, root.Mark()};
  top.RequireMap({"base", "runs", "seed", "set", "dispersions"});
  CampaignSpec spec;
  spec.config_path = path;

  if (!top.Has("base")) top.Child("base").Fail("is required (the `magsim run` scenario the campaign disperses)");
  const fs::path base = top.Child("base").Text();
  spec.base_path = base.is_absolute() ? base.string() : (fs::path(source.base_dir) / base).lexically_normal().string();

  const std::string runs_range = "[1, " + std::to_string(kMaxCampaignRuns) + "]";
  if (runs) {
    if (*runs < 1 || *runs > kMaxCampaignRuns) {
      throw InputError("--runs " + std::to_string(*runs) + ": must be a whole number in " + runs_range);
    }
    spec.runs = *runs;
  } else {
    if (!top.Has("runs")) top.Child("runs").Fail("is required (or give --runs)");
    const double n = top.Child("runs").Number();
    if (n != std::floor(n) || n < 1 || n > static_cast<double>(kMaxCampaignRuns)) {
      top.Child("runs").Fail("must be a whole number in " + runs_range);
    }
    spec.runs = static_cast<long long>(n);
  }
  if (!top.Has("seed")) top.Child("seed").Fail("is required (the master seed; every run's seed derives from it)");
  {
    const Where s = top.Child("seed");
    const std::string t = s.Text();
    if (!IsNumberScalar(s.node) || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 18) {
      s.Fail("must be a whole number in [0, 1e18)");
    }
    spec.seed = std::stoull(t);
  }
  if (top.Has("set")) {
    const Where s = top.Child("set");
    if (!s.node.IsSequence()) s.Fail("must be a list of \"dotted.key=VALUE\" texts, as for --set");
    for (std::size_t i = 0; i < s.node.size(); ++i) {
      const std::string flag = s.Item(i).Text();
      if (flag.find('=') == std::string::npos || flag.front() == '=') s.Item(i).Fail("expected \"dotted.key=VALUE\"");
      spec.fixed_overrides.push_back(flag);
    }
  }
  spec.fixed_overrides.insert(spec.fixed_overrides.end(), cli_overrides.begin(), cli_overrides.end());

  if (top.Has("dispersions")) {
    const Where list = top.Child("dispersions");
    if (!list.node.IsSequence()) list.Fail("must be a list of {key, <distribution>} entries");
    std::set<std::string> names;
    for (std::size_t i = 0; i < list.node.size(); ++i) {
      spec.dispersions.push_back(ReadDispersion(list.Item(i)));
      if (!names.insert(spec.dispersions.back().name).second) list.Item(i).Fail("duplicate name " + QuoteForMessage(spec.dispersions.back().name));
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
    throw InputError(top.Child("base").Location() + ": base scenario " + ClipForMessage(spec.base_path) +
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
