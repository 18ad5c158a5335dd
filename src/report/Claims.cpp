#include "report/Claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "analysis/Statistics.hpp"

namespace granclock::report {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPhiTol = 1e-9;

// A named state: d-OSC and SLOW are decided too, but neither counts as OSC or ASY in a claim.
bool decided(const std::string& s) {
  return s != "undecided" && s != "pending";
}

std::string num(double v) {
  return std::isinf(v) ? "none" : fmt::format("{:g}", v);
}

// P(X >= k) for X ~ Binomial(n, 1/2).
double upper_tail(int k, int n) {
  double p = 0;
  for (int j = std::max(k, 0); j <= n; ++j)
    p += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0) - n * std::log(2.0));
  return std::min(p, 1.0);
}

struct Interval {
  double a = -kInf, b = kInf;  // the threshold lies in (a, b]
  int points = 0, undecided = 0;
};

Interval threshold_interval(const std::vector<StatePoint>& points, double phi) {
  Interval iv;
  for (const auto& p : points) {
    if (std::abs(p.phi_h - phi) > kPhiTol) continue;
    ++iv.points;
    if (!decided(p.state)) ++iv.undecided;
    if (p.state == "OSC") iv.b = std::min(iv.b, p.v_prime);
  }
  for (const auto& p : points) {
    if (std::abs(p.phi_h - phi) > kPhiTol || p.state != "ASY") continue;
    if (p.v_prime < iv.b) iv.a = std::max(iv.a, p.v_prime);
  }
  return iv;
}

}  // namespace

std::string power_text(const std::vector<StatePoint>& points) {
  int runs = 0;
  for (const auto& p : points) runs += p.state == "pending" ? 0 : p.replicas;
  return fmt::format("{} point{}, {} run{}", points.size(), points.size() == 1 ? "" : "s", runs, runs == 1 ? "" : "s");
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Reproduced:
      return "reproduced";
    case Verdict::NotReproduced:
      return "not reproduced";
    case Verdict::NotDetermined:
      return "not determined";
  }
  return "?";
}

StepStats step_stats(const std::vector<int>& steps) {
  StepStats s;
  s.steps = static_cast<int>(steps.size());
  for (std::size_t i = 1; i < steps.size(); ++i) {
    ++s.pairs;
    if (steps[i] != steps[i - 1]) ++s.reversals;
  }
  return s;
}

StepStats& operator+=(StepStats& a, const StepStats& b) {
  a.steps += b.steps;
  a.pairs += b.pairs;
  a.reversals += b.reversals;
  return a;
}

ClaimResult three_states(const std::vector<StatePoint>& points) {
  std::map<std::string, std::vector<double>> seen;
  int open = 0;
  for (const auto& p : points) {
    if (decided(p.state)) {
      seen[p.state].push_back(p.v_prime);
    } else {
      ++open;
    }
  }
  std::string found;
  for (const char* s : {"ASY", "HOM", "OSC"}) {
    auto& v_of_state = seen[s];  // ascending, each v' once (the states sweep and the grid share some)
    std::sort(v_of_state.begin(), v_of_state.end());
    v_of_state.erase(std::unique(v_of_state.begin(), v_of_state.end()), v_of_state.end());
    std::string vs;
    for (double v : v_of_state) vs += (vs.empty() ? "" : ", ") + fmt::format("{:g}", v);
    found += fmt::format("{}{} at v' = {}", found.empty() ? "" : "; ", s, vs.empty() ? "none" : vs);
  }
  found += fmt::format(" ({}; {} pending or undecided)", power_text(points), open);
  const bool all = !seen["ASY"].empty() && !seen["HOM"].empty() && !seen["OSC"].empty();
  if (all) return {Verdict::Reproduced, found};
  if (open == 0 && !points.empty()) return {Verdict::NotReproduced, found};
  return {Verdict::NotDetermined, found};
}

ClaimResult threshold_falls(const std::vector<StatePoint>& points, const std::vector<double>& phis) {
  std::vector<Interval> iv;
  std::string found;
  for (double phi : phis) {
    iv.push_back(threshold_interval(points, phi));
    const auto& i = iv.back();
    std::string where;
    if (i.points == 0) {
      where = "no points";
    } else if (std::isinf(i.b)) {
      where = std::isinf(i.a) ? "no OSC, no ASY" : fmt::format("no OSC; ASY up to v' = {}", num(i.a));
    } else {
      where = std::isinf(i.a) ? fmt::format("<= {}", num(i.b)) : fmt::format("in ({}, {}]", num(i.a), num(i.b));
    }
    found += fmt::format("{}phi_h = {:g}: {}", found.empty() ? "" : "; ", phi, where);
  }
  std::vector<StatePoint> used;
  for (const auto& p : points) {
    for (double phi : phis)
      if (std::abs(p.phi_h - phi) <= kPhiTol) used.push_back(p);
  }
  found = "OSC threshold " + found + " (" + power_text(used) + ")";
  bool ordered = iv.size() >= 2, contradicted = false;
  for (std::size_t k = 0; k + 1 < iv.size(); ++k) {
    const auto& lo_phi = iv[k];
    const auto& hi_phi = iv[k + 1];
    // Certainly falls: everything at the lower phi_h up to a is non-OSC, and hi_phi oscillates at b <= a.
    if (!(lo_phi.a >= hi_phi.b && !std::isinf(hi_phi.b))) ordered = false;
    // Certainly does not fall: lo_phi oscillates at or below a decided non-OSC point of hi_phi.
    if (!std::isinf(lo_phi.b) && !std::isinf(hi_phi.a) && lo_phi.b <= hi_phi.a) contradicted = true;
  }
  if (contradicted) return {Verdict::NotReproduced, found};
  if (ordered) return {Verdict::Reproduced, found};
  return {Verdict::NotDetermined, found};
}

ClaimResult no_oscillation_above(const std::vector<StatePoint>& points, double phi_max) {
  int above = 0, osc = 0, dosc = 0, open = 0;
  std::set<double> phis;
  std::vector<StatePoint> used;
  for (const auto& p : points) {
    if (p.phi_h <= phi_max + kPhiTol) continue;
    ++above;
    used.push_back(p);
    phis.insert(p.phi_h);
    if (p.state == "OSC") ++osc;
    if (p.state == "d-OSC") ++dosc;
    if (!decided(p.state)) ++open;
  }
  std::string ph;
  for (double p : phis) ph += (ph.empty() ? "" : ", ") + fmt::format("{:g}", p);
  const std::string found =
      above == 0 ? fmt::format("no points above phi_h = {:g}", phi_max)
                 : fmt::format("phi_h = {}: {}, {} OSC, {} pending or undecided", ph, power_text(used), osc, open) +
                       (dosc ? fmt::format("; {} d-OSC (one species oscillating over an "
                                           "anchored cluster: not counted as OSC)",
                                           dosc)
                             : std::string());
  if (osc > 0) return {Verdict::NotReproduced, found};
  if (above > 0 && open == 0) return {Verdict::Reproduced, found};
  return {Verdict::NotDetermined, found};
}

ClaimResult light_leave_first(int light_first, int decided_count) {
  const std::string found =
      fmt::format("light count halved first in {} of {} cluster dissolutions", light_first, decided_count);
  if (decided_count <= 0) return {Verdict::NotDetermined, found + " (no dissolution observed)"};
  const double p_light = upper_tail(light_first, decided_count);
  const double p_heavy = upper_tail(decided_count - light_first, decided_count);
  const std::string with_p = found + fmt::format(" (sign test p = {:.2g})", std::min(p_light, p_heavy));
  if (p_light < 0.05) return {Verdict::Reproduced, with_p};
  if (p_heavy < 0.05) return {Verdict::NotReproduced, with_p};
  return {Verdict::NotDetermined, with_p};
}

ClaimResult deterministic_ordered(const std::string& state, const StepStats& s) {
  const std::string found =
      fmt::format("{}: {} switches, {} reversals in {} step pairs", state, s.steps, s.reversals, s.pairs);
  if (state != "OSC" || s.pairs < 2) return {Verdict::NotDetermined, found};
  return {s.reversals == 0 ? Verdict::Reproduced : Verdict::NotReproduced, found};
}

ClaimResult direction_from_asymmetry(const std::vector<int>& steps, const std::vector<int>& reversed_steps) {
  const auto a = step_stats(steps), b = step_stats(reversed_steps);
  const auto dir = [](const std::vector<int>& s) { return s.empty() ? 0 : s.front(); };
  const std::string found = fmt::format(
      "one light sphere moved to compartment 2: steps {:+d} ({} switches, {} reversals); to compartment K: steps "
      "{:+d} ({} switches, {} reversals)",
      dir(steps), a.steps, a.reversals, dir(reversed_steps), b.steps, b.reversals);
  if (a.pairs < 2 || b.pairs < 2) return {Verdict::NotDetermined, found};
  const bool ok = a.reversals == 0 && b.reversals == 0 && dir(steps) == -dir(reversed_steps);
  return {ok ? Verdict::Reproduced : Verdict::NotReproduced, found};
}

ClaimResult noise_irregular_like_md(const StepStats& noisy, const StepStats& md) {
  const auto frac = [](const StepStats& s) { return s.pairs ? double(s.reversals) / s.pairs : 0.0; };
  std::string found = fmt::format("reversal fraction: noisy flux model {:.2f} ({}/{}), MD {:.2f} ({}/{})", frac(noisy),
                                  noisy.reversals, noisy.pairs, frac(md), md.reversals, md.pairs);
  if (noisy.pairs < 3 || md.pairs < 3) return {Verdict::NotDetermined, found + "; too few switches to compare"};
  if (noisy.reversals == 0) return {Verdict::NotReproduced, found + "; the noisy model stays ordered"};
  if (md.reversals == 0) return {Verdict::NotReproduced, found + "; the MD order is regular"};
  const double p = double(noisy.reversals + md.reversals) / (noisy.pairs + md.pairs);
  const double sigma = std::sqrt(p * (1 - p) * (1.0 / noisy.pairs + 1.0 / md.pairs));
  const double z = sigma > 0 ? (frac(noisy) - frac(md)) / sigma : 0.0;
  found += fmt::format("; difference {:.1f} sigma", std::abs(z));
  if (std::abs(z) < 2) return {Verdict::Reproduced, found};
  if (std::abs(z) > 3) return {Verdict::NotReproduced, found};
  return {Verdict::NotDetermined, found};
}

ClaimResult interval_decreases(const std::vector<std::vector<double>>& dwell_series) {
  double S = 0, V = 0;
  int runs = 0, dwells = 0;
  for (const auto& d : dwell_series) {
    if (d.size() < 3) continue;
    const auto t = analysis::mann_kendall(d);
    S += t.S;
    V += t.variance;
    ++runs;
    dwells += static_cast<int>(d.size());
  }
  std::string found = fmt::format(
      "Mann-Kendall trend of the dwell time against the switch index over {} run{} "
      "with 3 or more dwells ({} dwells)",
      runs, runs == 1 ? "" : "s", dwells);
  if (runs == 0 || V <= 0) return {Verdict::NotDetermined, found + ": too few dwells for a trend"};
  const double z = S == 0 ? 0.0 : (S - (S > 0 ? 1.0 : -1.0)) / std::sqrt(V);  // continuity corrected
  const double p = std::erfc(std::abs(z) / std::sqrt(2.0));
  found += fmt::format(": S = {:g}, z = {:.2f}, p = {:.2g} ({})", S, z, p,
                       S < 0   ? "shorter later"
                       : S > 0 ? "longer later"
                               : "no trend");
  if (p < 0.05) return {S < 0 ? Verdict::Reproduced : Verdict::NotReproduced, found};
  return {Verdict::NotDetermined, found};
}

ClaimResult two_stable_cycles_no_chaos(const std::vector<CycleFacts>& cycles, double lyapunov, double lyapunov_error) {
  std::string found;
  int good = 0;
  bool unstable = false;
  std::vector<std::string> directions;
  for (const auto& c : cycles) {
    found += fmt::format("{}{}: {}", found.empty() ? "" : "; ", c.direction,
                         !c.converged ? std::string("not converged")
                                      : fmt::format("{} (largest |mu| = {:.3g})", c.stable ? "stable" : "unstable",
                                                    c.largest_multiplier));
    if (!c.converged) continue;
    unstable |= !c.stable;
    if (c.stable && std::find(directions.begin(), directions.end(), c.direction) == directions.end()) {
      directions.push_back(c.direction);
      ++good;
    }
  }
  if (cycles.empty()) found = "no limit cycle found";
  const bool have_exponent = std::isfinite(lyapunov) && std::isfinite(lyapunov_error);
  if (have_exponent) found += fmt::format("; largest Lyapunov exponent {:.2e} ± {:.1e}", lyapunov, lyapunov_error);
  if (have_exponent && lyapunov > 3 * lyapunov_error) return {Verdict::NotReproduced, found + " (chaos)"};
  if (unstable) return {Verdict::NotReproduced, found};
  if (good < 2 || !have_exponent) return {Verdict::NotDetermined, found};
  return {Verdict::Reproduced, found};
}

ClaimResult noise_induces_hopping(const std::vector<HoppingFacts>& map) {
  const HoppingFacts* quiet = nullptr;
  const HoppingFacts* loud = nullptr;
  for (const auto& h : map) {
    if (h.K == 0) quiet = &h;
    if (h.K > 0 && (loud == nullptr || h.K > loud->K)) loud = &h;
  }
  std::string found;
  if (quiet != nullptr)
    found = fmt::format("K = 0: {} reversals in {} step pairs", quiet->reversals, quiet->step_pairs);
  if (loud != nullptr) {
    const auto ci = analysis::wilson_interval(loud->reversals, std::max(1, loud->step_pairs));
    found += fmt::format("{}K = {:g}: {} in {} ({:.2f} [{:.2f}, {:.2f}])", found.empty() ? "" : "; ", loud->K,
                         loud->reversals, loud->step_pairs,
                         loud->step_pairs ? double(loud->reversals) / loud->step_pairs : 0.0, ci.lo, ci.hi);
  }
  if (quiet == nullptr || loud == nullptr) return {Verdict::NotDetermined, found.empty() ? "no hopping map" : found};
  if (quiet->reversals > 0) return {Verdict::NotReproduced, found + "; the noise-free model reverses"};
  if (loud->reversals == 0 && loud->step_pairs >= 30) return {Verdict::NotReproduced, found + "; no hop with noise"};
  const bool hops = loud->step_pairs > 0 && analysis::wilson_interval(loud->reversals, loud->step_pairs).lo > 0;
  if (quiet->step_pairs < 10 || !hops) return {Verdict::NotDetermined, found};
  return {Verdict::Reproduced, found};
}

}  // namespace granclock::report
