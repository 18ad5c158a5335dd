#include "flux/Continuation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

namespace granclock::flux {

namespace {

// df/dp at fixed z by central differences in p (f is smooth in p at fixed z).
std::function<Vec(const Vec&)> df_dp(const SystemFamily& family, double p) {
  const double h = 1e-6 * std::max(1.0, std::abs(p));
  auto plus = std::make_shared<AutonomousSystem>(family(p + h));
  auto minus = std::make_shared<AutonomousSystem>(family(p - h));
  return [plus, minus, h](const Vec& z) { return Vec((plus->f(z) - minus->f(z)) / (2 * h)); };
}

// The system at p, rebuilt only when p changes (a family may be costly to build).
class FamilyCache {
 public:
  explicit FamilyCache(const SystemFamily& f) : family_(f) {}
  const AutonomousSystem& at(double p) {
    if (!sys_ || p != p_) {
      sys_ = family_(p);
      p_ = p;
    }
    return *sys_;
  }

 private:
  const SystemFamily& family_;
  std::optional<AutonomousSystem> sys_;
  double p_ = 0;
};

// What the driver needs of a solution set: G(x, p) = 0 with dG/dx, and how to describe a point.
struct ZeroProblem {
  int m = 0;
  // G, and when Gx is given also dG/dx and dG/dp (into Gx and Gp).
  std::function<void(const Vec& x, double p, Vec& G, Mat* Gx, Vec* Gp)> eval;
  std::function<void(BranchPoint&, const Vec& x)> describe;  // spectrum, unstable, T, size
  std::function<void(const Vec& x, double p)> accept;        // e.g. move the Poincaré section
};

struct Solution {
  Vec u;  // (x / x_scale, p)
  Vec tangent;
  int iterations = 0;
};

class ArclengthDriver {
 public:
  ArclengthDriver(const ZeroProblem& pb, const ContinuationOptions& opt) : pb_(pb), opt_(opt) {}

  [[nodiscard]] Vec x_of(const Vec& u) const { return u.head(pb_.m) * opt_.x_scale; }
  [[nodiscard]] static double p_of(const Vec& u) { return u(u.size() - 1); }

  // [dG/dX, dG/dp] at u, scaled: G / x_scale as a function of (X, p).
  Mat jacobian(const Vec& u, Vec& G) const {
    const int m = pb_.m;
    Mat Gx;
    Vec Gp;
    pb_.eval(x_of(u), p_of(u), G, &Gx, &Gp);
    G /= opt_.x_scale;
    Mat A(m, m + 1);
    A.leftCols(m) = Gx;  // d(G / x_scale) / d(x / x_scale) = dG/dx
    A.col(m) = Gp / opt_.x_scale;
    return A;
  }

  // The unit tangent at u, oriented along `previous` (or along +p * direction for the first).
  [[nodiscard]] Vec tangent(const Mat& A, const Vec& previous) const {
    const int m = pb_.m;
    Mat B(m + 1, m + 1);
    B.topRows(m) = A;
    B.row(m) = previous.transpose();
    Vec rhs = Vec::Zero(m + 1);
    rhs(m) = 1;
    Vec t = B.fullPivLu().solve(rhs);
    t.normalize();
    if (t.dot(previous) < 0) t = -t;
    return t;
  }

  // Predictor-corrector from `from` with step ds; empty if Newton fails.
  [[nodiscard]] std::optional<Solution> step(const Solution& from, double ds) const {
    const int m = pb_.m;
    const Vec pred = from.u + ds * from.tangent;
    Vec u = pred, G;
    for (int it = 1; it <= 15; ++it) {
      const Mat A = jacobian(u, G);
      // Converged when the residual is at the tolerance after a correction: near a homoclinic or
      // SNIC end the corrections themselves stall at the flow's accuracy times a large sensitivity.
      if (it > 1 && G.lpNorm<Eigen::Infinity>() < opt_.tolerance) return Solution{u, tangent(A, from.tangent), it};
      Mat B(m + 1, m + 1);
      B.topRows(m) = A;
      B.row(m) = from.tangent.transpose();
      Vec rhs(m + 1);
      rhs.head(m) = -G;
      rhs(m) = -from.tangent.dot(u - pred);
      const Vec du = B.fullPivLu().solve(rhs);
      if (!du.allFinite()) return std::nullopt;
      u += du;
      if (du.lpNorm<Eigen::Infinity>() < opt_.tolerance && G.lpNorm<Eigen::Infinity>() < 1e3 * opt_.tolerance) {
        Vec G2;
        const Mat A2 = jacobian(u, G2);
        return Solution{u, tangent(A2, from.tangent), it};
      }
      // A correction larger than the step means the predictor was off the branch's basin: take a
      // smaller step rather than follow Newton somewhere else (or into states the model cannot hold).
      if ((u - pred).norm() > 2 * std::abs(ds)) return std::nullopt;
    }
    return std::nullopt;
  }

  [[nodiscard]] BranchPoint describe(const Solution& s) const {
    BranchPoint b;
    b.p = p_of(s.u);
    b.x = x_of(s.u);
    b.dp_ds = s.tangent(pb_.m);
    pb_.describe(b, b.x);
    return b;
  }

  void accept(const Solution& s) const { pb_.accept(x_of(s.u), p_of(s.u)); }

 private:
  const ZeroProblem& pb_;
  const ContinuationOptions& opt_;
};

std::complex<double> critical_of(const BranchPoint& b, bool cycles) {
  if (b.spectrum.empty()) return {};
  return *std::min_element(b.spectrum.begin(), b.spectrum.end(), [&](auto a, auto c) {
    return cycles ? std::abs(std::abs(a) - 1) < std::abs(std::abs(c) - 1) : std::abs(a.real()) < std::abs(c.real());
  });
}

std::string event_kind(bool fold, std::complex<double> critical, bool cycles) {
  if (fold) return "fold";
  const bool complex = std::abs(critical.imag()) > 1e-6 * std::abs(critical);
  if (!cycles) return complex ? "Hopf" : "branch point";
  if (complex) return "torus";
  return critical.real() < 0 ? "period doubling" : "branch point of cycles";
}

Branch run_branch(const ZeroProblem& pb, const Vec& x0, double p0, int direction, const ContinuationOptions& opt,
                  bool cycles, const ContinuationProgress& progress) {
  ArclengthDriver drv(pb, opt);
  const int m = pb.m;
  Solution cur;
  cur.u = Vec(m + 1);
  cur.u.head(m) = x0 / opt.x_scale;
  cur.u(m) = p0;
  Vec G;
  Vec start_dir = Vec::Zero(m + 1);
  start_dir(m) = direction >= 0 ? 1 : -1;
  cur.tangent = drv.tangent(drv.jacobian(cur.u, G), start_dir);
  Branch br;
  br.points.push_back(drv.describe(cur));
  drv.accept(cur);
  double ds = opt.ds;
  while (true) {
    if (static_cast<int>(br.points.size()) >= opt.max_points) {
      br.end = "max_points";
      break;
    }
    auto next = drv.step(cur, ds);
    if (!next) {
      ds /= 2;
      if (ds < opt.ds_min) {
        br.end = "step";
        break;
      }
      continue;
    }
    BranchPoint bp = drv.describe(*next);
    const BranchPoint& prev = br.points.back();
    const bool fold = (bp.dp_ds > 0) != (prev.dp_ds > 0);
    if (fold || bp.unstable != prev.unstable) {
      // Bisect on the step: the event lies between lo (like prev) and hi (like bp).
      double lo = 0, hi = ds;
      BranchPoint at = bp;
      for (int k = 0; k < 24; ++k) {
        const double mid = (lo + hi) / 2;
        const auto s = drv.step(cur, mid);
        if (!s) break;
        const BranchPoint q = drv.describe(*s);
        const bool like_prev = fold ? (q.dp_ds > 0) == (prev.dp_ds > 0) : q.unstable == prev.unstable;
        (like_prev ? lo : hi) = mid;
        if (!like_prev) at = q;
      }
      const auto crit = critical_of(at, cycles);
      br.events.push_back({event_kind(fold, crit, cycles), at, crit, br.points.size()});
    }
    cur = *next;
    drv.accept(cur);
    br.points.push_back(bp);
    if (progress) progress(bp);
    if (next->iterations <= 4) ds = std::min(ds * 1.5, opt.ds_max);
    if (!br.events.empty() && opt.points_after_event >= 0 &&
        br.points.size() >= br.events.front().index + static_cast<std::size_t>(opt.points_after_event)) {
      br.end = "after_event";
      break;
    }
    if (bp.p > opt.p_max || bp.p < opt.p_min) {
      br.end = bp.p > opt.p_max ? "p_max" : "p_min";
      break;
    }
    if (cycles && bp.T > opt.period_max) {
      br.end = "period_max";
      break;
    }
    if (cycles && bp.size < opt.size_min) {
      br.end = "size_min";
      break;
    }
  }
  return br;
}

}  // namespace

Vec find_equilibrium(const AutonomousSystem& sys, const Vec& z, double tolerance, int max_iterations) {
  Vec x = z;
  for (int it = 0; it < max_iterations; ++it) {
    const Vec f = sys.f(x);
    const Vec dx = sys.J(x).fullPivLu().solve(-f);
    x += dx;
    if (!x.allFinite()) break;
    if (dx.norm() <= tolerance * std::max(1.0, x.norm())) return x;
  }
  throw std::runtime_error("find_equilibrium: Newton did not converge");
}

Branch continue_equilibria(const SystemFamily& family, double p0, const Vec& z0, int direction,
                           const ContinuationOptions& opt, const ContinuationProgress& progress) {
  auto cache = std::make_shared<FamilyCache>(family);
  ZeroProblem pb;
  pb.m = static_cast<int>(z0.size());
  pb.eval = [cache, &family](const Vec& x, double p, Vec& G, Mat* Gx, Vec* Gp) {
    const auto& sys = cache->at(p);
    G = sys.f(x);
    if (Gx) {
      *Gx = sys.J(x);
      *Gp = df_dp(family, p)(x);
    }
  };
  pb.describe = [cache](BranchPoint& b, const Vec& x) {
    const Eigen::EigenSolver<Mat> es(cache->at(b.p).J(x), false);
    for (int i = 0; i < es.eigenvalues().size(); ++i) {
      b.spectrum.push_back(es.eigenvalues()(i));
      b.unstable += es.eigenvalues()(i).real() > 0 ? 1 : 0;
    }
  };
  pb.accept = [](const Vec&, double) {};
  return run_branch(pb, find_equilibrium(family(p0), z0), p0, direction, opt, false, progress);
}

Branch continue_cycles(const SystemFamily& family, double p0, const PeriodicOrbit& orbit, int direction,
                       const ContinuationOptions& opt, const ContinuationProgress& progress) {
  auto cache = std::make_shared<FamilyCache>(family);
  const int n = static_cast<int>(orbit.z0.size());
  // The section: through the last accepted orbit's z0, normal to its flow there.
  auto ref = std::make_shared<std::pair<Vec, Vec>>(orbit.z0, family(p0).f(orbit.z0));
  // The period enters as x(n) = x_scale ln T: near a homoclinic or SNIC end T grows without bound
  // while z barely moves, and in ln T the step still measures progress along the branch.
  const double scale = opt.x_scale;
  auto period_of = [scale, n](const Vec& x) { return std::exp(x(n) / scale); };
  ZeroProblem pb;
  pb.m = n + 1;
  const FlowTolerance tol = opt.flow;
  pb.eval = [cache, ref, n, tol, period_of, scale, &family](const Vec& x, double p, Vec& G, Mat* Gx, Vec* Gp) {
    const auto& sys = cache->at(p);
    const Vec z = x.head(n);
    const double T = period_of(x);
    G.resize(n + 1);
    if (Gx) {
      const auto dfdp = df_dp(family, p);
      const auto ft = flow_with_sensitivity(
          sys, z, T, [&](const Vec& y, Vec& out) { out = dfdp(y); }, tol);
      G.head(n) = ft.z - z;
      *Gp = Vec::Zero(n + 1);
      Gp->head(n) = ft.dz_dp;  // the section does not move with p
      Gx->setZero(n + 1, n + 1);
      Gx->topLeftCorner(n, n) = ft.Phi - Mat::Identity(n, n);
      Gx->topRightCorner(n, 1) = sys.f(ft.z) * (T / scale);  // d/dx(n) = (T / x_scale) d/dT
      Gx->bottomLeftCorner(1, n) = ref->second.transpose();
    } else {
      G.head(n) = flow(sys, z, T, tol) - z;
    }
    G(n) = ref->second.dot(z - ref->first);
  };
  pb.describe = [cache, n, tol, scale, period_of](BranchPoint& b, const Vec& x) {
    const auto& sys = cache->at(b.p);
    PeriodicOrbit o;
    o.z0 = x.head(n);
    o.T = period_of(x);
    split_multipliers(flow_with_tangent(sys, o.z0, o.T, Mat(), tol).Phi, o);
    b.T = o.T;
    b.x = o.z0;
    b.spectrum = o.multipliers;
    for (const auto& mu : o.multipliers) b.unstable += std::abs(mu) > 1 ? 1 : 0;
    const auto path = orbit_path(sys, o, 200);
    double size = 0;
    for (int i = 0; i < n; ++i) {
      double lo = path.front()(i), hi = lo;
      for (const auto& q : path) {
        lo = std::min(lo, q(i));
        hi = std::max(hi, q(i));
      }
      size = std::max(size, (hi - lo) / scale);
    }
    b.size = size;
  };
  pb.accept = [cache, ref, n](const Vec& x, double p) { *ref = {x.head(n), cache->at(p).f(x.head(n))}; };
  Vec x0(n + 1);
  x0.head(n) = orbit.z0;
  x0(n) = scale * std::log(orbit.T);
  return run_branch(pb, x0, p0, direction, opt, true, progress);
}

PeriodDivergence fit_period_divergence(const std::vector<BranchPoint>& tail) {
  PeriodDivergence out;
  if (tail.size() < 4) return out;
  const double p_last = tail.back().p, p_first = tail.front().p;
  const double side = p_last > p_first ? 1 : -1;  // p_c lies beyond the last point
  const double span = std::abs(p_last - p_first);
  // For each law g(d), d = |p - p_c|: T = a + b g(d) by least squares; p_c by a scan over distances.
  auto fit = [&](auto g, double& best_pc, double& best_rms) {
    best_rms = std::numeric_limits<double>::infinity();
    for (int e = -400; e <= 100; ++e) {
      const double pc = p_last + side * span * std::pow(10.0, e / 50.0);
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      const auto nn = static_cast<double>(tail.size());
      for (const auto& b : tail) {
        const double x = g(std::abs(b.p - pc));
        sx += x;
        sy += b.T;
        sxx += x * x;
        sxy += x * b.T;
      }
      const double det = nn * sxx - sx * sx;
      if (det == 0) continue;
      const double bb = (nn * sxy - sx * sy) / det, aa = (sy - bb * sx) / nn;
      double ss = 0;
      for (const auto& b : tail) ss += std::pow(aa + bb * g(std::abs(b.p - pc)) - b.T, 2);
      const double rms = std::sqrt(ss / nn);
      if (rms < best_rms) {
        best_rms = rms;
        best_pc = pc;
      }
    }
  };
  fit([](double d) { return -std::log(d); }, out.p_c_log, out.rms_log);
  fit([](double d) { return 1 / std::sqrt(d); }, out.p_c_sqrt, out.rms_sqrt);
  return out;
}

}  // namespace granclock::flux
