// `granclock reproduce`: placeholder until the report is written (issue #2).
#include <stdexcept>

#include "cli/Commands.hpp"

namespace granclock::cli {

void register_reproduce_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("reproduce", "(in progress)");
  cmd->callback([] { throw std::runtime_error("'granclock reproduce' is not implemented yet"); });
}

}  // namespace granclock::cli
