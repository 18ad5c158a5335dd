// analysis/WindowFlux against synthetic runs whose flux law is known: crossings drawn as a Poisson
// process (Gillespie's direct method, std::mt19937_64 with a fixed seed) whose rate per window is
// F_i(N_l, N_h) of the source compartment, the counts sampled every dt as the MD samples them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "analysis/WindowFlux.hpp"

using namespace granclock;
using namespace granclock::analysis;

namespace {

// A flux law per window: F_i(N_l, N_h), i = 0 light, 1 heavy.
using Law = std::function<double(int species, double Nl, double Nh)>;

// Per-sphere rates falling with the total, faster for the light species, as the paper's law does
// (its T falls with N); homogeneous states are stable (F_i rises with N_i at these contents).
double example_law(int species, double Nl, double Nh) {
  const double N = Nl + Nh;
  return species == 0 ? 0.03 * Nl * std::exp(-N / 120) : 0.01 * Nh * std::exp(-N / 200);
}

struct Synthetic {
  CountSeries counts;
  std::vector<WindowCrossing> crossings;
};

struct SyntheticSpec {
  int K = 3;
  bool cyclic = true;
  int Nl0 = 90, Nh0 = 30;  // spread evenly at t = 0
  double t_end = 3e4, dt = 0.5;
  std::uint64_t seed = 20240611;
  int burst = 1;  // spheres of one species that cross together (1: independent crossings)
  // The sample temperature as a function of the content (NaN for an empty compartment).
  std::function<double(double, double)> temperature = [](double, double) { return 1.0; };
};

// Each (compartment, window, species) is a channel firing at F_i(content) / burst; a firing moves
// `burst` spheres through that window at once (only while the source holds that many), so the
// crossing rate is F_i where N_i >= burst and 0 below.
Synthetic simulate(const Law& law, const SyntheticSpec& spec) {
  const int K = spec.K;
  std::vector<std::vector<int>> neighbours(K);  // one entry per window of k
  for (int k = 0; k < K; ++k) {
    if (spec.cyclic || k > 0) neighbours[k].push_back((k + K - 1) % K);
    if (spec.cyclic || k + 1 < K) neighbours[k].push_back((k + 1) % K);
  }
  std::vector<std::vector<int>> N(2, std::vector<int>(K, 0));  // [species][compartment]
  for (int k = 0; k < K; ++k) {
    N[0][k] = spec.Nl0 / K + (k < spec.Nl0 % K);
    N[1][k] = spec.Nh0 / K + (k < spec.Nh0 % K);
  }
  Synthetic out;
  out.counts.K = K;
  auto sample = [&](double t) {
    std::vector<double> nl(K), nh(K), T(K);
    for (int k = 0; k < K; ++k) {
      nl[k] = N[0][k];
      nh[k] = N[1][k];
      T[k] = N[0][k] + N[1][k] > 0 ? spec.temperature(nl[k], nh[k]) : std::nan("");
    }
    out.counts.push(t, nl, nh, T);
  };
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  double t = 0;
  long long next_sample = 0;
  std::vector<double> rate(static_cast<std::size_t>(2 * K));  // [k * 2 + species], per window
  for (;;) {
    double total = 0;
    for (int k = 0; k < K; ++k) {
      for (int i = 0; i < 2; ++i) {
        const double r = N[i][k] >= spec.burst ? law(i, N[0][k], N[1][k]) / spec.burst : 0.0;
        rate[2 * k + i] = r;
        total += r * static_cast<double>(neighbours[k].size());
      }
    }
    const double t_next = t - std::log1p(-uniform(rng)) / total;
    while (static_cast<double>(next_sample) * spec.dt <= std::min(t_next, spec.t_end)) {
      sample(static_cast<double>(next_sample) * spec.dt);  // the content is constant until t_next
      ++next_sample;
    }
    if (t_next > spec.t_end) break;
    t = t_next;
    double pick = uniform(rng) * total;
    int from = K - 1, species = 1, to = neighbours[K - 1].back();
    for (int k = 0; k < K && pick >= 0; ++k) {
      for (int i = 0; i < 2 && pick >= 0; ++i) {
        for (int j : neighbours[k]) {
          pick -= rate[2 * k + i];
          if (pick < 0) {
            from = k, species = i, to = j;
            break;
          }
        }
      }
    }
    for (int b = 0; b < spec.burst; ++b) {
      --N[species][from];
      ++N[species][to];
      out.crossings.push_back({t, species, from, to});
    }
  }
  return out;
}

struct Pulls {
  int bins = 0;
  double rms = 0, max_abs = 0;
};

// (measured - true) / sigma over the bins and species where the true law expects at least
// `min_expected` crossings (chosen on the truth, not on the measured count, so that selecting
// does not bias the pulls). The truth is the law at the bin's mean content.
Pulls pulls(const std::vector<FluxBin>& rows, const Law& truth, bool block_error, double min_expected = 100) {
  Pulls p;
  double ss = 0;
  for (const auto& r : rows) {
    for (int i = 0; i < 2; ++i) {
      const double F = truth(i, r.Nl_mean, r.Nh_mean);
      if (F * r.window_exposure < min_expected) continue;
      const double sigma = block_error ? r.flux_err_block[i] : r.flux_err_poisson[i];
      const double pull = (r.flux[i] - F) / sigma;
      ++p.bins;
      ss += pull * pull;
      p.max_abs = std::max(p.max_abs, std::abs(pull));
    }
  }
  p.rms = p.bins ? std::sqrt(ss / p.bins) : std::nan("");
  return p;
}

WindowFluxParams unit_bins(const SyntheticSpec& spec, ContentBetweenSamples content) {
  WindowFluxParams p;
  p.windows = windows_per_compartment(spec.K, spec.cyclic);
  p.t_skip = 1000;
  p.dNl = p.dNh = p.dN = 1;  // integer contents: one content per bin, where the law is exact
  p.blocks = 20;
  p.content = content;
  return p;
}

const char* name(ContentBetweenSamples c) {
  return c == ContentBetweenSamples::HeldFromSample ? "held from sample" : "updated by crossings";
}

// The measured flux recovers the law within the Poisson error in every well-exposed bin (all
// pulls within 4 sigma: with ~10^2 bins a true Gaussian exceeds 4 with probability ~1 %), and the
// pulls' RMS is in [0.6, 1.6], so the error is neither much too small nor much too large; the
// block error (20 blocks, itself uncertain by ~16 %) likewise. Run on the paper's ring and on a
// line, where the end compartments have one window and share bins with two-window ones.
void expect_law_recovered(const SyntheticSpec& spec) {
  const Synthetic run = simulate(example_law, spec);
  for (const auto content : {ContentBetweenSamples::HeldFromSample, ContentBetweenSamples::UpdatedByCrossings}) {
    SCOPED_TRACE(name(content));
    const auto p = unit_bins(spec, content);
    for (const auto& rows :
         {measure_flux_by_content(run.counts, run.crossings, p), measure_flux_by_total(run.counts, run.crossings, p)}) {
      // By total, a bin holds one N but many compositions; the law N_i f(N) averages to
      // f(N) <N_i>, the law at the bin's mean content, exactly.
      const Pulls poisson = pulls(rows, example_law, false);
      const Pulls block = pulls(rows, example_law, true);
      EXPECT_GE(poisson.bins, 20);
      EXPECT_LT(poisson.max_abs, 4.0);
      EXPECT_GT(poisson.rms, 0.6);
      EXPECT_LT(poisson.rms, 1.6);
      EXPECT_GT(block.rms, 0.6);
      EXPECT_LT(block.rms, 1.6);
    }
  }
}

}  // namespace

TEST(WindowFlux, RecoversAPoissonLawOnTheRing) {
  expect_law_recovered(SyntheticSpec{});
}

TEST(WindowFlux, RecoversAPoissonLawOnALineWithOneWindowAtTheEnds) {
  SyntheticSpec spec;
  spec.K = 4;
  spec.cyclic = false;
  spec.Nl0 = 120;
  spec.Nh0 = 40;
  expect_law_recovered(spec);
}

TEST(WindowFlux, BlockErrorSeesCorrelatedCrossingsThatThePoissonErrorMisses) {
  // Spheres cross in pairs: the count in a bin is twice a Poisson number, its variance twice its
  // mean, so the Poisson error is sqrt(2) too small and the block error should see it.
  SyntheticSpec spec;
  spec.burst = 2;
  const Synthetic run = simulate(example_law, spec);
  const Law truth = [](int i, double Nl, double Nh) { return (i == 0 ? Nl : Nh) >= 2 ? example_law(i, Nl, Nh) : 0; };
  const auto rows = measure_flux_by_content(run.counts, run.crossings, unit_bins(spec, {}));
  const Pulls poisson = pulls(rows, truth, false), block = pulls(rows, truth, true);
  ASSERT_GE(block.bins, 20);
  EXPECT_GT(poisson.rms, 1.2);
  EXPECT_GT(block.rms, 0.6);
  EXPECT_LT(block.rms, 1.6);
  double ratio = 0;
  int n = 0;
  for (const auto& r : rows) {
    for (int i = 0; i < 2; ++i) {
      if (r.crossings[i] < 200) continue;
      ratio += r.flux_err_block[i] / r.flux_err_poisson[i];
      ++n;
    }
  }
  ASSERT_GT(n, 10);
  EXPECT_NEAR(ratio / n, std::sqrt(2.0), 0.2);
}

TEST(WindowFlux, ExposureAddsUpToTheAnalysedTimeTimesK) {
  SyntheticSpec spec;
  spec.K = 4;
  spec.cyclic = false;
  spec.t_end = 5000;
  spec.dt = 0.7;  // the last sample falls before t_end
  const Synthetic run = simulate(example_law, spec);
  const double t_last = run.counts.t.back(), t_skip = 1234.3;  // t_skip between two samples
  std::uint64_t expected_crossings = 0;
  for (const auto& x : run.crossings) expected_crossings += x.t > t_skip && x.t <= t_last;
  for (const auto content : {ContentBetweenSamples::HeldFromSample, ContentBetweenSamples::UpdatedByCrossings}) {
    SCOPED_TRACE(name(content));
    WindowFluxParams p;
    p.windows = windows_per_compartment(spec.K, spec.cyclic);
    p.t_skip = t_skip;
    p.dNl = 7;
    p.dNh = 3;
    p.dN = 5;
    p.content = content;
    for (const auto& rows :
         {measure_flux_by_content(run.counts, run.crossings, p), measure_flux_by_total(run.counts, run.crossings, p)}) {
      double exposure = 0, window_exposure = 0;
      std::uint64_t counted = 0;
      for (const auto& r : rows) {
        exposure += r.exposure;
        window_exposure += r.window_exposure;
        counted += r.crossings[0] + r.crossings[1];
      }
      EXPECT_NEAR(exposure, (t_last - t_skip) * spec.K, 1e-9 * t_last);
      EXPECT_NEAR(window_exposure, (t_last - t_skip) * (2 * spec.K - 2), 1e-9 * t_last);  // 1 + 2 + 2 + 1
      EXPECT_EQ(counted, expected_crossings);
    }
  }
}

namespace {
// A K = 2 ring sampled at t = 0, 1, ..., 10: one light sphere goes from compartment 1 to 2 in each
// interval, at t = 0.5, 1.5, 2.5, 3.5, 5 (the end of (4, 5]), 5.5, ..., 9.5; others outside the
// sampled time. Compartment 1 holds 20 - s light spheres at t = s, compartment 2 11 + s; 5 heavy each.
Synthetic hand_made() {
  Synthetic r;
  r.counts.K = 2;
  for (int s = 0; s <= 10; ++s) r.counts.push(s, {20.0 - s, 11.0 + s}, {5, 5}, {2, 3});
  for (double t : {-1.0, 0.5, 1.5, 2.5, 3.5, 5.0, 5.5, 6.5, 7.5, 8.5, 9.5}) r.crossings.push_back({t, 0, 0, 1});
  r.crossings.push_back({10.5, 1, 1, 0});
  return r;
}
}  // namespace

TEST(WindowFlux, CrossingsUpToTSkipAreIgnored) {
  const Synthetic run = hand_made();
  for (const auto content : {ContentBetweenSamples::HeldFromSample, ContentBetweenSamples::UpdatedByCrossings}) {
    SCOPED_TRACE(name(content));
    WindowFluxParams p;
    p.windows = windows_per_compartment(2, true);
    ASSERT_EQ(p.windows, (std::vector<int>{2, 2}));
    p.dNl = p.dNh = 100;  // one bin for everything
    p.content = content;
    p.t_skip = 5;  // the crossing at t = 5 itself is not after t_skip
    auto rows = measure_flux_by_content(run.counts, run.crossings, p);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_DOUBLE_EQ(rows[0].exposure, 2 * 5.0);
    EXPECT_EQ(rows[0].crossings[0], 5u);
    EXPECT_EQ(rows[0].crossings[1], 0u);
    EXPECT_DOUBLE_EQ(rows[0].flux[0], 5 / (2 * 5.0 * 2));
    EXPECT_DOUBLE_EQ(rows[0].T_mean, 2.5);
    p.t_skip = 4.5;  // inside an interval: its analysed half counts, with the crossing at 5
    rows = measure_flux_by_content(run.counts, run.crossings, p);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_DOUBLE_EQ(rows[0].exposure, 2 * 5.5);
    EXPECT_EQ(rows[0].crossings[0], 6u);
  }
  // With bins of one sphere the crossing at 5.5 is charged to compartment 1 as sampled at t = 5
  // (15 light, 5 heavy), which is in that bin for [5, 6) (compartment 2 was, before t_skip):
  // F = 1 / (1 x 2 windows).
  WindowFluxParams p;
  p.windows = {2, 2};
  p.dNl = p.dNh = 1;
  p.t_skip = 5;
  int found = 0;
  for (const auto& r : measure_flux_by_content(run.counts, run.crossings, p)) {
    if (r.Nl_lo == 15 && r.Nh_lo == 5) {
      ++found;
      EXPECT_DOUBLE_EQ(r.exposure, 1.0);
      EXPECT_DOUBLE_EQ(r.Nl_mean, 15.0);
      EXPECT_DOUBLE_EQ(r.flux[0], 0.5);
      EXPECT_DOUBLE_EQ(r.T_mean, 2.0);
    }
  }
  EXPECT_EQ(found, 1);
}

TEST(WindowFlux, TemperatureOfAConstantTSeriesIsThatT) {
  SyntheticSpec spec;
  spec.t_end = 5000;
  spec.Nl0 = 9;  // few spheres, so that compartments are sometimes empty (NaN temperature)
  spec.Nh0 = 3;
  spec.temperature = [](double, double) { return 7.25; };
  const Synthetic run = simulate(example_law, spec);
  bool saw_empty = false;
  for (const auto& row : run.counts.T) {
    for (double T : row) saw_empty |= std::isnan(T);
  }
  EXPECT_TRUE(saw_empty);
  const auto p = unit_bins(spec, {});
  for (const auto& rows :
       {measure_flux_by_content(run.counts, run.crossings, p), measure_flux_by_total(run.counts, run.crossings, p)}) {
    int with_T = 0;
    for (const auto& r : rows) {
      if (r.Nl_mean + r.Nh_mean == 0) {  // empty: no temperature, no flux
        EXPECT_TRUE(std::isnan(r.T_mean));
        EXPECT_EQ(r.T_samples, 0u);
        continue;
      }
      ++with_T;
      EXPECT_NEAR(r.T_mean, 7.25, 1e-12);
      if (r.blocks_seen >= 2) {
        EXPECT_NEAR(r.T_err, 0.0, 1e-12);
      }
    }
    EXPECT_GT(with_T, 5);
  }
}

TEST(WindowFlux, TemperatureIsBinnedByTheSampledContent) {
  SyntheticSpec spec;
  spec.t_end = 5000;
  spec.temperature = [](double Nl, double Nh) { return 3 + 0.25 * Nl - 0.5 * Nh; };
  const Synthetic run = simulate(example_law, spec);
  for (const auto content : {ContentBetweenSamples::HeldFromSample, ContentBetweenSamples::UpdatedByCrossings}) {
    SCOPED_TRACE(name(content));
    int checked = 0;
    for (const auto& r : measure_flux_by_content(run.counts, run.crossings, unit_bins(spec, content))) {
      if (r.T_samples == 0) continue;
      EXPECT_NEAR(r.T_mean, spec.temperature(r.Nl_lo, r.Nh_lo), 1e-12) << r.Nl_lo << " " << r.Nh_lo;
      ++checked;
    }
    EXPECT_GT(checked, 20);
  }
}

namespace {
// The message of the std::invalid_argument that f throws ("" when none).
std::string invalid_argument_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(WindowFlux, BadInputIsRefusedNamingTheParameter) {
  const Synthetic good = hand_made();
  WindowFluxParams ok;
  ok.windows = {2, 2};
  ok.dNl = ok.dNh = ok.dN = 1;
  ASSERT_EQ(invalid_argument_of([&] { (void)measure_flux_by_content(good.counts, good.crossings, ok); }), "");

  auto by_content = [](Synthetic run, WindowFluxParams p) {
    return invalid_argument_of([&] { (void)measure_flux_by_content(run.counts, run.crossings, p); });
  };
  auto by_total = [](Synthetic run, WindowFluxParams p) {
    return invalid_argument_of([&] { (void)measure_flux_by_total(run.counts, run.crossings, p); });
  };
  auto expect_names = [](const std::string& message, const std::string& parameter) {
    EXPECT_NE(message.find(parameter + ":"), std::string::npos) << "'" << message << "' should name " << parameter;
  };

  WindowFluxParams p = ok;
  p.windows = {2, 2, 2};  // K = 3 windows for a K = 2 series
  expect_names(by_content(good, p), "windows");
  p.windows = {2, 0};
  expect_names(by_content(good, p), "windows");

  Synthetic run = good;
  run.counts.K = 3;  // the rows have 2 entries
  p = ok;
  p.windows = {2, 2, 2};
  expect_names(by_content(run, p), "counts");
  run = good;
  run.counts.t[3] = run.counts.t[2];
  expect_names(by_content(run, ok), "counts");

  for (const WindowCrossing bad : {WindowCrossing{1.5, 0, 0, 2}, WindowCrossing{1.5, 0, -1, 0},
                                   WindowCrossing{1.5, 0, 1, 1}, WindowCrossing{1.5, 2, 0, 1}}) {
    run = good;
    run.crossings.push_back(bad);
    expect_names(by_content(run, ok), "crossings");
  }

  p = ok;
  p.dNl = 0;
  expect_names(by_content(good, p), "dNl");
  p = ok;
  p.dNh = -1;
  expect_names(by_content(good, p), "dNh");
  p = ok;
  p.dN = 0;
  expect_names(by_total(good, p), "dN");
  p = ok;
  p.blocks = 1;
  expect_names(by_content(good, p), "blocks");
  p = ok;
  p.min_exposure = -1;
  expect_names(by_content(good, p), "min_exposure");
  expect_names(invalid_argument_of([] { (void)windows_per_compartment(1, true); }), "K");

  // Crossings that do not carry one sample to the next (a lost row): refused when followed.
  run = good;
  run.crossings.erase(run.crossings.begin() + 3);  // the one at t = 2.5
  EXPECT_EQ(by_content(run, ok), "");              // held from the samples, nothing checks it
  p = ok;
  p.content = ContentBetweenSamples::UpdatedByCrossings;
  const std::string lost = by_content(run, p);
  expect_names(lost, "crossings");
  EXPECT_NE(lost.find("t = 2 to 3"), std::string::npos) << lost;
}

TEST(WindowFlux, WindowsPerCompartment) {
  EXPECT_EQ(windows_per_compartment(2, true), (std::vector<int>{2, 2}));
  EXPECT_EQ(windows_per_compartment(3, true), (std::vector<int>{2, 2, 2}));
  EXPECT_EQ(windows_per_compartment(2, false), (std::vector<int>{1, 1}));
  EXPECT_EQ(windows_per_compartment(4, false), (std::vector<int>{1, 2, 2, 1}));
}
