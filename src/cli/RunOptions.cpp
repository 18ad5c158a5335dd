#include "cli/Commands.hpp"

#include <fmt/format.h>

#include "io/OutputLayout.hpp"

namespace granclock::cli {

void refuse_used_out_dir(const std::filesystem::path& dir, const Config& cfg, bool force, bool can_resume) {
  if (force) return;
  std::string found;
  for (const auto* f : {&layout::kConfig, &layout::kCounts, &layout::kSummary})
    if (std::filesystem::exists(dir / f->name)) found += (found.empty() ? "" : ", ") + std::string(f->name);
  if (found.empty()) return;
  std::string whose = "another run's (a different configuration)";
  try {
    if (read_file(dir / layout::kConfig.name) == resolved_toml(cfg)) whose = "this configuration's";
  } catch (const std::exception&) {  // no or unreadable config.toml: not known to be ours
  }
  throw ConfigError(fmt::format(
      "--out {}: holds the outputs of a run ({}: {}); refused so that nothing is lost. "
      "--force overwrites them{}, or choose another --out",
      dir.string(), found, whose, can_resume ? ", --resume continues an interrupted MD run from its checkpoint" : ""));
}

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
