// granlab table1: not built yet; see the open issues.
#include <stdexcept>

#include "apps/commands.h"

namespace granlab::app {

void register_table1(CLI::App& app) {
  auto* cmd = app.add_subcommand("table1", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'granlab table1' is not built yet"); });
}

}  // namespace granlab::app
