// Placeholder: `granclock bench` is not implemented yet (issue #4). It fails loudly.
#include <stdexcept>

#include "cli/Commands.hpp"

namespace granclock::cli {

void register_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "(not implemented yet: issue #4)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'granclock bench' is not implemented yet (issue #4)"); });
}

}  // namespace granclock::cli
