#pragma once
// The boundaries that can be touched from each cell layer of the grid, so a sphere examines only
// those of its own layers (and, after a transit along an axis, only those of its new layer along
// that axis). Along x and y the filing is per plane of the grid (its cells differ), along z per
// layer. Rebuilt with the grid.
#include <cstdint>
#include <span>
#include <vector>

#include "md/cells/CellGrid.hpp"
#include "md/geometry/Container.hpp"

namespace granclock::md {

class BoundaryFiling {
 public:
  BoundaryFiling() = default;
  // Files every boundary of `walls` under the layers from which a sphere of radius r can touch it
  // (Container::contact_range, widened by a round-off margin so a contact exactly on a cell face
  // is filed under both layers; on a periodic axis a range past either end also at the other end).
  BoundaryFiling(const CellGrid& grid, const Container& walls, double r);

  // The boundary ids filed under `layer` along `axis`, in grid plane `plane` (ignored for z);
  // none above every filed layer (the unbounded z).
  [[nodiscard]] std::span<const std::uint16_t> at(int axis, std::size_t plane, std::size_t layer) const {
    const Rows& f = axis == 2 ? z_ : xy_[2 * plane + static_cast<std::size_t>(axis)];
    if (layer + 1 >= f.start.size()) return {};
    return {f.ids.data() + f.start[layer], f.ids.data() + f.start[layer + 1]};
  }

 private:
  // Compressed rows: the ids of layer l are ids[start[l] .. start[l + 1]).
  struct Rows {
    std::vector<std::uint32_t> start;
    std::vector<std::uint16_t> ids;
  };
  static Rows compress(const std::vector<std::vector<std::uint16_t>>& rows);
  std::vector<Rows> xy_;  // [2 plane + axis]
  Rows z_;
};

}  // namespace granclock::md
