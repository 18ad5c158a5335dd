#pragma once
// A tournament tree (complete binary tree of winners) over a fixed set of leaves, one per sphere
// plus system slots. Updating a leaf is at most log2(leaves) comparisons along one path (it stops
// as soon as a winner is unchanged), the minimum is the root, memory is one flat array of
// 16-byte nodes {time, leaf} with siblings side by side. Ties are broken by the lower leaf index,
// so the event order is a pure function of the event times (determinism).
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
    node_[k].t = t;
    k >>= 1;
    while (k >= 1) {
      const Node& l = node_[2 * k];
      const Node& r = node_[2 * k + 1];
      // The winner's index is computed arithmetically: a data-dependent branch here would be
      // mispredicted half of the time on every level. Leaves are stored in index order, so every
      // leaf under the left child has a lower index than every leaf under the right one: "right
      // only if strictly earlier" is the lower-index tie-break without comparing indices.
      const bool right = r.t < l.t;
      const Node w = node_[2 * k + static_cast<std::size_t>(right)];
      // Unchanged winner: every node above is unchanged too (most updates stop within a few levels).
      if (node_[k].t == w.t && node_[k].leaf == w.leaf) break;
      node_[k] = w;
      k >>= 1;
    }
  }
  [[nodiscard]] std::uint32_t top() const { return node_[1].leaf; }
  [[nodiscard]] double top_time() const { return node_[1].t; }
  [[nodiscard]] double time(std::size_t leaf) const { return node_[cap_ + leaf].t; }
  [[nodiscard]] std::size_t leaves() const { return leaves_; }
  // Subtracts dt from every key and rebuilds the winners (time re-basing).
  void shift(double dt);
  // Every internal node holds the winner of its children (for the invariant checker).
  [[nodiscard]] bool consistent() const;

 private:
  struct alignas(16) Node {
    double t = kNever;
    std::uint32_t leaf = 0;
  };
  [[nodiscard]] static const Node& winner(const Node& l, const Node& r) {
    return r.t < l.t ? r : l;  // ties: the left child, whose leaves have the lower indices
  }
  void rebuild();
  std::size_t leaves_ = 0, cap_ = 1;
  std::vector<Node> node_;
};

}  // namespace granclock::md
