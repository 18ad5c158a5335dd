#include "flux/PeriodicOrbit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace granclock::flux {

std::optional<OrbitGuess> guess_periodic_orbit(const AutonomousSystem& sys, const Vec& z_start, double t_transient,
                                               double t_search, double dt) {
  if (dt <= 0 || t_search <= dt) throw std::invalid_argument("guess_periodic_orbit: need 0 < dt < t_search");
  const Vec z = flow(sys, z_start, t_transient, {1e-9, 1e-10});
  const auto path = sample_trajectory(sys, z, t_search, dt, {1e-9, 1e-10});
  const Vec& ref = path.front();
  const Vec f = sys.f(ref);
  if (f.norm() == 0) return std::nullopt;
  const Vec normal = f / f.norm();
  double size = 0;
  for (const auto& p : path) size = std::max(size, (p - ref).norm());
  if (size <= 1e-8 * std::max(1.0, ref.norm())) return std::nullopt;  // settled: an equilibrium
  bool left = false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double d = (path[i] - ref).norm();
    left |= d > 0.5 * size;
    const double s0 = normal.dot(path[i - 1] - ref), s1 = normal.dot(path[i] - ref);
    if (left && s0 < 0 && s1 >= 0 && d < 0.1 * size) {
      const double w = s0 / (s0 - s1);
      return OrbitGuess{path[i - 1] + w * (path[i] - path[i - 1]), (static_cast<double>(i - 1) + w) * dt};
    }
  }
  return std::nullopt;
}

void split_multipliers(const Mat& M, PeriodicOrbit& orbit) {
  const Eigen::EigenSolver<Mat> es(M, false);
  std::vector<std::complex<double>> mu(es.eigenvalues().data(), es.eigenvalues().data() + es.eigenvalues().size());
  const auto trivial =
      std::min_element(mu.begin(), mu.end(), [](auto a, auto b) { return std::abs(a - 1.0) < std::abs(b - 1.0); });
  orbit.trivial_multiplier = *trivial;
  mu.erase(trivial);
  std::sort(mu.begin(), mu.end(), [](auto a, auto b) { return std::abs(a) > std::abs(b); });
  orbit.multipliers = std::move(mu);
}

PeriodicOrbit find_periodic_orbit(const AutonomousSystem& sys, const Vec& z_guess, double T_guess,
                                  const ShootingOptions& opt) {
  if (T_guess <= 0) throw std::invalid_argument("find_periodic_orbit: the period guess must be positive");
  const int n = sys.dim;
  PeriodicOrbit o;
  o.z0 = z_guess;
  o.T = T_guess;
  auto residual_of = [&](const Vec& z, double T) { return (flow(sys, z, T, opt.flow) - z).norm() / z.norm(); };
  for (o.iterations = 0; o.iterations < opt.max_iterations; ++o.iterations) {
    const auto ft = flow_with_tangent(sys, o.z0, o.T, Mat(), opt.flow);
    const Vec r = ft.z - o.z0;
    o.residual = r.norm() / o.z0.norm();
    if (o.residual <= opt.tolerance) {
      o.converged = true;
      split_multipliers(ft.Phi, o);
      return o;
    }
    Mat A = Mat::Zero(n + 1, n + 1);
    A.topLeftCorner(n, n) = ft.Phi - Mat::Identity(n, n);
    A.topRightCorner(n, 1) = sys.f(ft.z);
    A.bottomLeftCorner(1, n) = sys.f(o.z0).transpose();
    Vec rhs = Vec::Zero(n + 1);
    rhs.head(n) = -r;
    const Vec step = A.fullPivLu().solve(rhs);
    // Damped: halve the step while it makes the residual worse (far from the orbit), or while it
    // changes T by more than a factor of two: T -> 0 is a spurious solution (phi_0(z) = z) that a
    // full step can fall into.
    double lambda = 1;
    for (int k = 0; k < 12; ++k, lambda /= 2) {
      const double T_try = o.T + lambda * step(n);
      if (T_try < 0.5 * o.T || T_try > 2 * o.T) continue;
      if (residual_of(o.z0 + lambda * step.head(n), T_try) < o.residual || k == 11) break;
    }
    o.z0 += lambda * step.head(n);
    o.T += lambda * step(n);
    if (o.T <= 0) break;
  }
  const auto ft = flow_with_tangent(sys, o.z0, std::max(o.T, 1e-300), Mat(), opt.flow);
  o.residual = (ft.z - o.z0).norm() / o.z0.norm();
  o.converged = o.residual <= opt.tolerance;
  split_multipliers(ft.Phi, o);
  return o;
}

std::vector<Vec> orbit_path(const AutonomousSystem& sys, const PeriodicOrbit& orbit, int samples) {
  auto path = sample_trajectory(sys, orbit.z0, orbit.T, orbit.T / samples, {1e-11, 1e-12});
  path.resize(std::min<std::size_t>(path.size(), static_cast<std::size_t>(samples)));
  return path;
}

LyapunovSpectrum lyapunov_spectrum(const AutonomousSystem& sys, const Vec& z_start, const LyapunovOptions& opt) {
  if (opt.t_renorm <= 0 || opt.t_total <= 0 || opt.blocks < 2)
    throw std::invalid_argument("lyapunov_spectrum: need t_renorm > 0, t_total > 0 and at least 2 blocks");
  const int n = sys.dim;
  const auto per_block = static_cast<int>(std::max(1.0, std::round(opt.t_total / opt.blocks / opt.t_renorm)));
  Vec z = flow(sys, z_start, opt.t_transient, opt.flow);
  // A generic first frame (fixed, so runs repeat): the identity would keep a column inside an
  // invariant subspace, e.g. a plane the other directions are decoupled from, and miss an exponent.
  Mat A0(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A0(i, j) = std::sin(1.0 + 7.0 * i + 3.0 * j * j) + (i == j ? 2.0 : 0.0);
  Mat Q = Eigen::HouseholderQR<Mat>(A0).householderQ() * Mat::Identity(n, n);
  std::vector<std::vector<double>> block_rates(n);
  const double block_time = per_block * opt.t_renorm;
  // Block -1 is run and dropped: the frame's own relaxation from the identity onto the
  // Lyapunov vectors would otherwise bias the first block by about 1 / t_block.
  for (int b = -1; b < opt.blocks; ++b) {
    std::vector<double> sum(n, 0.0);
    for (int s = 0; s < per_block; ++s) {
      const auto ft = flow_with_tangent(sys, z, opt.t_renorm, Q, opt.flow);
      z = ft.z;
      const Eigen::HouseholderQR<Mat> qr(ft.Phi);
      const Mat R = qr.matrixQR().triangularView<Eigen::Upper>();
      Q = qr.householderQ() * Mat::Identity(n, n);
      for (int i = 0; i < n; ++i) {
        sum[i] += std::log(std::abs(R(i, i)));
        if (R(i, i) < 0) Q.col(i) = -Q.col(i);  // keep the basis' orientation continuous
      }
    }
    if (b >= 0)
      for (int i = 0; i < n; ++i) block_rates[i].push_back(sum[i] / block_time);
  }
  LyapunovSpectrum out;
  out.blocks = opt.blocks;
  out.time = block_time * opt.blocks;
  for (int i = 0; i < n; ++i) {
    const auto& v = block_rates[i];
    double mean = 0, var = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    for (double x : v) var += (x - mean) * (x - mean);
    var /= static_cast<double>(v.size() - 1);
    out.exponents.push_back(mean);
    out.errors.push_back(std::sqrt(var / static_cast<double>(v.size())));
  }
  return out;
}

}  // namespace granclock::flux
