#pragma once
// The flux model (paper Eq. 1, docs/MODEL.md §5) for any compartment graph and any flux law:
// dN_{i,s}/dt = sum over the windows of s of [F_i(neighbour) - F_i(s)].
// State layout: y = [N_l,1 .. N_l,K, N_h,1 .. N_h,K].
#include <vector>

#include "flux/CompartmentGraph.hpp"
#include "flux/FluxLaws.hpp"

namespace granclock::flux {

using State = std::vector<double>;

template <class Law>
class FluxModel {
 public:
  FluxModel(Law law, CompartmentGraph graph) : law_(std::move(law)), graph_(std::move(graph)) {}

  [[nodiscard]] int K() const { return graph_.K(); }
  [[nodiscard]] const Law& law() const { return law_; }
  [[nodiscard]] const CompartmentGraph& graph() const { return graph_; }

  // Flux through one window out of each compartment, per species.
  void fluxes(const State& y, std::vector<SpeciesPair>& F) const {
    const int K = graph_.K();
    F.resize(K);
    for (int k = 0; k < K; ++k) F[k] = law_.flux(y[k], y[K + k]);
  }

  void rhs(const State& y, State& dydt) const {
    const int K = graph_.K();
    fluxes(y, scratch_);
    dydt.assign(2 * K, 0.0);
    for (const auto& w : graph_.windows()) {
      // Antisymmetric per window: totals are conserved by construction.
      const double net_l = scratch_[w.a].l - scratch_[w.b].l;
      const double net_h = scratch_[w.a].h - scratch_[w.b].h;
      dydt[w.a] -= net_l;
      dydt[w.b] += net_l;
      dydt[K + w.a] -= net_h;
      dydt[K + w.b] += net_h;
    }
  }

  [[nodiscard]] std::vector<double> temperatures(const State& y) const {
    const int K = graph_.K();
    std::vector<double> T(K);
    for (int k = 0; k < K; ++k)
      T[k] = (y[k] + y[K + k] > 0) ? law_.temperature(y[k], y[K + k]) : std::numeric_limits<double>::quiet_NaN();
    return T;
  }

 private:
  Law law_;
  CompartmentGraph graph_;
  mutable std::vector<SpeciesPair> scratch_;
};

}  // namespace granclock::flux
