#pragma once
// A tournament tree (complete binary tree of winners) over a fixed set of leaves, one per sphere
// plus system slots. Updating a leaf is log2(leaves) comparisons along one path, the minimum is the
// root, memory is two flat arrays. Ties are broken by the lower leaf index, so the event order is
// a pure function of the event times (determinism).
#include <cstdint>
#include <vector>

#include "md/Kinematics.hpp"

namespace granclock::md {

class EventTree {
 public:
  explicit EventTree(std::size_t leaves = 0) { reset(leaves); }
  void reset(std::size_t leaves);

  void set(std::size_t leaf, double t) {
    std::size_t k = cap_ + leaf;
    node_t_[k] = t;
    k >>= 1;
    while (k >= 1) {
      const std::size_t l = 2 * k;
      const double tl = node_t_[l], tr = node_t_[l + 1];
      const std::uint32_t il = node_i_[l], ir = node_i_[l + 1];
      const bool left = (tl < tr) | ((tl == tr) & (il < ir));  // no short-circuit: selects, not jumps
      const double tw = left ? tl : tr;
      const std::uint32_t iw = left ? il : ir;
      // Unchanged winner: every node above is unchanged too (most updates stop within a few levels).
      if (node_t_[k] == tw && node_i_[k] == iw) break;
      node_t_[k] = tw;
      node_i_[k] = iw;
      k >>= 1;
    }
  }
  [[nodiscard]] std::uint32_t top() const { return node_i_[1]; }
  [[nodiscard]] double top_time() const { return node_t_[1]; }
  [[nodiscard]] double time(std::size_t leaf) const { return node_t_[cap_ + leaf]; }
  [[nodiscard]] std::size_t leaves() const { return leaves_; }
  // Subtracts dt from every key and rebuilds the winners (time re-basing).
  void shift(double dt);
  // Every internal node holds the winner of its children (for the invariant checker).
  [[nodiscard]] bool consistent() const;

 private:
  void rebuild();
  std::size_t leaves_ = 0, cap_ = 1;
  std::vector<double> node_t_;
  std::vector<std::uint32_t> node_i_;
};

}  // namespace granclock::md
