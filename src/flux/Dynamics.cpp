#include "flux/Dynamics.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <memory>

namespace granclock::flux {

namespace odeint = boost::numeric::odeint;
using OdeState = std::vector<double>;

namespace {

// d(full rhs)/d(full state) from the law's per-compartment Jacobians (FluxModel::rhs differentiated).
template <class Law>
Mat full_jacobian(const FluxModel<Law>& model, const State& y) {
  const int K = model.K();
  std::vector<FluxJacobian> G(K);
  for (int k = 0; k < K; ++k) G[k] = model.law().jacobian(y[k], y[K + k]);
  Mat J = Mat::Zero(2 * K, 2 * K);
  for (const auto& w : model.graph().windows()) {
    for (int s = 0; s < 2; ++s) {
      // d F_{k,s} / d N_{k,l} and d F_{k,s} / d N_{k,h}.
      auto dl = [&](int k) { return s == 0 ? G[k].ll : G[k].hl; };
      auto dh = [&](int k) { return s == 0 ? G[k].lh : G[k].hh; };
      const int ra = s * K + w.a, rb = s * K + w.b;
      // net = F_a - F_b leaves a and enters b.
      J(ra, w.a) -= dl(w.a);
      J(ra, K + w.a) -= dh(w.a);
      J(ra, w.b) += dl(w.b);
      J(ra, K + w.b) += dh(w.b);
      J(rb, w.a) += dl(w.a);
      J(rb, K + w.a) += dh(w.a);
      J(rb, w.b) -= dl(w.b);
      J(rb, K + w.b) -= dh(w.b);
    }
  }
  return J;
}

template <class Law>
AutonomousSystem make_reduced(const Law& law, const CompartmentGraph& graph, double n_light, double n_heavy) {
  auto model = std::make_shared<const FluxModel<Law>>(law, graph);
  const int K = graph.K(), n = 2 * (K - 1);
  AutonomousSystem sys;
  sys.dim = n;
  sys.rhs = [model, n_light, n_heavy, K](const Vec& z, Vec& dz) {
    const State y = expand_state(z, n_light, n_heavy);
    thread_local State dy;
    model->rhs(y, dy);
    dz.resize(2 * (K - 1));
    for (int s = 0; s < 2; ++s)
      for (int k = 0; k < K - 1; ++k) dz(s * (K - 1) + k) = dy[s * K + k];
  };
  sys.jacobian = [model, n_light, n_heavy, K, n](const Vec& z, Mat& Jr) {
    const Mat Jf = full_jacobian(*model, expand_state(z, n_light, n_heavy));
    // Jr = P Jf E: rows of the kept compartments; a change of z_{s,k} changes N_{s,k} by +1 and
    // N_{s,K} by -1.
    Jr.resize(n, n);
    for (int r = 0; r < n; ++r) {
      const int rs = r / (K - 1), rk = r % (K - 1);
      for (int c = 0; c < n; ++c) {
        const int cs = c / (K - 1), ck = c % (K - 1);
        Jr(r, c) = Jf(rs * K + rk, cs * K + ck) - Jf(rs * K + rk, cs * K + K - 1);
      }
    }
  };
  return sys;
}

// The system's right-hand side as odeint calls it (on std::vector state), its Eigen buffers kept.
struct PlainRhs {
  const AutonomousSystem& sys;
  Vec zv{sys.dim}, dv{sys.dim};
  void operator()(const OdeState& s, OdeState& ds, double /*t*/) {
    zv = Eigen::Map<const Vec>(s.data(), sys.dim);
    sys.rhs(zv, dv);
    ds.assign(dv.data(), dv.data() + sys.dim);
  }
};

template <class Stepper, class System>
void integrate_to(System&& system, OdeState& x, double T, const FlowTolerance& tol) {
  if (T <= 0) return;
  auto stepper = odeint::make_controlled(tol.atol, tol.rtol, Stepper());
  odeint::integrate_adaptive(stepper, system, x, 0.0, T, T / 64);
}

}  // namespace

AutonomousSystem with_numeric_jacobian(int dim, const std::function<void(const Vec&, Vec&)>& rhs, double h) {
  AutonomousSystem sys;
  sys.dim = dim;
  sys.rhs = rhs;
  sys.jacobian = [rhs, dim, h](const Vec& z, Mat& J) {
    J.resize(dim, dim);
    Vec zp = z, fp(dim), fm(dim);
    for (int j = 0; j < dim; ++j) {
      const double step = h * std::max(1.0, std::abs(z(j)));
      zp(j) = z(j) + step;
      rhs(zp, fp);
      zp(j) = z(j) - step;
      rhs(zp, fm);
      zp(j) = z(j);
      J.col(j) = (fp - fm) / (2 * step);
    }
  };
  return sys;
}

AutonomousSystem reduced_flux_system(const FluxLaw& law, const CompartmentGraph& graph, double n_light,
                                     double n_heavy) {
  return std::visit([&](const auto& one) { return make_reduced(one, graph, n_light, n_heavy); }, law);
}

AutonomousSystem reduced_flux_system(const Config& cfg) {
  return reduced_flux_system(make_flux_law(cfg), CompartmentGraph(cfg.cell.K, cfg.cell.cyclic), cfg.gas.n_light(),
                             cfg.gas.n_heavy());
}

Vec reduce_state(const State& y) {
  const int K = static_cast<int>(y.size() / 2);
  Vec z(2 * (K - 1));
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < K - 1; ++k) z(s * (K - 1) + k) = y[s * K + k];
  return z;
}

State expand_state(const Vec& z, double n_light, double n_heavy) {
  const int K = static_cast<int>(z.size() / 2) + 1;
  State y(2 * K);
  for (int s = 0; s < 2; ++s) {
    double rest = s == 0 ? n_light : n_heavy;
    for (int k = 0; k < K - 1; ++k) {
      y[s * K + k] = z(s * (K - 1) + k);
      rest -= z(s * (K - 1) + k);
    }
    y[s * K + K - 1] = rest;
  }
  return y;
}

Vec homogeneous_reduced_state(const Config& cfg) {
  const int K = cfg.cell.K;
  Vec z(2 * (K - 1));
  for (int k = 0; k < K - 1; ++k) {
    z(k) = cfg.gas.n_light() / double(K);
    z(K - 1 + k) = cfg.gas.n_heavy() / double(K);
  }
  return z;
}

Vec flow(const AutonomousSystem& sys, const Vec& z0, double T, const FlowTolerance& tol) {
  OdeState x(z0.data(), z0.data() + z0.size());
  PlainRhs system{sys};
  integrate_to<odeint::runge_kutta_fehlberg78<OdeState>>(system, x, T, tol);
  return Eigen::Map<const Vec>(x.data(), sys.dim);
}

namespace {

// [z, Q] with dQ/dt = J Q, plus, when `forcing` is given, J's action and the forcing on Q's last column.
OdeState integrate_tangent(const AutonomousSystem& sys, const Vec& z0, double T, const Mat& Q, const FlowTolerance& tol,
                           const std::function<void(const Vec&, Vec&)>* forcing) {
  const int n = sys.dim;
  const int m = static_cast<int>(Q.cols());
  // Augmented state [z, Phi column-major].
  OdeState x(static_cast<std::size_t>(n + n * m));
  Eigen::Map<Vec>(x.data(), n) = z0;
  Eigen::Map<Mat>(x.data() + n, n, m) = Q;
  Vec zv(n), dv(n), b(n);
  Mat J(n, n);
  auto system = [&](const OdeState& s, OdeState& ds, double) {
    zv = Eigen::Map<const Vec>(s.data(), n);
    sys.rhs(zv, dv);
    sys.jacobian(zv, J);
    ds.resize(s.size());
    Eigen::Map<Vec>(ds.data(), n) = dv;
    Eigen::Map<Mat>(ds.data() + n, n, m) = J * Eigen::Map<const Mat>(s.data() + n, n, m);
    if (forcing) {
      (*forcing)(zv, b);
      Eigen::Map<Vec>(ds.data() + n + n * (m - 1), n) += b;
    }
  };
  integrate_to<odeint::runge_kutta_fehlberg78<OdeState>>(system, x, T, tol);
  return x;
}

}  // namespace

FlowWithTangent flow_with_tangent(const AutonomousSystem& sys, const Vec& z0, double T, const Mat& Q0,
                                  const FlowTolerance& tol) {
  const int n = sys.dim;
  const Mat Q = Q0.size() == 0 ? Mat(Mat::Identity(n, n)) : Q0;
  const auto x = integrate_tangent(sys, z0, T, Q, tol, nullptr);
  return {Eigen::Map<const Vec>(x.data(), n), Eigen::Map<const Mat>(x.data() + n, n, Q.cols())};
}

FlowWithSensitivity flow_with_sensitivity(const AutonomousSystem& sys, const Vec& z0, double T,
                                          const std::function<void(const Vec& z, Vec& dfdp)>& dfdp,
                                          const FlowTolerance& tol) {
  const int n = sys.dim;
  Mat Q = Mat::Zero(n, n + 1);
  Q.leftCols(n) = Mat::Identity(n, n);
  const auto x = integrate_tangent(sys, z0, T, Q, tol, &dfdp);
  return {Eigen::Map<const Vec>(x.data(), n), Eigen::Map<const Mat>(x.data() + n, n, n),
          Eigen::Map<const Vec>(x.data() + n + n * n, n)};
}

std::vector<Vec> sample_trajectory(const AutonomousSystem& sys, const Vec& z0, double T, double dt,
                                   const FlowTolerance& tol) {
  OdeState x(z0.data(), z0.data() + z0.size());
  PlainRhs system{sys};
  std::vector<Vec> out;
  auto stepper = odeint::make_dense_output(tol.atol, tol.rtol, odeint::runge_kutta_dopri5<OdeState>());
  odeint::integrate_const(stepper, system, x, 0.0, T, dt, [&](const OdeState& s, double) {
    out.emplace_back(Eigen::Map<const Vec>(s.data(), sys.dim));
  });
  return out;
}

}  // namespace granclock::flux
