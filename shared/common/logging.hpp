#pragma once
// Logging set-up shared by every program: one spdlog default logger on stderr, level by name.
#include <string_view>

namespace fleetmap {

// Level names: trace, debug, info, warn, error, off. Throws ConfigError on an unknown name.
void SetupLogging(std::string_view level);

}  // namespace fleetmap
