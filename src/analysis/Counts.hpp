#pragma once
// The time series every model writes (counts.csv) and every analysis reads: per sample, the
// number of light and heavy spheres and the granular temperature in each compartment.
#include <cstddef>
#include <vector>

namespace granclock {

struct CountSeries {
  int K = 0;
  std::vector<double> t;
  std::vector<std::vector<double>> Nl, Nh, T;  // [sample][compartment]; T may be NaN (undefined)

  [[nodiscard]] std::size_t size() const { return t.size(); }
  void push(double time, std::vector<double> nl, std::vector<double> nh, std::vector<double> temp) {
    t.push_back(time);
    Nl.push_back(std::move(nl));
    Nh.push_back(std::move(nh));
    T.push_back(std::move(temp));
  }
  [[nodiscard]] double total(std::size_t i) const {
    double s = 0;
    for (int k = 0; k < K; ++k) s += Nl[i][k] + Nh[i][k];
    return s;
  }
};

}  // namespace granclock
