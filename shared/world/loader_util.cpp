#include "shared/world/loader_util.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "shared/common/errors.hpp"

namespace fleetmap::world::detail {

void RequireReadableFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "cannot open file (missing or not a regular file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file for reading");
}

std::string FileStem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

std::string ResolveBeside(const std::string& file, const std::string& relative) {
  const std::filesystem::path rel(relative);
  if (rel.is_absolute()) return rel.string();
  return (std::filesystem::path(file).parent_path() / rel).lexically_normal().string();
}

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool ParseFiniteDouble(const std::string& text, double& value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(*begin))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(end[-1]))) --end;
  if (begin < end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end && begin < end && std::isfinite(value);
}

bool ParseDoubles(const std::string& text, std::vector<double>& values) {
  values.clear();
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    double v = 0.0;
    if (!ParseFiniteDouble(token, v)) return false;
    values.push_back(v);
  }
  return true;
}

geometry::Polygon PosedRectangle(const geometry::Pose2& pose, double sx, double sy) {
  const double hx = 0.5 * sx;
  const double hy = 0.5 * sy;
  const geometry::Ring local{{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  return geometry::Polygon{geometry::Transform(local, pose), {}};
}

geometry::Polygon WallRectangle(const geometry::Vec2& a, const geometry::Vec2& b,
                                double thickness) {
  const geometry::Vec2 d = b - a;
  const geometry::Vec2 mid = 0.5 * (a + b);
  const geometry::Pose2 pose{mid.x(), mid.y(), std::atan2(d.y(), d.x())};
  return PosedRectangle(pose, d.norm() + thickness, thickness);
}

geometry::Box2 ObstacleBounds(const World& world) {
  return geometry::BoundingBox(world.obstacles);
}

}  // namespace fleetmap::world::detail
