#pragma once
// Parameters of the event-driven MD engine only ([md] section). Shared cell/gas/drive/run keys
// live in Config.hpp. Owned by the MD engine; registered in core/MdConfigKeys.cpp.
namespace granclock {

struct MdConfig {
  double t_c = 1e-5;        // TC model: a collision within t_c of a sphere's last one is elastic
  double T0 = 1.0;          // initial granular temperature (Maxwellian velocities)
};

}  // namespace granclock
