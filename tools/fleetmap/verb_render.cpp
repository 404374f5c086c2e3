// Placeholder replaced by the real verb (issue 2). Refuses to run rather than pretend.
#include <stdexcept>

#include "tools/fleetmap/verbs.hpp"

namespace fleetmap::cli {

void AddRenderVerb(CLI::App& app, VerbRunner& run) {
  auto* cmd = app.add_subcommand("render", "not implemented yet");
  cmd->callback([&run] { run = [] { throw std::runtime_error("'render' is not implemented yet"); return 2; }; });
}

}  // namespace fleetmap::cli
