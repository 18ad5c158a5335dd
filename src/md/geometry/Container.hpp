#pragma once
// The static boundaries of the MD box. The scheduler sees only "boundary event, id"; the ids run
// over the wall types in the order of the list below: [0, planes) are PlaneWalls (floor, lateral
// and end walls), [planes, planes + partitions) PartitionWalls with their windows.
//
// A new wall type is one struct with the interface of Boundary.hpp, added to `Container`'s list;
// the engine, the checker and the pictures reach every wall through that interface.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "md/geometry/Boundary.hpp"
#include "md/geometry/PartitionWall.hpp"
#include "md/geometry/PlaneWall.hpp"

namespace granclock::md {

template <class... Walls>
class BoundarySet {
 public:
  template <class W>
  void add(const W& w) {
    constexpr std::size_t k = index_of<W>();
    // Ids of a later type follow this type's: adding here after them would renumber them.
    if (later_nonempty<k + 1>()) throw std::logic_error("Container: add the walls in the order of the wall types");
    std::get<k>(walls_).push_back(w);
  }
  template <class W>
  [[nodiscard]] const std::vector<W>& all() const {
    return std::get<index_of<W>()>(walls_);
  }
  [[nodiscard]] std::size_t size() const {
    return std::apply([](const auto&... v) { return (v.size() + ...); }, walls_);
  }

  // Calls f(wall) with the wall of boundary id, as its own type. The first type is tested first
  // (planes are what most examinations meet: the floor under every sphere of the bottom layer).
  template <class F>
  decltype(auto) visit(std::size_t id, F&& f) const {
    return visit_from<0>(id, std::forward<F>(f));
  }

  [[nodiscard]] ContactRange contact_range(std::uint16_t id, double r) const {
    return visit(id, [r](const auto& w) { return w.contact_range(r); });
  }
  // Earliest contact (relative to k.t) with one boundary; kNever if none.
  [[nodiscard]] double contact_time(std::uint16_t id, const Kinematics& k, double r, double g) const {
    return visit(id, [&](const auto& w) { return w.contact_time(k, r, g); });
  }
  // Resolves a contact with boundary id (WallRules.hpp: WallContact); returns what was touched,
  // for the statistics.
  BoundaryCategory collide(std::uint16_t id, Kinematics& k, WallContact& c) const {
    return visit(id, [&](const auto& w) { return w.resolve(k, c); });
  }
  BoundaryCategory collide(std::uint16_t id, Kinematics& k) const {
    WallContact plain;
    return collide(id, k, plain);
  }
  [[nodiscard]] double restitution(std::uint16_t id) const {
    return visit(id, [](const auto& w) { return w.e_w; });
  }
  [[nodiscard]] BoundaryCategory category(std::uint16_t id) const {
    return visit(id, [](const auto& w) { return w.category(); });
  }
  // Signed clearance of a sphere from boundary id (negative: overlapping or gone through). For the
  // checker.
  [[nodiscard]] double clearance(std::uint16_t id, const Kinematics& k, double r) const {
    return visit(id, [&](const auto& w) { return w.clearance(k, r); });
  }
  // The solid parts of every wall, for the pictures.
  [[nodiscard]] std::vector<SolidBox> solid(const SolidBounds& within) const {
    std::vector<SolidBox> out;
    std::apply([&](const auto&... v) { (append_solid_of(v, within, out), ...); }, walls_);
    return out;
  }

 private:
  template <class W>
  static constexpr std::size_t index_of() {
    constexpr std::array<bool, sizeof...(Walls)> is{std::is_same_v<W, Walls>...};
    for (std::size_t k = 0; k < is.size(); ++k)
      if (is[k]) return k;
    return is.size();
  }
  template <std::size_t K>
  [[nodiscard]] bool later_nonempty() const {
    if constexpr (K == sizeof...(Walls)) {
      return false;
    } else {
      return !std::get<K>(walls_).empty() || later_nonempty<K + 1>();
    }
  }
  template <std::size_t K, class F>
  decltype(auto) visit_from(std::size_t id, F&& f) const {
    const auto& v = std::get<K>(walls_);
    if constexpr (K + 1 == sizeof...(Walls)) {
      return f(v[id]);
    } else {
      if (id < v.size()) [[likely]]
        return f(v[id]);
      return visit_from<K + 1>(id - v.size(), std::forward<F>(f));
    }
  }
  template <class W>
  static void append_solid_of(const std::vector<W>& v, const SolidBounds& within, std::vector<SolidBox>& out) {
    for (const W& w : v) w.append_solid(within, out);
  }

  std::tuple<std::vector<Walls>...> walls_;
};

// The wall types of the MD box, in id order.
class Container : public BoundarySet<PlaneWall, PartitionWall> {
 public:
  [[nodiscard]] const std::vector<PlaneWall>& planes() const { return all<PlaneWall>(); }
  [[nodiscard]] const std::vector<PartitionWall>& partitions() const { return all<PartitionWall>(); }
};

}  // namespace granclock::md
