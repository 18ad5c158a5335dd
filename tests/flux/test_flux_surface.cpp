// The measured flux surfaces (flux/FluxSurface.hpp) and the law built on them (MeasuredFluxLaw):
// the table's text format, the Poisson fit against known surfaces, the law's Jacobian, and the
// configurations it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "../ScratchDir.hpp"
#include "core/ConfigKeys.hpp"
#include "flux/CompartmentGraph.hpp"
#include "flux/FluxLaws.hpp"
#include "flux/FluxSurface.hpp"

namespace granclock::flux {
namespace {

// A known surface: ln(rate per sphere) of each species, smooth in the content, falling as the
// compartment fills (a cooler gas), the heavy species much more steeply; a polynomial in the fit's
// coordinates sqrt((N + 5) / 1000).
double known_log_rate(int species, double Nl, double Nh, double v) {
  const double x = std::sqrt((Nl + 5) / 1000.0), y = std::sqrt((Nh + 5) / 1000.0);
  return species == 0 ? -4.0 + 2.0 * (v - 0.8) - 2.5 * x - 3.0 * y + 0.6 * x * x + 0.4 * x * y
                      : -3.0 + 4.0 * (v - 0.8) - 4.0 * x - 6.0 * y + 1.0 * x * y + 1.5 * y * y - 0.3 * x * x * y;
}

// Rows on a grid of contents at v' = v; counts the expected ones (exact = true) or Poisson draws.
std::vector<FluxSurfaceRow> synthetic_rows(double v, double t, bool exact, std::mt19937_64& rng) {
  std::vector<FluxSurfaceRow> rows;
  for (int l : {0, 10, 40, 100, 250, 500, 800, 1200})
    for (int h : {0, 5, 20, 60, 150, 300, 600})
      if (l + h >= 1 && l + h <= 1600) {
        FluxSurfaceRow r{v, l, h, t, {}, {30.0, 100.0}, 1000, 0.5};
        for (int s = 0; s < 2; ++s) {
          const double mean = 2 * t * r.count(s) * std::exp(known_log_rate(s, l, h, v));
          r.crossings[s] = exact ? static_cast<std::uint64_t>(std::llround(mean))
                                 : std::poisson_distribution<std::uint64_t>(mean)(rng);
        }
        rows.push_back(r);
      }
  return rows;
}

std::string table_text(const Config& cfg, const std::vector<FluxSurfaceRow>& rows) {
  std::string s = format_flux_surface_header(cfg);
  for (const auto& r : rows) s += format_flux_surface_row(r);
  return s;
}

TEST(FluxSurface, TextRoundTrip) {
  Config cfg;
  std::mt19937_64 rng(1);
  const auto rows = synthetic_rows(0.7, 1000, false, rng);
  const FluxSurfaceTable t = parse_flux_surface(table_text(cfg, rows), "test");
  EXPECT_EQ(t.cell, flux_surface_cell(cfg));
  ASSERT_EQ(t.rows.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(t.rows[i].n_light, rows[i].n_light);
    EXPECT_EQ(t.rows[i].n_heavy, rows[i].n_heavy);
    EXPECT_EQ(t.rows[i].crossings, rows[i].crossings);
    EXPECT_DOUBLE_EQ(t.rows[i].v_prime, 0.7);
  }
  EXPECT_EQ(t.v_primes(), std::vector<double>{0.7});
}

TEST(FluxSurface, ParseErrorsNameTheLine) {
  Config cfg;
  const std::string head = format_flux_surface_header(cfg);
  try {
    (void)parse_flux_surface(head + "0.7,10,0,100,5,x,1,1,1,1\n", "tbl");
    FAIL() << "a bad count was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("tbl, line 14"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)parse_flux_surface(head + "0.7,10,0\n", "tbl"), ConfigError);
  EXPECT_THROW((void)parse_flux_surface("v_prime,n_light\n", "tbl"), ConfigError);
  EXPECT_THROW((void)parse_flux_surface(head.substr(head.find("# cell.Ly")), "tbl"), ConfigError);  // a key missing
}

// With counts equal to their expectation, the fit returns the surface's coefficients.
TEST(FluxSurface, FitRecoversAKnownSurface) {
  std::mt19937_64 rng(2);
  const auto rows = synthetic_rows(0.8, 1e6, true, rng);
  for (int s = 0; s < 2; ++s) {
    const LogRateFit f = fit_log_rate(rows, s, 3);  // the known surface is of degree 3
    for (double l : {20.0, 300.0, 900.0})
      for (double h : {10.0, 200.0, 500.0}) EXPECT_NEAR(f.log_rate(l, h), known_log_rate(s, l, h, 0.8), 2e-3);
  }
}

// With Poisson counts, the deviance of a model that holds is chi-square with dof degrees of
// freedom (mean dof, sd sqrt(2 dof)); a polynomial of too low a degree is far above it.
TEST(FluxSurface, DevianceIsChiSquareWhenTheModelHolds) {
  std::mt19937_64 rng(3);
  const auto rows = synthetic_rows(0.8, 2000, false, rng);
  for (int s = 0; s < 2; ++s) {
    const LogRateFit f = fit_log_rate(rows, s, 3);
    EXPECT_NEAR(f.deviance, f.dof, 4 * std::sqrt(2.0 * f.dof)) << "species " << s;
    const LogRateFit linear = fit_log_rate(rows, s, 1);
    EXPECT_GT(linear.deviance, linear.dof + 6 * std::sqrt(2.0 * linear.dof)) << "species " << s;
  }
}

class MeasuredLaw : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937_64 rng(4);
    auto rows = synthetic_rows(0.6, 1e6, true, rng);
    const auto more = synthetic_rows(1.0, 1e6, true, rng);
    rows.insert(rows.end(), more.begin(), more.end());
    dir_ = test::fresh_scratch_dir("measured_law");
    file_ = dir_ / "surface.csv";
    std::ofstream(file_) << table_text(Config{}, rows);
    cfg_.flux.law = FluxLawKind::Measured;
    cfg_.flux.surface_file = file_.string();
    cfg_.gas.N0 = 1200;
    cfg_.gas.phi_h = 0.25;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_, file_;
  Config cfg_;
};

TEST_F(MeasuredLaw, InterpolatesLnRateLinearlyInVPrime) {
  cfg_.drive.v_prime = 0.8;  // halfway: the mean of the two fits, which is the known surface at 0.8
  const MeasuredFluxLaw law(cfg_);
  EXPECT_DOUBLE_EQ(law.upper_weight(), 0.5);
  const auto F = law.flux(300, 100);
  EXPECT_NEAR(std::log(F.l / 300), known_log_rate(0, 300, 100, 0.8), 3e-3);
  EXPECT_NEAR(std::log(F.h / 100), known_log_rate(1, 300, 100, 0.8), 3e-3);
}

TEST_F(MeasuredLaw, JacobianIsTheDerivativeOfTheFlux) {
  cfg_.drive.v_prime = 0.7;
  const MeasuredFluxLaw law(cfg_);
  for (const auto& [l, h] : {std::pair{50.0, 20.0}, std::pair{600.0, 250.0}, std::pair{900.0, 5.0}}) {
    const FluxJacobian J = law.jacobian(l, h);
    const double d = 1e-3;
    const auto pl = law.flux(l + d, h), ml = law.flux(l - d, h), ph = law.flux(l, h + d), mh = law.flux(l, h - d);
    EXPECT_NEAR(J.ll, (pl.l - ml.l) / (2 * d), 1e-7 * (1 + std::abs(J.ll)));
    EXPECT_NEAR(J.lh, (ph.l - mh.l) / (2 * d), 1e-7 * (1 + std::abs(J.lh)));
    EXPECT_NEAR(J.hl, (pl.h - ml.h) / (2 * d), 1e-7 * (1 + std::abs(J.hl)));
    EXPECT_NEAR(J.hh, (ph.h - mh.h) / (2 * d), 1e-7 * (1 + std::abs(J.hh)));
  }
}

std::string refusal(const Config& cfg) {
  try {
    (void)MeasuredFluxLaw(cfg);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST_F(MeasuredLaw, RefusesWhatTheTableDoesNotCover) {
  Config c = cfg_;
  c.drive.v_prime = 1.1;
  EXPECT_NE(refusal(c).find("'drive.v_prime'"), std::string::npos) << refusal(c);
  EXPECT_NE(refusal(c).find("[0.6, 1]"), std::string::npos) << refusal(c);
  c = cfg_;
  c.cell.window_h = 50;
  EXPECT_NE(refusal(c).find("'cell.window_h'"), std::string::npos) << refusal(c);
  c = cfg_;
  c.gas.N0 = 1500;  // 750 heavy: the table's contents hold 600 at most
  c.gas.phi_h = 0.5;
  EXPECT_NE(refusal(c).find("'gas.N0'"), std::string::npos) << refusal(c);
  c = cfg_;
  c.flux.surface_file = (dir_ / "none.csv").string();
  EXPECT_NE(refusal(c).find("'flux.surface_file'"), std::string::npos) << refusal(c);
}

TEST(CompartmentGraphOfOne, TheFluxModelRefusesIt) {
  try {
    (void)CompartmentGraph(1, true);
    FAIL() << "a ring of one was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'cell.K'"), std::string::npos);
  }
}

}  // namespace
}  // namespace granclock::flux
