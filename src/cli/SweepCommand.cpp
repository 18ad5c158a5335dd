// Placeholder: `granclock sweep` is not implemented yet (issue #3). It fails loudly.
#include <stdexcept>

#include "cli/Commands.hpp"

namespace granclock::cli {

void register_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "(not implemented yet: issue #3)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'granclock sweep' is not implemented yet (issue #3)"); });
}

}  // namespace granclock::cli
