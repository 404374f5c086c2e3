#pragma once
// Ground truth for simulation: the building's obstacles (walls as footprint polygons),
// landmarks (paper section 3.1: posters, doors, columns with known size) and robot start
// poses. Loaders (load_world.hpp) build it from YAML, Gazebo SDF, ROS map_server maps and
// HouseExpo JSON; nothing in this header does I/O.
#include <cstdint>
#include <string>
#include <vector>

#include "shared/geometry/polygon.hpp"

namespace fleetmap::world {

// A landmark in the world: its class (a name in the class database, e.g. "poster"), where it
// stands, its physical size (width for posters and doors, diameter for columns) used by the
// pinhole range model, and its true feature vector (the camera adds noise to it).
struct WorldLandmark {
  std::uint32_t id = 0;
  std::string class_name;
  geometry::Pose2 pose;
  double size_m = 0.5;
  std::vector<double> features;
};

struct World {
  std::string name;
  // Occupied space: each polygon is solid (walls, obstacles); holes inside an obstacle are
  // free pockets. Coordinates in metres, world frame.
  geometry::MultiPolygon obstacles;
  std::vector<WorldLandmark> landmarks;
  std::vector<geometry::Pose2> start_poses;
  // The plan's bounding box (used to bound the reachable free space).
  geometry::Box2 bounds = geometry::Box2::Empty();

  // Every boundary edge of every obstacle ring (outer and holes), for ray casting.
  std::vector<geometry::Segment> Segments() const;
};

}  // namespace fleetmap::world
