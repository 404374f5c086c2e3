#pragma once
// Checked access to yaml-cpp nodes for the YAML world loaders (internal to shared/world).
// Every failure throws InputError(file, line, "key 'walls[3].thickness': <what is wrong>").
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "shared/geometry/pose.hpp"

namespace fleetmap::world::detail {

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  // Parses the file; syntax errors become InputError with the parser's line.
  YAML::Node Load() const;
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const;
  // `map[name]`, which must exist; `key` is the path of `map` ("" at the top level).
  YAML::Node Required(const YAML::Node& map, const std::string& key, const char* name) const;
  // Fails unless node is a map / a sequence.
  void ExpectMap(const YAML::Node& node, const std::string& key) const;
  void ExpectSequence(const YAML::Node& node, const std::string& key) const;
  // Fails on any key of `map` not in `allowed`.
  void ExpectOnlyKeys(const YAML::Node& map, const std::string& key,
                      const std::vector<std::string>& allowed) const;
  double Double(const YAML::Node& node, const std::string& key) const;
  double PositiveDouble(const YAML::Node& node, const std::string& key) const;
  std::string String(const YAML::Node& node, const std::string& key) const;
  // A sequence of finite numbers; `count` > 0 requires exactly that many.
  std::vector<double> Doubles(const YAML::Node& node, const std::string& key,
                              std::size_t count = 0) const;
  geometry::Vec2 Point(const YAML::Node& node, const std::string& key) const;
  geometry::Pose2 Pose(const YAML::Node& node, const std::string& key) const;

  static std::string Child(const std::string& key, const std::string& name);
  static std::string Index(const std::string& key, std::size_t i);

 private:
  std::string source_;
};

}  // namespace fleetmap::world::detail
