#pragma once
// Which compartments share a window. A ring of K (window k joins k and k+1 mod K; for K = 2 the
// pair shares two windows) or a line (K - 1 windows; the end compartments have one window each).
#include <vector>

namespace granclock::flux {

struct Window {
  int a, b;  // 0-based compartments on either side
};

class CompartmentGraph {
 public:
  CompartmentGraph(int K, bool cyclic);
  [[nodiscard]] int K() const { return K_; }
  [[nodiscard]] bool cyclic() const { return cyclic_; }
  [[nodiscard]] const std::vector<Window>& windows() const { return windows_; }
  [[nodiscard]] int windows_of(int k) const { return degree_[k]; }
  // Eigenvalues of the graph Laplacian (degree - adjacency): 2 - 2 cos(2 pi j / K) on the ring,
  // 2 - 2 cos(pi j / K) on the line, j = 0..K-1. The j = 0 mode (0) is total-number conservation.
  [[nodiscard]] std::vector<double> laplacian_eigenvalues() const;

 private:
  int K_;
  bool cyclic_;
  std::vector<Window> windows_;
  std::vector<int> degree_;
};

}  // namespace granclock::flux
