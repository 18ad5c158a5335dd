#pragma once
// Event kinds. Each sphere holds exactly one pending event (its earliest predicted one); system
// events (sampling, end of a segment, time re-basing) live in one extra slot of the queue.
// Part 2 adds partition faces, rims and edges as new *boundaries* (geometry/Container), which the
// scheduler already handles as EventKind::Boundary with a boundary id.
#include <cstdint>

#include "md/Kinematics.hpp"

namespace granclock::md {

enum class EventKind : std::uint8_t { None, Pair, Boundary, CellTransit, Stale, System, Count };
const char* to_string(EventKind k);

struct ParticleEvent {
  double t = kNever;                // absolute local time of the event
  std::uint32_t partner = 0;        // Pair: the other sphere
  std::uint32_t partner_count = 0;  // Pair: partner's event counter when predicted (invalidation)
  EventKind kind = EventKind::None;
  std::uint8_t axis = 0;       // CellTransit: axis
  std::int8_t dir = 0;         // CellTransit: -1 / +1
  std::uint16_t boundary = 0;  // Boundary: id in the Container
};

enum class SystemEventKind : std::uint8_t { Stop, Rebase };

}  // namespace granclock::md
