#pragma once
// The engine's event queue: a calendar (bucket) queue after Paul (J. Comput. Phys. 221, 615, 2007),
// for one key per leaf (one pending event per sphere plus system slots). Updating a key is O(1):
// unlink the leaf from its bucket, link it into the bucket of its new time. Only the current
// bucket is searched for the minimum, and it holds a few keys. It replaces a binary tournament tree
// (EventTree, kept as the reference the tests compare against), whose log2(N) levels were paid on
// every one of the many cheap events of a dilute gas (cell transits).
//
// Exact, not approximate: top() is always the minimum key, ties to the lower leaf index, whatever
// the bucket width; the width only changes the speed. Hence the event order, and the trajectory,
// are the same as with any other exact queue.
//
// Buckets: width w, nb of them in a ring; a key of time t has the virtual bucket
// v = floor(t / w). The ring covers the window [start, end = start + nb) of virtual buckets, set
// when the current bucket `cur` reaches its end (one revolution): keys with v < end sit in ring slot
// v mod nb (cur <= v always, so slots are unique), later ones in the overflow list, moved into the
// ring once per revolution (so a long overflow list costs O(1) per bucket, amortised); infinite
// keys in their own list. The current bucket is advanced only over empty slots.
#include <cstdint>
#include <vector>

#include "md/Kinematics.hpp"

namespace granclock::md {

class EventCalendar {
 public:
  explicit EventCalendar(std::size_t leaves = 0) { reset(leaves); }
  // All keys infinite. The bucket width stays as set by tune() (default 1).
  void reset(std::size_t leaves);
  // Sets the bucket width from the expected number of events per unit time (e.g. the measured
  // rate) so that a bucket holds about two keys; rebuilds. A rate <= 0 (or not finite) keeps it.
  void tune(double events_per_time);
  // The same, with the rate estimated from the keys themselves: finite keys / mean (key - now).
  void tune_from_keys(double now);

  void set(std::size_t leaf, double t) {
    unlink(static_cast<std::uint32_t>(leaf));
    times_[leaf] = t;
    link(static_cast<std::uint32_t>(leaf));
  }
  // The leaf with the earliest key (not const: it advances the current bucket and caches).
  [[nodiscard]] std::uint32_t top() {
    if (!min_valid_) find_min();
    return min_leaf_;
  }
  [[nodiscard]] double top_time() { return times_[top()]; }
  [[nodiscard]] double time(std::size_t leaf) const { return times_[leaf]; }
  [[nodiscard]] std::size_t leaves() const { return leaves_; }
  [[nodiscard]] double bucket_width() const { return width_; }
  // Subtracts dt from every key (time re-basing) and rebuilds.
  void shift(double dt);
  // Every leaf in the list its key says, links symmetric, top() the true minimum (checker).
  [[nodiscard]] bool consistent() const;

 private:
  // Lists are circular and doubly linked through links_, each with a sentinel link of its own
  // after the leaves' links (list w: link leaves_ + w), so that linking and unlinking take no
  // branch (whether a list is empty, or a leaf first or last in it, are coin flips for a branch
  // predictor). Lists: the infinite keys, the overflow list, then ring slot s as list kRing + s.
  static constexpr std::int32_t kInfinite = 0;
  static constexpr std::int32_t kOverflow = 1;
  static constexpr std::int32_t kRing = 2;

  [[nodiscard]] std::int64_t virtual_bucket(double t) const {
    const double v = t * inv_width_;
    if (!(v < kFar)) return kFarBucket;           // beyond any window (also NaN-safe)
    const auto b = static_cast<std::int64_t>(v);  // t >= 0 in the engine; floor == truncation
    return b < cur_ ? cur_ : b;                   // a key before the current bucket belongs to it (it is the minimum)
  }
  [[nodiscard]] std::uint32_t sentinel(std::int32_t list) const {
    return static_cast<std::uint32_t>(leaves_) + static_cast<std::uint32_t>(list);
  }
  void link(std::uint32_t leaf) {
    const double t = times_[leaf];
    const std::int64_t v = virtual_bucket(t);  // kFarBucket (beyond any window) for t = kNever
    const bool in_ring = v < window_end_;
    const auto slot = static_cast<std::int32_t>(static_cast<std::uint64_t>(v) & (nb_ - 1));
    const std::int32_t list = in_ring ? kRing + slot : (t == kNever ? kInfinite : kOverflow);
    ring_count_ += in_ring ? 1U : 0U;
    // A key entering the current bucket may be the new minimum.
    const double t_min = times_[min_leaf_];
    const bool new_min = in_ring & (v == cur_) & min_valid_ & ((t < t_min) | ((t == t_min) & (leaf < min_leaf_)));
    min_leaf_ = new_min ? leaf : min_leaf_;
    const std::uint32_t head = sentinel(list);
    const auto next = static_cast<std::uint32_t>(links_[head].next);
    links_[leaf] = Link{static_cast<std::int32_t>(head), static_cast<std::int32_t>(next)};
    links_[next].prev = static_cast<std::int32_t>(leaf);
    links_[head].next = static_cast<std::int32_t>(leaf);
  }
  void unlink(std::uint32_t leaf) {
    detach(leaf);
    // Whether the key is in the ring follows from its time: a ring key's bucket stays below the
    // window's end, an overflow key's at or above it until start_window() moves it.
    ring_count_ -= virtual_bucket(times_[leaf]) < window_end_ ? 1U : 0U;
    min_valid_ = min_valid_ & (leaf != min_leaf_);  // removing any other key leaves the minimum
  }
  void detach(std::uint32_t leaf) {  // from its list only
    const Link l = links_[leaf];
    links_[static_cast<std::uint32_t>(l.prev)].next = l.next;
    links_[static_cast<std::uint32_t>(l.next)].prev = l.prev;
  }
  void find_min();  // advances the current bucket over empty slots, then scans it
  void rebuild();
  void start_window(std::int64_t first);  // window [first, first + nb); overflow keys in it to the ring

  static constexpr double kFar = 4.0e18;
  static constexpr std::int64_t kFarBucket = INT64_MAX / 4;

  // The keys, and the list links in an array of their own (8 bytes each: the sentinels of a
  // large ring stay compact): the leaves' links, then the lists' sentinels.
  struct Link {
    std::int32_t prev = 0, next = 0;
  };
  std::size_t leaves_ = 0;
  std::vector<double> times_;
  std::vector<Link> links_;
  std::uint64_t nb_ = 1;        // ring size, a power of two
  std::size_t ring_count_ = 0;  // keys linked into the ring
  double width_ = 1.0, inv_width_ = 1.0;
  std::int64_t cur_ = 0;         // the current (virtual) bucket
  std::int64_t window_end_ = 1;  // end of the ring's window of virtual buckets
  bool min_valid_ = false;
  std::uint32_t min_leaf_ = 0;
};

}  // namespace granclock::md
