// granlab compare: not built yet; see the open issues.
#include <stdexcept>

#include "apps/commands.h"

namespace granlab::app {

void register_compare(CLI::App& app) {
  auto* cmd = app.add_subcommand("compare", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'granlab compare' is not built yet"); });
}

}  // namespace granlab::app
