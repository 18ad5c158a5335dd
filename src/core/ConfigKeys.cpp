#include "core/ConfigKeys.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/KeyBuilders.hpp"

namespace granclock {

int GasConfig::n_heavy() const {
  return static_cast<int>(std::lround(phi_h * N0));
}

std::string to_string(FluxLawKind k) {
  return k == FluxLawKind::Paper ? "paper" : k == FluxLawKind::Eggers ? "eggers" : "measured";
}
std::string to_string(IntegratorKind k) {
  return k == IntegratorKind::RK4 ? "rk4" : "adaptive";
}

namespace {

using namespace keys;

std::vector<KeySpec> shared_keys() {
  using C = Config;
  std::vector<KeySpec> k;
  // [cell]
  k.push_back(integer("cell.K", &C::cell, &CellConfig::K, "",
                      "number of compartments (1: one compartment; on a ring its window opens onto itself, how the "
                      "flux out of a fixed content is measured)",
                      closed(1, 1000)));
  k.push_back(boolean("cell.cyclic", &C::cell, &CellConfig::cyclic,
                      "compartments form a ring (x periodic) instead of a line with end walls"));
  k.push_back(real("cell.Lx", &C::cell, &CellConfig::Lx, "r", "compartment length along x", positive()));
  k.push_back(real("cell.Ly", &C::cell, &CellConfig::Ly, "r", "compartment width along y (wall width b)", positive()));
  k.push_back(
      real("cell.window_h", &C::cell, &CellConfig::window_h, "r", "height of the window's lower rim", non_negative()));
  k.push_back(real("cell.window_H", &C::cell, &CellConfig::window_H, "r", "height of the window slot", positive()));
  k.push_back(real("cell.window_width", &C::cell, &CellConfig::window_width, "r",
                   "horizontal extent of the window, centred; 0 = the full wall width Ly", non_negative()));
  // [gas]
  k.push_back(integer("gas.N0", &C::gas, &GasConfig::N0, "", "total number of spheres", closed(1, 1e8)));
  k.push_back(real("gas.phi_h", &C::gas, &GasConfig::phi_h, "", "heavy fraction N_h0/N0", closed(0, 1)));
  k.push_back(real("gas.mass_ratio", &C::gas, &GasConfig::mass_ratio, "m_l", "heavy mass m_h/m_l", positive()));
  k.push_back(real("gas.e", &C::gas, &GasConfig::e, "", "sphere-sphere restitution", closed(0, 1)));
  k.push_back(
      real("gas.e_wall", &C::gas, &GasConfig::e_wall, "", "restitution of walls, rims and floor", closed(0, 1)));
  // [drive]
  k.push_back(real("drive.v_prime", &C::drive, &DriveConfig::v_prime, "sqrt(4 g r)",
                   "normalised saw-tooth plate speed; V = 2 v'", positive()));
  // [run]
  k.push_back(real("run.t_end", &C::run, &RunConfig::t_end, "sqrt(r/g)", "simulated time", positive()));
  k.push_back(
      real("run.dt_sample", &C::run, &RunConfig::dt_sample, "sqrt(r/g)", "interval between samples", positive()));
  k.push_back(integer("run.seed", &C::run, &RunConfig::seed, "", "master seed of all random streams",
                      closed(0, 9.007199254740992e15)));
  k.push_back(real("run.t_skip", &C::run, &RunConfig::t_skip, "sqrt(r/g)", "transient excluded from the analysis",
                   non_negative()));
  // [flux]
  k.push_back(choice("flux.law", &C::flux, &FluxConfig::law,
                     "flux law: bidisperse energy-balance law of the paper, Eggers' F(n) = A n^2 exp(-B n^2), or "
                     "the flux surfaces measured in the MD (MODEL.md 5.11)",
                     {"paper", "eggers", "measured"},
                     {FluxLawKind::Paper, FluxLawKind::Eggers, FluxLawKind::Measured}));
  k.push_back(path("flux.surface_file", &C::flux, &FluxConfig::surface_file,
                   "flux.law = measured: the table of 'granclock flux-surface' to use; empty: the table granclock "
                   "ships (data/flux_surface.csv)"));
  k.push_back(real("flux.A", &C::flux, &FluxConfig::A, "1/sqrt(r/g)", "Eggers law amplitude", positive()));
  k.push_back(real("flux.B", &C::flux, &FluxConfig::B, "", "Eggers law exponent coefficient", positive()));
  k.push_back(choice("flux.integrator", &C::flux, &FluxConfig::integrator,
                     "deterministic integrator: fixed-step RK4 or adaptive Dormand-Prince 5(4)", {"rk4", "adaptive"},
                     {IntegratorKind::RK4, IntegratorKind::Adaptive}));
  k.push_back(real("flux.dt", &C::flux, &FluxConfig::dt, "sqrt(r/g)", "integration step (initial step if adaptive)",
                   positive()));
  k.push_back(real("flux.rtol", &C::flux, &FluxConfig::rtol, "", "adaptive integrator relative tolerance",
                   closed(1e-15, 1e-2)));
  k.push_back(real("flux.atol", &C::flux, &FluxConfig::atol, "particles", "adaptive integrator absolute tolerance",
                   closed(1e-15, 1)));
  k.push_back(real("flux.noise_K", &C::flux, &FluxConfig::noise_K, "sqrt(particles)",
                   "noise amplitude K_i on every directed window flux; 0 = deterministic", non_negative(100)));
  k.push_back(real("flux.initial_asymmetry", &C::flux, &FluxConfig::initial_asymmetry, "particles",
                   "light particles moved from compartment 1 to 2 at t = 0 (negative: to compartment K)", {}));
  // [analysis]
  k.push_back(real("analysis.f_c", &C::analysis, &AnalysisConfig::f_c, "",
                   "a cluster forms when a compartment's fraction (of all particles, or of one species) exceeds f_c",
                   {0.0, 1.0, true, true}));
  k.push_back(real("analysis.f_dissolve", &C::analysis, &AnalysisConfig::f_dissolve, "",
                   "a cluster dissolves when its compartment's fraction falls below f_dissolve (below analysis.f_c)",
                   {0.0, 1.0, true, true}));
  k.push_back(real("analysis.hom_tol", &C::analysis, &AnalysisConfig::hom_tol, "",
                   "HOM when the time-mean of max f_sigma is within hom_tol of 1/K", positive(1)));
  return k;
}

std::string number_text(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return fmt::format("{}", x);
}

// An integer key's bound as an int64, saturated (an infinite bound has none).
std::int64_t int_bound(double bound) {
  constexpr double kTwoTo63 = 9223372036854775808.0;
  if (bound <= -kTwoTo63) return std::numeric_limits<std::int64_t>::min();
  if (bound >= kTwoTo63) return std::numeric_limits<std::int64_t>::max();
  return static_cast<std::int64_t>(bound);
}

}  // namespace

std::string KeySpec::type_name() const {
  switch (type) {
    case ValueType::Bool:
      return "boolean";
    case ValueType::Int:
      return "integer";
    case ValueType::Real:
      return "real";
    case ValueType::String:
      return "string";
  }
  return "?";
}

std::string KeySpec::range_text() const {
  if (type == ValueType::Bool) return "true or false";
  if (type == ValueType::String && choices.empty()) return "any text";
  if (type == ValueType::String) {
    std::string s = "one of";
    for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", \"" : " \"") + choices[i] + "\"";
    return s;
  }
  return fmt::format("{}{}, {}{}", min_open || std::isinf(min) ? "(" : "[", number_text(min), number_text(max),
                     max_open || std::isinf(max) ? ")" : "]");
}

const std::vector<KeySpec>& config_keys() {
  static const std::vector<KeySpec> all = [] {
    auto k = shared_keys();
    auto md = md_config_keys();
    k.insert(k.end(), md.begin(), md.end());
    return k;
  }();
  return all;
}

const KeySpec* find_key(std::string_view name) {
  for (const auto& k : config_keys())
    if (k.name == name) return &k;
  return nullptr;
}

std::string format_value(const ConfigValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          return x ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::string>) {
          // A TOML basic string: a backslash or a quote (a file path may hold one) is escaped.
          std::string s = "\"";
          for (const char c : x) {
            if (c == '\\' || c == '"') s += '\\';
            s += c;
          }
          return s + "\"";
        } else if constexpr (std::is_same_v<T, double>) {
          // Shortest text that round-trips, always with a '.' or exponent so TOML reads a float.
          std::string s = fmt::format("{}", x);
          if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
          return s;
        } else
          return fmt::format("{}", x);
      },
      v);
}

void assign(Config& cfg, const KeySpec& spec, const ConfigValue& value) {
  ConfigValue v = value;
  auto fail = [&](const std::string& why) {
    throw ConfigError(fmt::format("config key '{}': {} (got {}; allowed: {} {})", spec.name, why, format_value(value),
                                  spec.type_name(), spec.range_text()));
  };
  switch (spec.type) {
    case ValueType::Bool:
      if (!std::holds_alternative<bool>(v)) fail("expected a boolean");
      break;
    case ValueType::String:
      if (!std::holds_alternative<std::string>(v)) fail("expected a string");
      if (!spec.choices.empty() &&
          std::find(spec.choices.begin(), spec.choices.end(), std::get<std::string>(v)) == spec.choices.end())
        fail("value not allowed");
      break;
    case ValueType::Int: {
      if (std::holds_alternative<double>(v)) {
        double d = std::get<double>(v);
        if (!std::isfinite(d) || d != std::floor(d)) fail("expected an integer");
        if (d < spec.min || d > spec.max) fail("out of range");  // before the cast: 1e19 has no int64
        v = static_cast<std::int64_t>(d);
      }
      if (!std::holds_alternative<std::int64_t>(v)) fail("expected an integer");
      // Compared as integers: as a double, 2^53 + 1 rounds to 2^53 and would pass a max of 2^53.
      const std::int64_t i = std::get<std::int64_t>(v);
      if (i < int_bound(std::ceil(spec.min)) || i > int_bound(std::floor(spec.max))) fail("out of range");
      break;
    }
    case ValueType::Real: {
      if (std::holds_alternative<std::int64_t>(v)) v = static_cast<double>(std::get<std::int64_t>(v));
      if (!std::holds_alternative<double>(v)) fail("expected a number");
      double x = std::get<double>(v);
      if (std::isnan(x)) fail("not a number");
      // An infinite bound is open (range_text writes "(0, inf)"): no key takes an infinite value.
      bool below = spec.min_open || std::isinf(spec.min) ? x <= spec.min : x < spec.min;
      bool above = spec.max_open || std::isinf(spec.max) ? x >= spec.max : x > spec.max;
      if (below || above) fail("out of range");
      break;
    }
  }
  spec.set(cfg, v);
}

ConfigValue parse_value_text(const KeySpec& spec, std::string_view text) {
  std::string t(text);
  auto trim = [](std::string& s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
  };
  trim(t);
  if (t.size() >= 2 && (t.front() == '"' || t.front() == '\'') && t.back() == t.front())
    return t.substr(1, t.size() - 2);
  if (t == "true") return true;
  if (t == "false") return false;
  if (spec.type == ValueType::Int) {
    std::int64_t i = 0;
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), i);
    if (ec == std::errc() && p == t.data() + t.size()) return i;
  }
  if (spec.type == ValueType::Int || spec.type == ValueType::Real) {
    double d = 0;
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), d);
    if (ec == std::errc() && p == t.data() + t.size()) return d;
    if (t == "inf" || t == "+inf") return std::numeric_limits<double>::infinity();
  }
  return t;  // a bare string: the type check in assign() reports a mismatch
}

void apply_override(Config& cfg, std::string_view assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string_view::npos)
    throw ConfigError(fmt::format("--set '{}': expected section.key=value", assignment));
  std::string name(assignment.substr(0, eq));
  name.erase(name.find_last_not_of(" \t") + 1);
  const KeySpec* spec = find_key(name);
  if (!spec) throw ConfigError(fmt::format("unknown config key '{}' (see docs/CONFIG.md)", name));
  assign(cfg, *spec, parse_value_text(*spec, assignment.substr(eq + 1)));
}

void validate(const Config& c) {
  // The same shape as assign()'s messages: the key, why, its value and the range these other keys allow.
  auto fail = [](std::string_view key, std::string_view why, double got, const std::string& allowed) {
    throw ConfigError(fmt::format("config key '{}': {} (got {}; allowed: {})", key, why, got, allowed));
  };
  const RunConfig& run = c.run;
  if (run.t_skip >= run.t_end)
    fail("run.t_skip", "must be below run.t_end", run.t_skip, fmt::format("[0, run.t_end = {})", run.t_end));
  if (run.dt_sample > run.t_end)
    fail("run.dt_sample", "must not exceed run.t_end", run.dt_sample, fmt::format("(0, run.t_end = {}]", run.t_end));
  constexpr double kMaxSamples = 1e8;
  if (run.t_end / run.dt_sample > kMaxSamples) {
    fail("run.dt_sample",
         fmt::format("run.t_end / run.dt_sample = {:.3g} samples, more than the {:g} allowed",
                     run.t_end / run.dt_sample, kMaxSamples),
         run.dt_sample,
         fmt::format("[run.t_end / {:g} = {}, run.t_end = {}]", kMaxSamples, run.t_end / kMaxSamples, run.t_end));
  }
  if (c.cell.window_width > c.cell.Ly) {
    fail("cell.window_width", "must not exceed the wall width cell.Ly", c.cell.window_width,
         fmt::format("[0, cell.Ly = {}]", c.cell.Ly));
  }
  if (c.analysis.f_dissolve >= c.analysis.f_c) {
    fail("analysis.f_dissolve", "must be below analysis.f_c (a cluster forms above f_c and dissolves below it)",
         c.analysis.f_dissolve, fmt::format("(0, analysis.f_c = {})", c.analysis.f_c));
  }
  const int n_light = c.gas.n_light();
  if (std::abs(c.flux.initial_asymmetry) > n_light) {
    fail("flux.initial_asymmetry", "cannot move more light particles than there are", c.flux.initial_asymmetry,
         fmt::format("[-N_light, N_light] = [-{0}, {0}] with N_light = gas.N0 - round(gas.phi_h gas.N0)", n_light));
  }
}

}  // namespace granclock
