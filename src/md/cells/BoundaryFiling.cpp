#include "md/cells/BoundaryFiling.hpp"

#include <algorithm>
#include <cmath>

namespace granclock::md {

BoundaryFiling::BoundaryFiling(const CellGrid& grid, const Container& walls, double r) {
  const std::size_t planes = grid.planes();
  // One plane's layers along x or y are given by a layer of that plane (layers of one plane cut x
  // and y alike): the first layer using it.
  std::vector<int> layer_of_plane(planes, -1);
  for (int l = grid.cells(2) - 1; l >= 0; --l) layer_of_plane[static_cast<std::size_t>(grid.plane_of(l))] = l;
  std::vector<std::vector<std::vector<std::uint16_t>>> by_layer(2 * planes + 1);  // [2 plane + axis], z last
  for (std::size_t bb = 0; bb < walls.size(); ++bb) {
    const auto b = static_cast<std::uint16_t>(bb);  // boundary ids are 16-bit (Event.hpp)
    const ContactRange full = walls.contact_range(b, r);
    const double margin = 1e-9 * std::max({1.0, std::abs(full.lo), std::abs(full.hi)});
    std::vector<ContactRange> parts{full};
    if (grid.periodic(full.axis)) {
      const double L = grid.extent(full.axis);
      if (full.lo - margin < 0.0) parts.push_back({full.axis, full.lo + L, L});
      if (full.hi + margin >= L) parts.push_back({full.axis, 0.0, full.hi - L});
    }
    for (const ContactRange& cr : parts) {
      for (std::size_t p = 0; p < (cr.axis == 2 ? 1 : planes); ++p) {
        int from = 0;
        int to = 0;
        std::vector<std::vector<std::uint16_t>>* layers = nullptr;
        if (cr.axis == 2) {
          from = grid.layer_at(cr.lo - margin);
          to = grid.layer_at(cr.hi + margin);
          layers = &by_layer.back();
        } else {
          const int l = layer_of_plane[p];
          from = grid.coordinate(cr.axis, cr.lo - margin, l);
          to = grid.coordinate(cr.axis, cr.hi + margin, l);
          layers = &by_layer[2 * p + static_cast<std::size_t>(cr.axis)];
        }
        if (layers->size() <= static_cast<std::size_t>(to)) layers->resize(static_cast<std::size_t>(to) + 1);
        for (int l = from; l <= to; ++l) {
          auto& ids = (*layers)[static_cast<std::size_t>(l)];
          if (std::find(ids.begin(), ids.end(), b) == ids.end()) ids.push_back(b);
        }
      }
    }
  }
  xy_.reserve(2 * planes);
  for (std::size_t k = 0; k < 2 * planes; ++k) xy_.push_back(compress(by_layer[k]));
  z_ = compress(by_layer.back());
}

BoundaryFiling::Rows BoundaryFiling::compress(const std::vector<std::vector<std::uint16_t>>& rows) {
  Rows f;
  f.start.assign(1, 0);
  for (const auto& ids : rows) {
    f.ids.insert(f.ids.end(), ids.begin(), ids.end());
    f.start.push_back(static_cast<std::uint32_t>(f.ids.size()));
  }
  return f;
}

}  // namespace granclock::md
