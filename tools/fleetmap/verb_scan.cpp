// Placeholder replaced by the real verb (issue 2). Refuses to run rather than pretend.
#include <stdexcept>

#include "tools/fleetmap/verbs.hpp"

namespace fleetmap::cli {

void AddScanVerb(CLI::App& app, VerbRunner& run) {
  auto* cmd = app.add_subcommand("scan", "not implemented yet");
  cmd->callback([&run] { run = [] { throw std::runtime_error("'scan' is not implemented yet"); return 2; }; });
}

}  // namespace fleetmap::cli
