#pragma once
/// The `magsim mc` configuration (docs/montecarlo.md has the annotated schema): a base scenario (any
/// `magsim run` config), fixed `--set` overrides, and dispersions over dotted scenario keys. Every
/// dispersed value becomes a `--set`-style override string handed to LoadScenarioConfig, so any key
/// works and the scenario's own validation and messages are reused.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/time.hpp"

namespace YAML {
class Node;
}

namespace magsim::mc {

/// Most runs a campaign may have (`runs`, `--runs`, the grid's cell count, `--shard` N). The journal
/// and the result files hold every row in memory, about 0.5 kB each, so 10⁷ runs need about 5 GB;
/// checking this before anything is allocated also keeps every count product far from overflow.
inline constexpr long long kMaxCampaignRuns = 10'000'000;

enum class DispersionKind { kUniform, kNormal, kChoice, kGrid, kDateUniform };

/// One value of a `choice` or `grid`: a single override of the dispersion's key, or a group of
/// overrides under a label (e.g. sun-synchronous = {orbit.sun_synchronous: true}).
struct ChoiceValue {
  std::string label;                   ///< what the CSV column records
  std::vector<std::string> overrides;  ///< "dotted.key=VALUE"
};

struct Dispersion {
  std::string name;        ///< runs.csv column (default: key)
  std::string key;         ///< dotted scenario key; empty for choice/grid of groups
  DispersionKind kind{DispersionKind::kUniform};
  double min{0.0}, max{0.0};             ///< uniform bounds; normal truncation bounds (±inf = none)
  double mean{0.0}, std_dev{0.0};        ///< normal
  int size{1};                           ///< uniform/normal: > 1 draws a vector [v1, …, v_size]
  UtcTime from, to;                      ///< date_uniform: [from, to)
  std::vector<ChoiceValue> values;       ///< choice / grid
  std::string location;                  ///< "file:line:col" of the entry, for messages
  /// tle_catalog: the values differ only in the entry flown, each checked once when the file is read
  /// (name, SGP4 set-up), so only the first is tried against the whole scenario.
  bool from_tle_catalog{false};
};

struct CampaignSpec {
  std::string config_path;               ///< the mc YAML as given
  std::string base_path;                 ///< the base scenario, resolved relative to config_path
  long long runs{0};
  std::uint64_t seed{0};
  std::vector<std::string> fixed_overrides;  ///< `set:` of the file, then the CLI --set flags
  std::vector<Dispersion> dispersions;
  std::vector<std::string> loop_names;   ///< loops of the base scenario, in order (CSV columns)
  bool has_modes{false};                 ///< the base scenario has `modes:` (adds <loop>_detumble_time_s columns)
  std::vector<std::string> mode_names;   ///< its modes, in order (per-mode effort columns)
  std::string penalty_reference;         ///< its penalty.reference
  std::vector<std::string> compared_loops;  ///< its allocation loops other than the reference, in order
  std::vector<std::string> allocation_loops;  ///< all its allocation loops, in order
  std::string ideal_loop;                ///< its first ideal loop; empty when none
  std::string fingerprint;               ///< hex hash of everything that determines the rows

  /// Cells of the full-factorial grid (product of the grid sizes; 1 without grids). The product is
  /// checked factor by factor: above kMaxCampaignRuns it throws InputError naming the grid entry.
  long long GridCells() const;
  /// Names of the choice/grid dispersions: summary.json breaks results down by their labels.
  std::vector<std::string> GroupColumns() const;
};

/// Loads and validates `path`. `cli_overrides` are `--set` flags applied to every run; `runs` replaces
/// the file's `runs`. Every dispersion is tried against the base scenario at its bounds / each value,
/// so an unknown key or an invalid value fails here, naming the entry's file:line:col and key path.
/// Throws InputError.
CampaignSpec LoadCampaignSpec(const std::string& path, const std::vector<std::string>& cli_overrides = {},
                              std::optional<long long> runs = std::nullopt);

/// Where a campaign document came from, for messages, paths and the fingerprint.
struct CampaignSource {
  std::string file;      ///< names the document in messages and summary.json's `config` (the path, or "<dict>")
  std::string base_dir;  ///< `base` is taken relative to this directory ("": the working directory)
  std::string text;      ///< the document as text: part of the fingerprint
};
/// LoadCampaignSpec's path for a document already in memory (the Python module builds it from a
/// dict): `root` is the campaign's map. Nodes without a position (not parsed from text) are named by
/// `source.file` and their dotted key only.
CampaignSpec LoadCampaignSpecFromNode(const YAML::Node& root, const CampaignSource& source,
                                      const std::vector<std::string>& cli_overrides = {},
                                      std::optional<long long> runs = std::nullopt);

/// Cap of a journal or a runs.csv [bytes]: 16 GiB, about 1.7 kB for each of kMaxCampaignRuns rows
/// (a row is about 0.5 kB). Read with ReadInputFile (core/input_file.hpp): regular files only.
inline constexpr std::size_t kMaxCampaignFileBytes = std::size_t{16} << 30;

/// 64-bit FNV-1a, as 16 hex digits (fingerprints and journal line checks; not cryptographic).
std::string HashHex(const std::string& text);

}  // namespace magsim::mc
