#pragma once
// A sweep plan: a base configuration plus a [sweep] table (model, axes, replicas), and its
// expansion into runs. A run is one point of the axes' Cartesian product and one replica; it has
// its own resolved configuration, and its id is a hash of that configuration (docs/SWEEP.md).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/ConfigKeys.hpp"

namespace granclock::sweep {

struct Axis {
  std::string key;                  // configuration key, "section.key"
  std::vector<ConfigValue> values;  // canonical values (as the key stores them), no duplicates
};

struct SweepPlan {
  std::string origin;                // where the plan came from (file name), for messages
  std::string text;                  // the plan's TOML text, copied into the sweep directory
  std::string model;                 // sub-command that runs one point: flux, md, ...
  std::string description;           // optional free text (figure titles)
  int replicas = 1;                  // runs per point, each with its own derived seed
  int chunk = 1;                     // runs per Slurm array task
  std::vector<std::string> command;  // argv template of one run (placeholders: see kDefaultCommand)
  std::vector<Axis> axes;            // in the order they appear in the plan; first = slowest
  std::string plot_x, plot_y;        // axes of the phase diagram ("" = automatic)
  Config base;                       // the plan's configuration with the axes not yet applied
};

// {exe}: this granclock executable; {model}: sweep.model; {config}: the run's config.toml;
// {out}: the run's output directory; {dir}: the run's directory (holds config.toml, log.txt).
inline const std::vector<std::string> kDefaultCommand{"{exe}", "{model}", "{config}", "--out", "{out}", "--no-plot"};

struct SweepRun {
  int index = 0;                         // position in the expansion: point * replicas + replica
  int point = 0;                         // index in the axes' Cartesian product (first axis slowest)
  int replica = 0;                       // 0 .. replicas-1
  std::vector<ConfigValue> axis_values;  // one per plan axis
  std::uint64_t seed = 0;                // run.seed of this run
  std::string id;                        // 16 hex digits: hash of model and resolved configuration
  std::string config_text;               // resolved_toml(config): written as the run's config.toml
  Config config;
};

// Throw ConfigError naming the offending key (CLI exit status 2).
[[nodiscard]] SweepPlan parse_plan(const std::string& text, const std::string& origin);
[[nodiscard]] SweepPlan load_plan(const std::filesystem::path& file);

// The point's hash H = FNV-1a 64 of "granclock sweep point\nmodel = M\n" + resolved_toml(point
// config, run.seed as the plan gives it); replica r gets run.seed = splitmix64(H + r) mod 2^53.
[[nodiscard]] std::uint64_t point_hash(const std::string& model, const Config& point_config);
[[nodiscard]] std::uint64_t replica_seed(std::uint64_t point_hash, int replica);
// FNV-1a 64 of "granclock sweep run\nmodel = M\n" + resolved_toml(run config), as 16 hex digits.
[[nodiscard]] std::string run_id(const std::string& model, const std::string& resolved_config_text);

// All runs, in index order. Throws ConfigError when a combination of values is invalid.
[[nodiscard]] std::vector<SweepRun> expand_plan(const SweepPlan& plan);
// The runs of the given points (one value per axis each), numbered from first_point (refinement).
[[nodiscard]] std::vector<SweepRun> expand_points(const SweepPlan& plan,
                                                  const std::vector<std::vector<ConfigValue>>& points, int first_point);
[[nodiscard]] std::size_t point_count(const SweepPlan& plan);

// Text of an axis value for tables and messages: numbers as shortest round-trip text, strings bare.
[[nodiscard]] std::string value_text(const ConfigValue& v);
// "drive.v_prime=0.8 gas.phi_h=0.2 replica=1": a run's axis values for progress and failure lines.
[[nodiscard]] std::string axes_text(const SweepPlan& plan, const SweepRun& run);
// A CSV cell: quoted (with doubled quotes) only when it holds a comma, quote or newline.
[[nodiscard]] std::string csv_field(const std::string& s);

}  // namespace granclock::sweep
