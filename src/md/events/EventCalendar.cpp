#include "md/events/EventCalendar.hpp"

#include <algorithm>
#include <cmath>

namespace granclock::md {

void EventCalendar::reset(std::size_t leaves) {
  leaves_ = leaves;
  nb_ = 16;
  while (nb_ < leaves) nb_ <<= 1;
  times_.assign(leaves, kNever);
  links_.assign(leaves + kRing + nb_, Link{});
  for (std::size_t l = 0; l < kRing + nb_; ++l) {  // every list empty: its sentinel points at itself
    const auto h = static_cast<std::int32_t>(leaves + l);
    links_[leaves + l].prev = links_[leaves + l].next = h;
  }
  ring_count_ = 0;
  cur_ = 0;
  window_end_ = static_cast<std::int64_t>(nb_);
  min_valid_ = false;
  min_leaf_ = 0;
  // All keys infinite, linked in index order (the list is scanned only when nothing is finite).
  for (std::size_t i = leaves; i-- > 0;) link(static_cast<std::uint32_t>(i));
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
  for (std::size_t i = 0; i < leaves_; ++i) {
    const double t = times_[i];
    if (t != kNever) {
      sum += std::max(t - now, 0.0);
      ++finite;
    }
  }
  if (finite > 0 && sum > 0.0) tune(static_cast<double>(finite) * static_cast<double>(finite) / sum);
}

void EventCalendar::shift(double dt) {
  for (std::size_t i = 0; i < leaves_; ++i) times_[i] -= dt;
  rebuild();
}

void EventCalendar::rebuild() {
  std::vector<double> keys(leaves_);
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = times_[i];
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
  const std::uint32_t end = sentinel(kOverflow);
  for (auto k = static_cast<std::uint32_t>(links_[end].next); k != end;) {
    const std::uint32_t leaf = k;
    k = static_cast<std::uint32_t>(links_[leaf].next);
    if (virtual_bucket(times_[leaf]) < window_end_) {  // now in the window: into the ring
      detach(leaf);
      link(leaf);
    }
  }
}

void EventCalendar::find_min() {
  for (;;) {
    if (ring_count_ == 0) {
      const std::uint32_t overflow = sentinel(kOverflow), infinite = sentinel(kInfinite);
      if (static_cast<std::uint32_t>(links_[overflow].next) == overflow) {
        // Nothing finite: the lowest-index infinite key (or leaf 0).
        std::uint32_t best = 0;
        bool any = false;
        for (auto k = static_cast<std::uint32_t>(links_[infinite].next); k != infinite;
             k = static_cast<std::uint32_t>(links_[k].next)) {
          if (!any || k < best) {
            best = k;
            any = true;
          }
        }
        min_leaf_ = best;
        min_valid_ = false;  // not cached: a finite key set later need not enter the current bucket
        return;
      }
      // Jump the window to the earliest overflow key.
      std::int64_t lo = kFarBucket;
      for (auto k = static_cast<std::uint32_t>(links_[overflow].next); k != overflow;
           k = static_cast<std::uint32_t>(links_[k].next))
        lo = std::min(lo, virtual_bucket(times_[k]));
      start_window(lo);
      continue;
    }
    const std::uint32_t head =
        sentinel(kRing + static_cast<std::int32_t>(static_cast<std::uint64_t>(cur_) & (nb_ - 1)));
    auto best = static_cast<std::uint32_t>(links_[head].next);
    if (best != head) {
      for (auto k = static_cast<std::uint32_t>(links_[best].next); k != head;
           k = static_cast<std::uint32_t>(links_[k].next)) {
        if (times_[k] < times_[best] || (times_[k] == times_[best] && k < best)) best = k;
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
  const std::size_t n = leaves_;
  std::vector<char> seen(n, 0);
  std::size_t in_ring = 0;
  auto walk = [&](std::int32_t list) {
    const std::uint32_t head = sentinel(list);
    std::uint32_t prev = head;
    for (auto k = static_cast<std::uint32_t>(links_[head].next); k != head;
         k = static_cast<std::uint32_t>(links_[k].next)) {
      const std::uint32_t leaf = k;
      if (leaf >= n || seen[leaf] || static_cast<std::uint32_t>(links_[leaf].prev) != prev) return false;
      seen[leaf] = 1;
      in_ring += list >= kRing ? 1 : 0;
      if (list == kInfinite ? times_[leaf] != kNever : times_[leaf] == kNever) return false;
      if (list == kOverflow &&
          std::max(cur_, static_cast<std::int64_t>(std::min(times_[leaf] * inv_width_, 4.0e18))) < window_end_)
        return false;  // an overflow key the window has reached
      if (list >= kRing) {
        const std::int64_t v = std::max(cur_, static_cast<std::int64_t>(times_[leaf] * inv_width_));
        if (v >= window_end_ || kRing + static_cast<std::int32_t>(static_cast<std::uint64_t>(v) & (nb_ - 1)) != list)
          return false;
      }
      prev = k;
    }
    return static_cast<std::uint32_t>(links_[head].prev) == prev;  // the circle closes
  };
  for (std::size_t list = 0; list < kRing + nb_; ++list)
    if (!walk(static_cast<std::int32_t>(list))) return false;
  if (!std::all_of(seen.begin(), seen.end(), [](char c) { return c != 0; }) || in_ring != ring_count_) return false;
  if (min_valid_) {
    std::uint32_t best = 0;
    for (std::uint32_t i = 1; i < n; ++i)
      if (times_[i] < times_[best]) best = i;
    if (n > 0 && best != min_leaf_ && times_[best] != kNever) return false;
  }
  return true;
}

}  // namespace granclock::md
