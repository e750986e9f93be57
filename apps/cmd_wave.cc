// granlab wave: not built yet; see the open issues.
#include <stdexcept>

#include "apps/commands.h"

namespace granlab::app {

void register_wave(CLI::App& app) {
  auto* cmd = app.add_subcommand("wave", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'granlab wave' is not built yet"); });
}

}  // namespace granlab::app
