#pragma once
// Event kinds. Each sphere holds exactly one pending event (its earliest predicted one, kept with
// its predictions in Simulation::Prediction); system events (end of a segment, time re-basing)
// live in one extra slot of the queue.
// The kinds are a closed set: every wall (floor, side and end walls, partitions with their rims and
// window edges) is a *boundary* of geometry/Container, handled as EventKind::Boundary with a
// boundary id, so a new wall type needs no new event kind.
#include <cstdint>

#include "md/Kinematics.hpp"

namespace granclock::md {

enum class EventKind : std::uint8_t { None, Pair, Boundary, CellTransit, Stale, System, Count };
const char* to_string(EventKind k);

enum class SystemEventKind : std::uint8_t { Stop, Rebase };

}  // namespace granclock::md
