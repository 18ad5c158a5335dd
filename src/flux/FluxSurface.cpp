#include "flux/FluxSurface.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

#include "core/ConfigKeys.hpp"

namespace granclock::flux {

extern const char* const kBuiltinFluxSurfaceText;  // FluxSurfaceData.cpp, generated from data/flux_surface.csv

namespace {

constexpr std::string_view kColumns =
    "v_prime,n_light,n_heavy,t_measured,crossings_light,crossings_heavy,T_light,T_heavy,events,wall_s";

std::vector<std::string> split(std::string_view line, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == sep) {
      out.emplace_back(line.substr(start, i - start));
      start = i + 1;
    }
  }
  return out;
}

std::string trim(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

double to_double(const std::string& s, const std::string& where) {
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  try {
    std::size_t used = 0;
    const double x = std::stod(s, &used);
    if (used == s.size()) return x;
  } catch (const std::exception&) {
  }
  throw ConfigError(fmt::format("{}: '{}' is not a number", where, s));
}

std::uint64_t to_count(const std::string& s, const std::string& where) {
  std::uint64_t x = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || p != s.data() + s.size())
    throw ConfigError(fmt::format("{}: '{}' is not a non-negative integer", where, s));
  return x;
}

// The monomials x^a y^b of total degree <= d, in a fixed order.
std::vector<std::pair<int, int>> monomials(int d) {
  std::vector<std::pair<int, int>> m;
  for (int total = 0; total <= d; ++total)
    for (int a = total; a >= 0; --a) m.emplace_back(a, total - a);
  return m;
}

}  // namespace

const std::vector<std::string>& flux_surface_keys() {
  static const std::vector<std::string> keys{"cell.Lx",           "cell.Ly",        "cell.window_h", "cell.window_H",
                                             "cell.window_width", "gas.mass_ratio", "gas.e",         "gas.e_wall",
                                             "md.floor",          "md.t_c",         "md.g"};
  return keys;
}

std::vector<std::pair<std::string, std::string>> flux_surface_cell(const Config& cfg) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& k : flux_surface_keys()) out.emplace_back(k, format_value(find_key(k)->get(cfg)));
  return out;
}

std::vector<double> FluxSurfaceTable::v_primes() const {
  std::vector<double> v;
  for (const auto& r : rows) v.push_back(r.v_prime);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::string format_flux_surface_header(const Config& cfg) {
  std::string s =
      "# granclock flux-surface: window crossings out of a compartment of fixed content (docs/MODEL.md 5.11)\n";
  for (const auto& [k, v] : flux_surface_cell(cfg)) s += fmt::format("# {} = {}\n", k, v);
  return s + std::string(kColumns) + "\n";
}

std::string format_flux_surface_row(const FluxSurfaceRow& r) {
  auto real = [](double x) { return std::isnan(x) ? std::string("nan") : fmt::format("{:.6g}", x); };
  return fmt::format("{},{},{},{},{},{},{},{},{},{:.3f}\n", r.v_prime, r.n_light, r.n_heavy, r.t_measured,
                     r.crossings[0], r.crossings[1], real(r.temperature[0]), real(r.temperature[1]), r.events,
                     r.wall_seconds);
}

FluxSurfaceTable parse_flux_surface(std::string_view text, const std::string& source) {
  FluxSurfaceTable t;
  bool header = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    const std::string where = fmt::format("{}, line {}", source, line_no);
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto eq = line.find('=');
      if (eq == std::string::npos) continue;
      const std::string key = trim(std::string_view(line).substr(1, eq - 1));
      if (std::find(flux_surface_keys().begin(), flux_surface_keys().end(), key) != flux_surface_keys().end())
        t.cell.emplace_back(key, trim(std::string_view(line).substr(eq + 1)));
      continue;
    }
    if (!header) {
      if (line != kColumns) throw ConfigError(fmt::format("{}: expected the columns '{}'", where, kColumns));
      header = true;
      continue;
    }
    const auto f = split(line, ',');
    if (f.size() != 10) throw ConfigError(fmt::format("{}: expected 10 columns, found {}", where, f.size()));
    FluxSurfaceRow r;
    r.v_prime = to_double(f[0], where);
    r.n_light = static_cast<int>(to_count(f[1], where));
    r.n_heavy = static_cast<int>(to_count(f[2], where));
    r.t_measured = to_double(f[3], where);
    r.crossings = {to_count(f[4], where), to_count(f[5], where)};
    r.temperature = {to_double(f[6], where), to_double(f[7], where)};
    r.events = to_count(f[8], where);
    r.wall_seconds = to_double(f[9], where);
    if (!(r.v_prime > 0) || !(r.t_measured > 0) || r.n_light + r.n_heavy < 1) {
      throw ConfigError(
          fmt::format("{}: v_prime and t_measured must be > 0 and the content at least one sphere", where));
    }
    t.rows.push_back(r);
  }
  if (!header) throw ConfigError(fmt::format("{}: no column line '{}'", source, kColumns));
  if (t.cell.size() != flux_surface_keys().size()) {
    throw ConfigError(fmt::format("{}: the '# key = value' lines must name each of the {} cell keys", source,
                                  flux_surface_keys().size()));
  }
  return t;
}

const FluxSurfaceTable& builtin_flux_surface() {
  static const FluxSurfaceTable t = parse_flux_surface(kBuiltinFluxSurfaceText, "data/flux_surface.csv (built in)");
  return t;
}

const FluxSurfaceTable& flux_surface_for(const Config& cfg) {
  if (cfg.flux.surface_file.empty()) return builtin_flux_surface();
  // Read once per file: the scans build a law per point, from several threads.
  static std::mutex mutex;
  static std::map<std::string, FluxSurfaceTable> cache;
  const std::lock_guard lock(mutex);
  auto it = cache.find(cfg.flux.surface_file);
  if (it != cache.end()) return it->second;
  std::ifstream in(cfg.flux.surface_file);
  if (!in) {
    throw ConfigError(
        fmt::format("config key 'flux.surface_file': cannot read '{}' (a table of 'granclock "
                    "flux-surface'; empty: the built-in table)",
                    cfg.flux.surface_file));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return cache.emplace(cfg.flux.surface_file, parse_flux_surface(text.str(), cfg.flux.surface_file)).first->second;
}

namespace {
double coordinate(double N) {
  return std::sqrt((std::max(N, 0.0) + LogRateFit::kOffset) / LogRateFit::kScale);
}
double coordinate_slope(double N) {  // d coordinate / dN
  return 0.5 / (LogRateFit::kScale * coordinate(N));
}
}  // namespace

// Both walk the monomials in monomials()' order without building the list: the law evaluates them
// at every integration step.
double LogRateFit::log_rate(double Nl, double Nh) const {
  const double x = coordinate(Nl), y = coordinate(Nh);
  double s = 0;
  std::size_t k = 0;
  for (int total = 0; total <= degree; ++total) {
    for (int a = total; a >= 0; --a) s += coefficients[k++] * std::pow(x, a) * std::pow(y, total - a);
  }
  return s;
}

std::pair<double, double> LogRateFit::gradient(double Nl, double Nh) const {
  const double x = coordinate(Nl), y = coordinate(Nh);
  double gx = 0, gy = 0;
  std::size_t k = 0;
  for (int total = 0; total <= degree; ++total) {
    for (int a = total; a >= 0; --a, ++k) {
      const int b = total - a;
      if (a > 0) gx += coefficients[k] * a * std::pow(x, a - 1) * std::pow(y, b);
      if (b > 0) gy += coefficients[k] * b * std::pow(x, a) * std::pow(y, b - 1);
    }
  }
  return {gx * coordinate_slope(Nl), gy * coordinate_slope(Nh)};
}

LogRateFit fit_log_rate(const std::vector<FluxSurfaceRow>& rows, int species, int degree) {
  LogRateFit fit;
  fit.degree = degree;
  const auto m = monomials(degree);
  const auto p = static_cast<Eigen::Index>(m.size());
  std::vector<const FluxSurfaceRow*> use;
  for (const auto& r : rows)
    if (r.count(species) > 0) use.push_back(&r);
  const auto n = static_cast<Eigen::Index>(use.size());
  if (n < p) {
    throw ConfigError(
        fmt::format("flux surface: {} contents with {} spheres, fewer than the {} coefficients of the fit", n,
                    species == 0 ? "light" : "heavy", p));
  }
  Eigen::MatrixXd X(n, p);
  Eigen::VectorXd counts(n), offset(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& r = *use[static_cast<std::size_t>(i)];
    const double x = coordinate(r.n_light), y = coordinate(r.n_heavy);
    for (Eigen::Index k = 0; k < p; ++k)
      X(i, k) = std::pow(x, m[static_cast<std::size_t>(k)].first) * std::pow(y, m[static_cast<std::size_t>(k)].second);
    counts(i) = static_cast<double>(r.crossings[species]);
    offset(i) = std::log(2.0 * r.t_measured * r.count(species));
    fit.crossings += r.crossings[species];
  }
  // Poisson regression with a log link by iteratively re-weighted least squares, started from the
  // pooled mean rate (a tiny ridge keeps contents with no crossing from sending a coefficient off).
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(p);
  beta(0) = std::log(std::max(counts.sum(), 0.5) / offset.array().exp().sum());
  constexpr double kRidge = 1e-8;
  for (int iter = 0; iter < 100; ++iter) {
    const Eigen::VectorXd eta = X * beta + offset;
    const Eigen::VectorXd mu = eta.array().min(700.0).exp();
    const Eigen::VectorXd z = eta - offset + ((counts - mu).array() / mu.array().max(1e-300)).matrix();
    const Eigen::MatrixXd XtW = X.transpose() * mu.asDiagonal();
    Eigen::MatrixXd A = XtW * X;
    A.diagonal().array() += kRidge * A.diagonal().maxCoeff();
    const Eigen::VectorXd next = A.ldlt().solve(XtW * z);
    const double change = (next - beta).cwiseAbs().maxCoeff();
    beta = next;
    if (change < 1e-10) break;
  }
  fit.coefficients.assign(beta.data(), beta.data() + p);
  const Eigen::VectorXd mu = (X * beta + offset).array().exp();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double y = counts(i), u = mu(i);
    fit.deviance += 2 * ((y > 0 ? y * std::log(y / u) : 0.0) - (y - u));
  }
  fit.points = static_cast<int>(n);
  fit.dof = static_cast<int>(n - p);
  return fit;
}

}  // namespace granclock::flux
