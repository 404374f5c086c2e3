#include "shared/common/errors.hpp"

#include <utility>

namespace fleetmap {

namespace {
std::string Format(const std::string& source, const std::string& location,
                   const std::string& message) {
  if (location.empty()) return source + ": " + message;
  return source + ":" + location + ": " + message;
}
}  // namespace

InputError::InputError(std::string source, std::string location, const std::string& message)
    : std::runtime_error(Format(source, location, message)),
      source_(std::move(source)),
      location_(std::move(location)) {}

InputError::InputError(std::string source, const std::string& message)
    : InputError(std::move(source), std::string(), message) {}

}  // namespace fleetmap
