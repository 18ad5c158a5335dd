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
    nodes_[leaf].t = t;
    link(static_cast<std::uint32_t>(leaf));
  }
  // The leaf with the earliest key (not const: it advances the current bucket and caches).
  [[nodiscard]] std::uint32_t top() {
    if (!min_valid_) find_min();
    return min_leaf_;
  }
  [[nodiscard]] double top_time() { return nodes_[top()].t; }
  [[nodiscard]] double time(std::size_t leaf) const { return nodes_[leaf].t; }
  [[nodiscard]] std::size_t leaves() const { return nodes_.size(); }
  [[nodiscard]] double bucket_width() const { return width_; }
  // Subtracts dt from every key (time re-basing) and rebuilds.
  void shift(double dt);
  // Every leaf in the list its key says, links symmetric, top() the true minimum (checker).
  [[nodiscard]] bool consistent() const;

 private:
  static constexpr std::int32_t kNone = -1;
  // Where a leaf is linked: a ring slot (>= 0), the overflow list, or the list of infinite keys.
  static constexpr std::int32_t kOverflow = -2;
  static constexpr std::int32_t kInfinite = -3;

  [[nodiscard]] std::int64_t virtual_bucket(double t) const {
    const double v = t * inv_width_;
    if (!(v < kFar)) return kFarBucket;           // beyond any window (also NaN-safe)
    const auto b = static_cast<std::int64_t>(v);  // t >= 0 in the engine; floor == truncation
    return b < cur_ ? cur_ : b;                   // a key before the current bucket belongs to it (it is the minimum)
  }
  void link(std::uint32_t leaf) {
    const double t = nodes_[leaf].t;
    std::int32_t where;
    if (t == kNever) {
      where = kInfinite;
    } else {
      const std::int64_t v = virtual_bucket(t);
      if (v < window_end_) {
        where = static_cast<std::int32_t>(static_cast<std::uint64_t>(v) & (nb_ - 1));
        ++ring_count_;
        // A key entering the current bucket may be the new minimum.
        if (v == cur_ && min_valid_ && (t < nodes_[min_leaf_].t || (t == nodes_[min_leaf_].t && leaf < min_leaf_)))
          min_leaf_ = leaf;
      } else {
        where = kOverflow;
      }
    }
    nodes_[leaf].where = where;
    std::int32_t& head = head_of(where);
    nodes_[leaf].prev = kNone;
    nodes_[leaf].next = head;
    if (head != kNone) nodes_[static_cast<std::uint32_t>(head)].prev = static_cast<std::int32_t>(leaf);
    head = static_cast<std::int32_t>(leaf);
  }
  void unlink(std::uint32_t leaf) {
    const std::int32_t where = nodes_[leaf].where;
    const std::int32_t p = nodes_[leaf].prev, n = nodes_[leaf].next;
    if (p != kNone) {
      nodes_[static_cast<std::uint32_t>(p)].next = n;
    } else {
      head_of(where) = n;
    }
    if (n != kNone) nodes_[static_cast<std::uint32_t>(n)].prev = p;
    if (where >= 0) --ring_count_;
    if (leaf == min_leaf_) min_valid_ = false;  // removing any other key leaves the minimum
  }
  std::int32_t& head_of(std::int32_t where) {
    return where >= 0 ? ring_[static_cast<std::size_t>(where)] : (where == kOverflow ? overflow_ : infinite_);
  }
  void find_min();  // advances the current bucket over empty slots, then scans it
  void rebuild();
  void start_window(std::int64_t first);  // window [first, first + nb); overflow keys in it to the ring

  static constexpr double kFar = 4.0e18;
  static constexpr std::int64_t kFarBucket = INT64_MAX / 4;

  // Per leaf, everything an update touches in one record (one cache line access, not four).
  struct Node {
    double t = kNever;
    std::int32_t prev = kNone, next = kNone;
    std::int32_t where = kInfinite;
  };
  std::vector<Node> nodes_;
  std::vector<std::int32_t> ring_;
  std::int32_t overflow_ = kNone, infinite_ = kNone;
  std::uint64_t nb_ = 1;        // ring size, a power of two
  std::size_t ring_count_ = 0;  // keys linked into the ring
  double width_ = 1.0, inv_width_ = 1.0;
  std::int64_t cur_ = 0;         // the current (virtual) bucket
  std::int64_t window_end_ = 1;  // end of the ring's window of virtual buckets
  bool min_valid_ = false;
  std::uint32_t min_leaf_ = 0;
};

}  // namespace granclock::md
