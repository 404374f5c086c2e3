#pragma once
// Helpers shared by the world loaders (internal to shared/world; not part of the public API).
#include <string>
#include <vector>

#include "shared/geometry/polygon.hpp"
#include "shared/world/world.hpp"

namespace fleetmap::world::detail {

// Throws InputError(path, "cannot open file") unless `path` names a readable regular file.
void RequireReadableFile(const std::string& path);
// The file name without folder and extension ("a/b/floor.world" -> "floor").
std::string FileStem(const std::string& path);
// `relative` resolved against the folder of `file` (absolute paths are kept).
std::string ResolveBeside(const std::string& file, const std::string& relative);
// Lower-case extension with the dot (".yaml"), or "" when there is none.
std::string LowerExtension(const std::string& path);
// Parses a whole string as one finite double; false on junk, NaN or infinity.
bool ParseFiniteDouble(const std::string& text, double& value);
// Splits on white space and parses every token with ParseFiniteDouble; false on any failure.
bool ParseDoubles(const std::string& text, std::vector<double>& values);
// The rectangle [-sx/2, sx/2] x [-sy/2, sy/2] placed by `pose`, counter-clockwise.
geometry::Polygon PosedRectangle(const geometry::Pose2& pose, double sx, double sy);
// The rectangle around segment a-b, `thickness` wide, extended by thickness/2 past each end
// (square caps, so walls meeting at a corner close it).
geometry::Polygon WallRectangle(const geometry::Vec2& a, const geometry::Vec2& b, double thickness);
// Bounding box of the obstacles.
geometry::Box2 ObstacleBounds(const World& world);

}  // namespace fleetmap::world::detail
