// granlab inverse: not built yet; see the open issues.
#include <stdexcept>

#include "apps/commands.h"

namespace granlab::app {

void register_inverse(CLI::App& app) {
  auto* cmd = app.add_subcommand("inverse", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'granlab inverse' is not built yet"); });
}

}  // namespace granlab::app
