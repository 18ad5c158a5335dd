// Keys of the [md] section (see MdConfig.hpp). Kept beside the MD engine's parameters.
#include "core/ConfigKeys.hpp"
#include "core/KeyBuilders.hpp"

namespace granclock {

std::vector<KeySpec> md_config_keys() {
  using namespace keys;
  using C = Config;
  std::vector<KeySpec> k;
  k.push_back(real("md.t_c", &C::md, &MdConfig::t_c, "sqrt(r/g)",
                   "TC model: a collision within t_c of either sphere's previous one is elastic",
                   non_negative()));
  k.push_back(real("md.T0", &C::md, &MdConfig::T0, "m_l g r", "initial granular temperature", positive()));
  return k;
}

}  // namespace granclock
