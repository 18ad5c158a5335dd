#include "md/FluxProbe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "md/MdSystem.hpp"
#include "md/Simulation.hpp"

namespace granclock::md {

namespace {
constexpr double kPollInterval = 10.0;  // simulated time between stop() polls and temperature samples
}

Config flux_probe_config(const Config& cell, const FluxProbeSpec& spec) {
  if (spec.n_light < 0 || spec.n_heavy < 0 || spec.n_light + spec.n_heavy < 1)
    throw std::invalid_argument("flux probe: the content needs at least one sphere and no negative count");
  if (!(spec.t_warm >= 0) || !(spec.t_measure > 0) || spec.blocks < 1)
    throw std::invalid_argument("flux probe: the warm-up must be >= 0, the measurement > 0, and one block at least");
  Config c = cell;
  c.md.geometry = MdGeometry::Cell;
  c.cell.K = 1;
  c.cell.cyclic = true;
  c.gas.N0 = spec.n_light + spec.n_heavy;
  c.gas.phi_h = static_cast<double>(spec.n_heavy) / c.gas.N0;  // round(phi_h N0) = n_heavy exactly
  return c;
}

FluxProbeResult probe_window_flux(const Config& cell, const FluxProbeSpec& spec, const std::function<bool()>& stop) {
  const Config cfg = flux_probe_config(cell, spec);
  Simulation sim(make_setup(cfg), initial_state(cfg));
  FluxProbeResult r;
  bool counting = false;
  double t0 = 0;
  r.block_crossings.assign(static_cast<std::size_t>(spec.blocks), {});
  const double block = spec.t_measure / spec.blocks;
  sim.set_crossing_observer([&](const Crossing& x) {
    if (!counting) return;
    ++r.crossings[x.species];
    const auto b = std::min(static_cast<std::size_t>((x.t - t0) / block), r.block_crossings.size() - 1);
    ++r.block_crossings[b][x.species];
  });
  auto run_to = [&](double t_end, const std::function<void()>& each) {
    while (sim.time() < t_end) {
      if (stop && stop()) return false;
      sim.run_until(std::min(t_end, sim.time() + kPollInterval));
      if (each) each();
    }
    return true;
  };
  if (!run_to(spec.t_warm, {})) return r;
  counting = true;
  std::array<double, 2> twoE{}, n{};
  const std::uint64_t events_before = sim.events_processed();
  t0 = sim.time();
  const bool done = run_to(t0 + spec.t_measure, [&] {
    for (std::uint32_t i = 0; i < sim.size(); ++i) {
      const Kinematics k = sim.state(i);
      twoE[sim.species(i)] += sim.mass(i) * (k.vx * k.vx + k.vy * k.vy + k.vz * k.vz);
      n[sim.species(i)] += 1;
    }
  });
  if (!done) return FluxProbeResult{};
  r.complete = true;
  r.t_measured = sim.time() - t0;
  r.events = sim.events_processed() - events_before;
  for (int s = 0; s < 2; ++s)
    r.temperature[s] = n[s] > 0 ? twoE[s] / (3.0 * n[s]) : std::numeric_limits<double>::quiet_NaN();
  return r;
}

}  // namespace granclock::md
