#include "md/events/EventTree.hpp"

namespace granclock::md {

void EventTree::reset(std::size_t leaves) {
  leaves_ = leaves;
  cap_ = 1;
  while (cap_ < leaves) cap_ <<= 1;
  node_t_.assign(2 * cap_, kNever);
  node_i_.assign(2 * cap_, 0);
  for (std::size_t i = 0; i < cap_; ++i) node_i_[cap_ + i] = static_cast<std::uint32_t>(i);
  rebuild();
}

void EventTree::rebuild() {
  for (std::size_t k = cap_ - 1; k >= 1; --k) {
    const std::size_t l = 2 * k;
    const bool left = node_t_[l] < node_t_[l + 1] || (node_t_[l] == node_t_[l + 1] && node_i_[l] < node_i_[l + 1]);
    node_t_[k] = node_t_[left ? l : l + 1];
    node_i_[k] = node_i_[left ? l : l + 1];
  }
}

void EventTree::shift(double dt) {
  for (std::size_t i = 0; i < cap_; ++i) node_t_[cap_ + i] -= dt;
  rebuild();
}

bool EventTree::consistent() const {
  for (std::size_t k = cap_ - 1; k >= 1; --k) {
    const std::size_t l = 2 * k;
    const bool left = node_t_[l] < node_t_[l + 1] || (node_t_[l] == node_t_[l + 1] && node_i_[l] < node_i_[l + 1]);
    const std::size_t w = left ? l : l + 1;
    if (node_t_[k] != node_t_[w] || node_i_[k] != node_i_[w]) return false;
  }
  return true;
}

}  // namespace granclock::md
