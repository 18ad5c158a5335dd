#pragma once
// The paper's claims, each decided from data by a rule stated here (never a literal verdict):
// reproduced, not reproduced (the data contradict it), or not determined (too little data: points
// pending or undecided, too few switches, a coarse grid).
#include <string>
#include <vector>

namespace granclock::report {

enum class Verdict { Reproduced, NotReproduced, NotDetermined };
[[nodiscard]] const char* to_string(Verdict v);  // "reproduced", "not reproduced", "not determined"

struct ClaimResult {
  Verdict verdict = Verdict::NotDetermined;
  std::string found;  // what this run found, with the numbers behind it
};

// One point of a phase diagram: its state (analysis::state_names(): "ASY", "HOM", "OSC", "d-OSC",
// "SLOW", "undecided"), or "pending" (no replica complete yet, or all failed). With replicas the
// state is their majority ("undecided" without one) and `shares` says how many runs had each state.
struct StatePoint {
  double v_prime = 0, phi_h = 0;
  std::string state;
  int replicas = 1;                                 // complete runs behind the state
  int votes = 1;                                    // of which in `state`
  bool significant = false;                         // the majority's 95 % Wilson interval lies above 1/2
  std::vector<std::pair<std::string, int>> shares;  // (state, runs), every state with runs; empty: one run
};

// Points and runs behind a set of phase-diagram points, as a claim states its power: "P points, R runs".
[[nodiscard]] std::string power_text(const std::vector<StatePoint>& points);

// Order statistics of a run's cluster steps on the ring (+1 / -1 per switch): pairs of successive
// steps, and how many of them reverse direction.
struct StepStats {
  int steps = 0;
  int pairs = 0, reversals = 0;
};
[[nodiscard]] StepStats step_stats(const std::vector<int>& steps);
StepStats& operator+=(StepStats& a, const StepStats& b);

// The three states (ASY, HOM, OSC) occur at phi_h = 0.2: reproduced when all three are among the
// points; not reproduced when every point is decided (none pending or undecided) and one is
// missing; otherwise not determined.
[[nodiscard]] ClaimResult three_states(const std::vector<StatePoint>& points);

// The lowest oscillating v' (the OSC threshold) falls as phi_h grows over `phis` (0.1, 0.2, 0.3).
// On a grid the threshold at phi lies in (a, b]: b the lowest OSC v', a the highest ASY v' below b
// (too weak a drive to oscillate; b = inf when no point oscillates, a = -inf without ASY). The
// claim is reproduced when the intervals are strictly ordered (a(phi_k) >= b(phi_k+1)), not
// reproduced when some pair is certainly in the wrong order (b(phi_k) <= a(phi_k+1)), and not
// determined otherwise.
[[nodiscard]] ClaimResult threshold_falls(const std::vector<StatePoint>& points, const std::vector<double>& phis);

// No oscillation for phi_h > phi_max (0.5): not reproduced when any point above oscillates;
// reproduced when there is at least one point above and all are decided and none oscillates;
// otherwise not determined.
[[nodiscard]] ClaimResult no_oscillation_above(const std::vector<StatePoint>& points, double phi_max);

// Light spheres leave a cluster before the heavy ones: over the dissolutions where both species
// halved, `light_first` of `decided` had the light count halve first. A one-sided sign test
// against "either species first with probability 1/2": reproduced when P(X >= light_first) < 0.05,
// not reproduced when P(X <= light_first) < 0.05, not determined otherwise.
[[nodiscard]] ClaimResult light_leave_first(int light_first, int decided);

// The deterministic flux model clusters in a fixed cyclic order: an OSC run with at least two
// step pairs; reproduced when none reverses, not reproduced when one does.
[[nodiscard]] ClaimResult deterministic_ordered(const std::string& state, const StepStats& s);

// The direction of the cycle is set by the initial asymmetry: both runs ordered, and in opposite
// directions.
[[nodiscard]] ClaimResult direction_from_asymmetry(const std::vector<int>& steps,
                                                   const std::vector<int>& reversed_steps);

// Noise makes the flux model's order irregular like the MD's: both have reversals, and their
// reversal fractions agree (two-proportion z test on the pooled step pairs: |z| < 2 reproduced,
// |z| > 3 not reproduced). A model without reversals is not reproduced; fewer than 3 step pairs in
// either is not determined.
[[nodiscard]] ClaimResult noise_irregular_like_md(const StepStats& noisy, const StepStats& md);

// The experiment the paper cites: "the clustering transition interval was found to decrease with
// the evolution time". Within each run, the Mann-Kendall trend of its dwell times against their
// index; pooled over runs (their S and null variances add, so runs of different lengths combine
// without mixing their time scales): reproduced when the pooled trend is downward at p < 0.05
// (two-sided), not reproduced when it is upward at p < 0.05, not determined otherwise. Runs with
// fewer than 3 dwells carry no trend.
[[nodiscard]] ClaimResult interval_decreases(const std::vector<std::vector<double>>& dwell_series);

// "Two stable limit cycles" and "no chaotic behaviour" of the deterministic flux model. Input: the
// cycles found (their direction, whether shooting converged and whether every non-trivial Floquet
// multiplier is inside the unit circle) and the largest Lyapunov exponent on the attractor with its
// standard error. Reproduced when two converged, stable cycles of opposite direction exist and the
// exponent is not positive beyond 3 errors; not reproduced when it is (chaos), or when a converged
// cycle is unstable; not determined without two converged cycles or an exponent.
struct CycleFacts {
  std::string direction;
  bool converged = false, stable = false;
  double largest_multiplier = 0;
};
[[nodiscard]] ClaimResult two_stable_cycles_no_chaos(const std::vector<CycleFacts>& cycles, double lyapunov,
                                                     double lyapunov_error);

// "Noise makes the system jump from one limit cycle to the other": without noise no reversal (at
// least 10 step pairs), with noise (the largest K of the map) a reversal fraction whose 95 % Wilson
// interval excludes 0. Reproduced when both hold, not reproduced when the noise-free model reverses
// or the noisy one never does with at least 30 step pairs; not determined otherwise.
struct HoppingFacts {
  double K = 0;
  int step_pairs = 0, reversals = 0;
};
[[nodiscard]] ClaimResult noise_induces_hopping(const std::vector<HoppingFacts>& map);

}  // namespace granclock::report
