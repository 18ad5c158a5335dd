#include "analysis/Dissolution.hpp"

#include <cmath>
#include <limits>

namespace granclock::analysis {

std::vector<Dissolution> cluster_dissolutions(const CountSeries& counts, const ClusteringSummary& s) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<Dissolution> out;
  double t_start = s.t_first;  // when the dissolving compartment became the cluster
  for (const Switch& sw : s.switch_list) {
    Dissolution d;
    d.compartment = sw.from;
    d.t_switch = sw.t;
    const auto c = static_cast<std::size_t>(sw.from - 1);
    std::size_t full = counts.size();
    for (std::size_t i = 0; i < counts.size() && counts.t[i] < sw.t; ++i) {
      if (counts.t[i] < t_start) continue;
      if (full == counts.size() || counts.Nl[i][c] + counts.Nh[i][c] > counts.Nl[full][c] + counts.Nh[full][c])
        full = i;
    }
    t_start = sw.t;
    if (full == counts.size()) continue;
    d.t_full = counts.t[full];
    d.light0 = counts.Nl[full][c];
    d.heavy0 = counts.Nh[full][c];
    d.t_light_half = d.t_heavy_half = d.t_half = d.light_gone = d.heavy_gone = kNaN;
    bool half_gone = false;
    for (std::size_t i = full; i < counts.size(); ++i) {
      const double nl = counts.Nl[i][c], nh = counts.Nh[i][c];
      if (std::isnan(d.t_light_half) && nl <= 0.5 * d.light0) d.t_light_half = counts.t[i];
      if (std::isnan(d.t_heavy_half) && nh <= 0.5 * d.heavy0) d.t_heavy_half = counts.t[i];
      if (!half_gone && nl + nh <= 0.5 * (d.light0 + d.heavy0)) {
        half_gone = true;
        d.t_half = counts.t[i];
        d.light_gone = d.light0 - nl;
        d.heavy_gone = d.heavy0 - nh;
      }
      if (half_gone && !std::isnan(d.t_light_half) && !std::isnan(d.t_heavy_half)) break;
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace granclock::analysis
