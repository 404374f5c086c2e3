#include "shared/world/yaml_util.hpp"

#include <algorithm>

#include "shared/common/errors.hpp"
#include "shared/world/loader_util.hpp"

namespace fleetmap::world::detail {

namespace {
std::string Line(const YAML::Mark& mark) {
  return mark.line >= 0 ? std::to_string(mark.line + 1) : std::string();
}
}  // namespace

YAML::Node YamlReader::Load() const {
  RequireReadableFile(source_);
  try {
    return YAML::LoadFile(source_);
  } catch (const YAML::Exception& e) {
    throw InputError(source_, Line(e.mark), "YAML syntax error: " + e.msg);
  }
}

void YamlReader::Fail(const YAML::Node& node, const std::string& key,
                      const std::string& message) const {
  const std::string location = node.IsDefined() ? Line(node.Mark()) : std::string();
  throw InputError(source_, location,
                   (key.empty() ? std::string("top level") : "key '" + key + "'") + ": " + message);
}

YAML::Node YamlReader::Required(const YAML::Node& map, const std::string& key,
                                const char* name) const {
  const YAML::Node child = map[name];
  if (!child.IsDefined() || child.IsNull()) Fail(map, Child(key, name), "missing");
  return child;
}

void YamlReader::ExpectMap(const YAML::Node& node, const std::string& key) const {
  if (!node.IsMap()) Fail(node, key, "expected a map");
}

void YamlReader::ExpectSequence(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence()) Fail(node, key, "expected a sequence");
}

void YamlReader::ExpectOnlyKeys(const YAML::Node& map, const std::string& key,
                                const std::vector<std::string>& allowed) const {
  for (const auto& entry : map) {
    const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : std::string("?");
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      Fail(entry.first, Child(key, name), "unknown key");
  }
}

double YamlReader::Double(const YAML::Node& node, const std::string& key) const {
  double value = 0.0;
  if (!node.IsScalar() || !ParseFiniteDouble(node.Scalar(), value))
    Fail(node, key, "not a finite number");
  return value;
}

double YamlReader::PositiveDouble(const YAML::Node& node, const std::string& key) const {
  const double value = Double(node, key);
  if (!(value > 0.0)) Fail(node, key, "must be positive, got " + node.Scalar());
  return value;
}

std::string YamlReader::String(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar() || node.Scalar().empty()) Fail(node, key, "expected a non-empty string");
  return node.Scalar();
}

std::vector<double> YamlReader::Doubles(const YAML::Node& node, const std::string& key,
                                        std::size_t count) const {
  ExpectSequence(node, key);
  if (count > 0 && node.size() != count)
    Fail(node, key,
         "expected " + std::to_string(count) + " numbers, got " + std::to_string(node.size()));
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i) values.push_back(Double(node[i], Index(key, i)));
  return values;
}

geometry::Vec2 YamlReader::Point(const YAML::Node& node, const std::string& key) const {
  const std::vector<double> v = Doubles(node, key, 2);
  return {v[0], v[1]};
}

geometry::Pose2 YamlReader::Pose(const YAML::Node& node, const std::string& key) const {
  const std::vector<double> v = Doubles(node, key, 3);
  return {v[0], v[1], v[2]};
}

std::string YamlReader::Child(const std::string& key, const std::string& name) {
  return key.empty() ? name : key + "." + name;
}

std::string YamlReader::Index(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

}  // namespace fleetmap::world::detail
