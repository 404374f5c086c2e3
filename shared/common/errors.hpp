#pragma once
// Typed set-up errors (STYLE.md "Errors"): thrown on bad configuration, files or flags,
// caught once in main, which prints what() and exits with status 2. Expected outcomes of
// algorithms are values, never these exceptions.
#include <stdexcept>
#include <string>

namespace fleetmap {

// A file or stream whose content is not what it should be. what() reads
// "<source>:<location>: <message>", e.g. "worlds/a.yaml:12: key 'walls[3].x': not a number".
class InputError : public std::runtime_error {
 public:
  InputError(std::string source, std::string location, const std::string& message);
  InputError(std::string source, const std::string& message);
  const std::string& source() const { return source_; }
  const std::string& location() const { return location_; }

 private:
  std::string source_;
  std::string location_;
};

// A configuration value out of range or inconsistent; what() names the key path and value.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fleetmap
