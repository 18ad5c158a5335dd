#include "flux/Stability.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flux/FluxRun.hpp"

namespace granclock::flux {

namespace {

State homogeneous_state(const Config& cfg) {
  const int K = cfg.cell.K;
  State y(2 * K);
  for (int k = 0; k < K; ++k) {
    y[k] = cfg.gas.n_light() / double(K);
    y[K + k] = cfg.gas.n_heavy() / double(K);
  }
  return y;
}

std::pair<std::complex<double>, std::complex<double>> eigen2x2(const FluxJacobian& G) {
  const double tr = G.ll + G.hh, det = G.ll * G.hh - G.lh * G.hl;
  const std::complex<double> d = std::sqrt(std::complex<double>(tr * tr / 4 - det));
  return {tr / 2 + d, tr / 2 - d};
}

}  // namespace

StabilityReport homogeneous_stability(const Config& cfg) {
  const int K = cfg.cell.K;
  const State y = homogeneous_state(cfg);
  StabilityReport r{};
  r.Nl = y[0];
  r.Nh = y[K];
  std::visit(
      [&](const auto& law) {
        r.T = law.temperature(r.Nl, r.Nh);
        r.G = law.jacobian(r.Nl, r.Nh);
      },
      make_flux_law(cfg));
  const auto [mu1, mu2] = eigen2x2(r.G);
  const auto lambdas = CompartmentGraph(K, cfg.cell.cyclic).laplacian_eigenvalues();
  r.growth_rate = -std::numeric_limits<double>::infinity();
  for (int j = 1; j < K; ++j) {
    for (auto mu : {mu1, mu2}) {
      StabilityMode m{j, lambdas[j], -lambdas[j] * mu};
      r.modes.push_back(m);
      if (m.eigenvalue.real() > r.growth_rate) {
        r.growth_rate = m.eigenvalue.real();
        r.oscillatory = std::abs(m.eigenvalue.imag()) > 1e-14 * std::abs(m.eigenvalue);
        r.onset_period = r.oscillatory ? 2 * std::numbers::pi / std::abs(m.eigenvalue.imag()) : 0.0;
      }
    }
  }
  r.prediction = r.growth_rate <= 0 ? "stable" : (r.oscillatory ? "oscillation" : "clustering");
  return r;
}

std::vector<double> numeric_jacobian(const Config& cfg, const State& y, double rel_step) {
  const std::size_t n = y.size();
  std::vector<double> J(n * n);
  std::visit(
      [&](const auto& law) {
        FluxModel model(law, CompartmentGraph(cfg.cell.K, cfg.cell.cyclic));
        State yp, ym, fp, fm;
        for (std::size_t c = 0; c < n; ++c) {
          const double h = rel_step * std::max(1.0, std::abs(y[c]));
          yp = y;
          ym = y;
          yp[c] += h;
          ym[c] -= h;
          model.rhs(yp, fp);
          model.rhs(ym, fm);
          for (std::size_t r = 0; r < n; ++r) J[r * n + c] = (fp[r] - fm[r]) / (2 * h);
        }
      },
      make_flux_law(cfg));
  return J;
}

std::vector<double> solve_linear(std::vector<double> A, std::vector<double> b) {
  const std::size_t n = b.size();
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t piv = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (std::abs(A[r * n + c]) > std::abs(A[piv * n + c])) piv = r;
    if (A[piv * n + c] == 0.0) throw std::runtime_error("solve_linear: singular matrix");
    if (piv != c) {
      for (std::size_t k = 0; k < n; ++k) std::swap(A[c * n + k], A[piv * n + k]);
      std::swap(b[c], b[piv]);
    }
    for (std::size_t r = c + 1; r < n; ++r) {
      const double f = A[r * n + c] / A[c * n + c];
      for (std::size_t k = c; k < n; ++k) A[r * n + k] -= f * A[c * n + k];
      b[r] -= f * b[c];
    }
  }
  std::vector<double> x(n);
  for (std::size_t i = n; i-- > 0;) {
    double s = b[i];
    for (std::size_t k = i + 1; k < n; ++k) s -= A[i * n + k] * x[k];
    x[i] = s / A[i * n + i];
  }
  return x;
}

std::vector<double> linear_noise_covariance(const Config& cfg) {
  const int K = cfg.cell.K;
  const State y = homogeneous_state(cfg);
  const auto Jf = numeric_jacobian(cfg, y);
  const std::size_t nf = 2 * K, m = 2 * (K - 1);
  // Reduced index r -> full index; the last compartment of each species is total minus the rest.
  auto full = [K](std::size_t r) { return static_cast<std::size_t>(r < std::size_t(K - 1) ? r : r + 1); };
  auto last_of = [K](std::size_t r) { return static_cast<std::size_t>(r < std::size_t(K - 1) ? K - 1 : 2 * K - 1); };
  std::vector<double> J(m * m), D(nf * nf, 0.0);
  for (std::size_t r = 0; r < m; ++r)
    for (std::size_t c = 0; c < m; ++c) J[r * m + c] = Jf[full(r) * nf + full(c)] - Jf[full(r) * nf + last_of(c)];
  // Diffusion: each directed flux F through a window carries variance K^2 F dt.
  std::vector<SpeciesPair> F;
  std::visit(
      [&](const auto& law) {
        FluxModel model(law, CompartmentGraph(K, cfg.cell.cyclic));
        model.fluxes(y, F);
        const double K2 = cfg.flux.noise_K * cfg.flux.noise_K;
        for (const auto& w : model.graph().windows()) {
          for (int sp = 0; sp < 2; ++sp) {
            const double q = K2 * (sp == 0 ? F[w.a].l + F[w.b].l : F[w.a].h + F[w.b].h);
            const std::size_t a = sp * K + w.a, b = sp * K + w.b;
            D[a * nf + a] += q;
            D[b * nf + b] += q;
            D[a * nf + b] -= q;
            D[b * nf + a] -= q;
          }
        }
      },
      make_flux_law(cfg));
  // (I (x) J + J (x) I) vec(C) = -vec(D), vec row-major: C[i][k] at i*m + k.
  std::vector<double> A(m * m * m * m, 0.0), rhs(m * m);
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t row = i * m + k;
      rhs[row] = -D[full(i) * nf + full(k)];
      for (std::size_t l = 0; l < m; ++l) {
        A[row * m * m + l * m + k] += J[i * m + l];  // (J C)_{ik}
        A[row * m * m + i * m + l] += J[k * m + l];  // (C J^T)_{ik}
      }
    }
  }
  return solve_linear(std::move(A), std::move(rhs));
}

SaddleNode eggers_one_cluster_saddle_node(int K) {
  auto B_of = [K](double n1) {
    const double n2 = (1 - n1) / (K - 1);
    return 2 * std::log(n1 / n2) / (n1 * n1 - n2 * n2);
  };
  // B(n1) on the one-cluster branch is unimodal on (1/K, 1): golden-section search for its minimum.
  double a = 1.0 / K + 1e-9, b = 1.0 - 1e-9;
  const double phi = (std::sqrt(5.0) - 1) / 2;
  double c = b - phi * (b - a), d = a + phi * (b - a);
  for (int it = 0; it < 200 && b - a > 1e-14; ++it) {
    if (B_of(c) < B_of(d)) {
      b = d;
    } else {
      a = c;
    }
    c = b - phi * (b - a);
    d = a + phi * (b - a);
  }
  const double n1 = 0.5 * (a + b);
  return {B_of(n1), n1, (1 - n1) / (K - 1)};
}

}  // namespace granclock::flux
