// granlab griffith: not built yet; see the open issues.
#include <stdexcept>

#include "apps/commands.h"

namespace granlab::app {

void register_griffith(CLI::App& app) {
  auto* cmd = app.add_subcommand("griffith", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'granlab griffith' is not built yet"); });
}

}  // namespace granlab::app
