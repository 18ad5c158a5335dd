#pragma once
// The static boundaries of the MD box. The scheduler sees only "boundary event, id": part 2 adds
// partition walls with window slots and their rims as further boundary types here (a new member
// vector and a new id range in predict/collide), without touching the event loop.
#include <cstdint>
#include <vector>

#include "md/geometry/PlaneWall.hpp"

namespace granclock::md {

class Container {
 public:
  void add(const PlaneWall& w) { planes_.push_back(w); }
  [[nodiscard]] const std::vector<PlaneWall>& planes() const { return planes_; }
  [[nodiscard]] std::size_t size() const { return planes_.size(); }

  // Where boundary id can be touched: an axis and the closed range of centre coordinates along it
  // at contact (a plane: one coordinate). The engine files each boundary under the cell layers
  // of that range, so a sphere examines only the boundaries of its own layers.
  struct ContactRange {
    int axis;
    double lo, hi;
  };
  [[nodiscard]] ContactRange contact_range(std::uint16_t id, double r) const {
    const auto& w = planes_[id];
    const double q = w.position + static_cast<double>(w.side) * r;
    return {w.axis, q, q};
  }
  // Earliest contact (relative to k.t) with one boundary; kNever if none.
  [[nodiscard]] double contact_time(std::uint16_t id, const Kinematics& k, double r, double g) const {
    return planes_[id].contact_time(k, r, g);
  }
  // Resolves a contact with boundary id; returns its category for the statistics.
  BoundaryCategory collide(std::uint16_t id, Kinematics& k) const {
    planes_[id].collide(k);
    return planes_[id].category;
  }
  [[nodiscard]] BoundaryCategory category(std::uint16_t id) const { return planes_[id].category; }
  // Signed clearance of a sphere from boundary id (negative: it has gone through). For the checker.
  [[nodiscard]] double clearance(std::uint16_t id, const Kinematics& k, double r) const {
    const auto& w = planes_[id];
    const double q = w.axis == 0 ? k.x : w.axis == 1 ? k.y : k.z;
    const auto s = static_cast<double>(w.side);
    // A partition face does not see spheres on the other side (its twin face does); an outer wall
    // does: a centre behind it has gone through.
    if (w.category == BoundaryCategory::Partition && s * (q - w.position) < 0.0) return kNever;
    return s * (q - w.position) - r;
  }

 private:
  std::vector<PlaneWall> planes_;
};

}  // namespace granclock::md
