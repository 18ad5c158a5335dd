#include "md/events/EventCalendar.hpp"

#include <algorithm>
#include <cmath>

namespace granclock::md {

void EventCalendar::reset(std::size_t leaves) {
  nodes_.assign(leaves, Node{});
  nb_ = 16;
  while (nb_ < 2 * leaves) nb_ <<= 1;
  ring_.assign(nb_, kNone);
  ring_count_ = 0;
  overflow_ = kNone;
  cur_ = 0;
  window_end_ = static_cast<std::int64_t>(nb_);
  // All keys infinite, linked in index order (the list is scanned only when nothing is finite).
  infinite_ = kNone;
  for (std::size_t i = leaves; i-- > 0;) {
    nodes_[i].next = infinite_;
    if (infinite_ != kNone) nodes_[static_cast<std::size_t>(infinite_)].prev = static_cast<std::int32_t>(i);
    infinite_ = static_cast<std::int32_t>(i);
  }
  min_valid_ = false;
  min_leaf_ = 0;
}

void EventCalendar::tune(double events_per_time) {
  if (!(events_per_time > 0.0) || !std::isfinite(events_per_time)) return;
  width_ = 2.0 / events_per_time;
  inv_width_ = 1.0 / width_;
  rebuild();
}

void EventCalendar::tune_from_keys(double now) {
  double sum = 0.0;
  std::size_t finite = 0;
  for (const Node& node : nodes_) {
    const double t = node.t;
    if (t != kNever) {
      sum += std::max(t - now, 0.0);
      ++finite;
    }
  }
  if (finite > 0 && sum > 0.0) tune(static_cast<double>(finite) * static_cast<double>(finite) / sum);
}

void EventCalendar::shift(double dt) {
  for (Node& node : nodes_) node.t -= dt;
  rebuild();
}

void EventCalendar::rebuild() {
  std::vector<double> keys(nodes_.size());
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = nodes_[i].t;
  reset(keys.size());
  double lo = kNever;
  for (double t : keys) lo = std::min(lo, t);
  cur_ = lo == kNever ? 0 : std::max<std::int64_t>(0, virtual_bucket(lo));
  window_end_ = cur_ + static_cast<std::int64_t>(nb_);
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] != kNever) set(i, keys[i]);
}

void EventCalendar::start_window(std::int64_t first) {
  cur_ = first;
  window_end_ = first + static_cast<std::int64_t>(nb_);
  for (std::int32_t k = overflow_; k != kNone;) {
    const auto leaf = static_cast<std::uint32_t>(k);
    k = nodes_[leaf].next;
    if (virtual_bucket(nodes_[leaf].t) < window_end_) {
      unlink(leaf);
      link(leaf);
    }
  }
}

void EventCalendar::find_min() {
  for (;;) {
    if (ring_count_ == 0) {
      if (overflow_ == kNone) {  // nothing finite: the lowest-index infinite key (or leaf 0)
        std::uint32_t best = 0;
        bool any = false;
        for (std::int32_t k = infinite_; k != kNone; k = nodes_[static_cast<std::uint32_t>(k)].next) {
          if (!any || static_cast<std::uint32_t>(k) < best) {
            best = static_cast<std::uint32_t>(k);
            any = true;
          }
        }
        min_leaf_ = best;
        min_valid_ = false;  // not cached: a finite key set later need not enter the current bucket
        return;
      }
      // Jump the window to the earliest overflow key.
      std::int64_t lo = kFarBucket;
      for (std::int32_t k = overflow_; k != kNone; k = nodes_[static_cast<std::uint32_t>(k)].next)
        lo = std::min(lo, virtual_bucket(nodes_[static_cast<std::uint32_t>(k)].t));
      start_window(lo);
      continue;
    }
    const std::int32_t head = ring_[static_cast<std::size_t>(static_cast<std::uint64_t>(cur_) & (nb_ - 1))];
    if (head != kNone) {
      auto best = static_cast<std::uint32_t>(head);
      for (std::int32_t k = nodes_[best].next; k != kNone; k = nodes_[static_cast<std::uint32_t>(k)].next) {
        const auto leaf = static_cast<std::uint32_t>(k);
        if (nodes_[leaf].t < nodes_[best].t || (nodes_[leaf].t == nodes_[best].t && leaf < best)) best = leaf;
      }
      min_leaf_ = best;
      min_valid_ = true;
      return;
    }
    ++cur_;
    if (cur_ >= window_end_) start_window(cur_);  // one revolution: the ring is empty here
  }
}

bool EventCalendar::consistent() const {
  const std::size_t n = nodes_.size();
  std::vector<char> seen(n, 0);
  auto walk = [&](std::int32_t head, std::int32_t where) {
    std::int32_t prev = kNone;
    for (std::int32_t k = head; k != kNone; k = nodes_[static_cast<std::uint32_t>(k)].next) {
      const auto leaf = static_cast<std::uint32_t>(k);
      if (leaf >= n || seen[leaf] || nodes_[leaf].where != where || nodes_[leaf].prev != prev) return false;
      seen[leaf] = 1;
      if (where == kInfinite ? nodes_[leaf].t != kNever : nodes_[leaf].t == kNever) return false;
      if (where == kOverflow &&
          std::max(cur_, static_cast<std::int64_t>(std::min(nodes_[leaf].t * inv_width_, 4.0e18))) < window_end_)
        return false;  // an overflow key the window has reached
      if (where >= 0) {
        const std::int64_t v = std::max(cur_, static_cast<std::int64_t>(nodes_[leaf].t * inv_width_));
        if (v >= window_end_ || static_cast<std::int32_t>(static_cast<std::uint64_t>(v) & (nb_ - 1)) != where)
          return false;
      }
      prev = k;
    }
    return true;
  };
  for (std::size_t s = 0; s < ring_.size(); ++s)
    if (!walk(ring_[s], static_cast<std::int32_t>(s))) return false;
  if (!walk(overflow_, kOverflow) || !walk(infinite_, kInfinite)) return false;
  if (!std::all_of(seen.begin(), seen.end(), [](char c) { return c != 0; })) return false;
  if (min_valid_) {
    std::uint32_t best = 0;
    for (std::uint32_t i = 1; i < n; ++i)
      if (nodes_[i].t < nodes_[best].t) best = i;
    if (n > 0 && best != min_leaf_ && nodes_[best].t != kNever) return false;
  }
  return true;
}

}  // namespace granclock::md
