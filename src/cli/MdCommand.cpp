// Placeholder: `granclock md` is not implemented yet (issue #4). It fails loudly.
#include <stdexcept>

#include "cli/Commands.hpp"

namespace granclock::cli {

void register_md_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("md", "(not implemented yet: issue #4)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'granclock md' is not implemented yet (issue #4)"); });
}

}  // namespace granclock::cli
