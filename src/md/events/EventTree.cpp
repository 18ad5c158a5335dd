#include "md/events/EventTree.hpp"

namespace granclock::md {

void EventTree::reset(std::size_t leaves) {
  leaves_ = leaves;
  cap_ = 1;
  while (cap_ < leaves) cap_ <<= 1;
  node_.assign(2 * cap_, Node{});
  for (std::size_t i = 0; i < cap_; ++i) node_[cap_ + i].leaf = static_cast<std::uint32_t>(i);
  rebuild();
}

void EventTree::rebuild() {
  for (std::size_t k = cap_ - 1; k >= 1; --k) node_[k] = winner(node_[2 * k], node_[2 * k + 1]);
}

void EventTree::shift(double dt) {
  for (std::size_t i = 0; i < cap_; ++i) node_[cap_ + i].t -= dt;
  rebuild();
}

bool EventTree::consistent() const {
  for (std::size_t k = cap_ - 1; k >= 1; --k) {
    const Node& w = winner(node_[2 * k], node_[2 * k + 1]);
    if (node_[k].t != w.t || node_[k].leaf != w.leaf) return false;
  }
  return true;
}

}  // namespace granclock::md
