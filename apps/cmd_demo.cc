// granlab demo: not built yet; see the open issues.
#include <stdexcept>

#include "apps/commands.h"

namespace granlab::app {

void register_demo(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'granlab demo' is not built yet"); });
}

}  // namespace granlab::app
