#include "cli/Commands.hpp"

namespace granclock::cli {

ConfigSource RunOptions::source() const {
  ConfigSource s;
  if (!config_file.empty()) s.file = config_file;
  s.overrides = overrides;
  return s;
}

void add_run_options(CLI::App& cmd, RunOptions& opt, bool out_required) {
  cmd.add_option("config", opt.config_file, "TOML configuration file (default: docs/MODEL.md defaults)")
      ->check(CLI::ExistingFile);
  cmd.add_option("--set,-s", opt.overrides, "override a key: section.key=value (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  auto* out = cmd.add_option("--out,-o", opt.out_dir, "output directory (created)");
  if (out_required) out->required();
}

}  // namespace granclock::cli
