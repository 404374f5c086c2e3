#include "shared/common/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <string>

#include "shared/common/errors.hpp"

namespace fleetmap {

void SetupLogging(std::string_view level) {
  const auto parsed = spdlog::level::from_str(std::string(level));
  if (parsed == spdlog::level::off && level != "off") {
    throw ConfigError("--log-level: unknown level '" + std::string(level) +
                      "' (use trace, debug, info, warn, error or off)");
  }
  auto logger = spdlog::get("fleetmap");
  if (!logger) logger = spdlog::stderr_color_mt("fleetmap");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  spdlog::set_level(parsed);
}

}  // namespace fleetmap
