// `granclock config`: print the resolved configuration or the key reference (docs/CONFIG.md).
#include <fmt/format.h>

#include "cli/Commands.hpp"

namespace granclock::cli {

namespace {
std::string key_reference_markdown() {
  std::string out = "| key | type | default | unit | allowed | meaning |\n|---|---|---|---|---|---|\n";
  const Config defaults;
  for (const auto& k : config_keys()) {
    out += fmt::format("| `{}` | {} | `{}` | {} | {} | {} |\n", k.name, k.type_name(), format_value(k.get(defaults)),
                       k.unit.empty() ? "-" : k.unit, k.range_text(), k.doc);
  }
  return out;
}
}  // namespace

void register_config_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("config", "print the resolved configuration (or --keys: every key)");
  auto opt = std::make_shared<RunOptions>();
  auto keys = std::make_shared<bool>(false);
  add_run_options(*cmd, *opt, false);
  cmd->add_flag("--keys", *keys, "print the key reference table (Markdown)");
  cmd->callback([opt, keys] {
    if (*keys) {
      fmt::print("{}", key_reference_markdown());
      return;
    }
    fmt::print("{}", resolved_toml(load_config(opt->source())));
  });
}

}  // namespace granclock::cli
