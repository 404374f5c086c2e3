#pragma once
// Loading ground-truth worlds from files (ARCHITECTURE.md, layer "world"). One loader per
// format, each in its own .cpp, and a dispatcher that chooses by extension. Every loader
// throws fleetmap::InputError (shared/common/errors.hpp) whose what() names the file and the
// line, key or element at fault; none of them crashes on bad input.
#include <string>

#include "shared/world/world.hpp"

namespace fleetmap::world {

// Knobs of the loaders; the defaults suit the data shipped in config/worlds/.
struct WorldLoadOptions {
  // map_server maps: outlines of occupied pixels are simplified (Douglas-Peucker) with this
  // tolerance in pixels (0 keeps the exact staircase outlines). Half a pixel keeps every
  // outline within the pixels it bounds; 45-degree staircases, whose corners lie 0.71 px off
  // the diagonal, stay as they are.
  double map_simplify_tolerance_px = 0.5;
  // map_server maps: cells between free_thresh and occupied_thresh (unknown) are obstacles.
  bool map_unknown_is_occupied = true;
  // HouseExpo: the solid around the free outline extends this far past its bounding box.
  double houseexpo_margin_m = 1.0;
  // Native YAML: how deep `base:` references may nest (guards against cycles).
  int max_base_depth = 8;
};

// Chooses the loader by extension: .yaml/.yml (map_server when the top-level map has an
// `image:` key, else native), .world/.sdf (Gazebo), .json (HouseExpo). Case-insensitive.
World LoadWorld(const std::string& path, const WorldLoadOptions& options = {});

// Native fleetmap YAML (config/worlds/two_rooms.yaml documents the keys): name, bounds, walls
// (segments with thickness), obstacles (polygons), landmarks, starts, and `base:` (another
// world file, relative to this one, loaded first). `depth` counts nested `base:` loads.
World LoadNativeYamlWorld(const std::string& path, const WorldLoadOptions& options = {},
                          int depth = 0);

// Gazebo SDF: every <collision> box of every <link> of every <model> (nested models too)
// becomes one rectangle, the box's x-y size posed by collision, link and model <pose> (yaw
// only, as in the KTH floor plans of Aydemir et al., IROS 2012). Other geometry is skipped.
World LoadGazeboWorld(const std::string& path, const WorldLoadOptions& options = {});

// ROS map_server map (YAML + PGM, http://wiki.ros.org/map_server "YAML format"): occupied
// (and, by default, unknown) cells become polygons; bounds are the image's extent.
World LoadMapServerWorld(const std::string& path, const WorldLoadOptions& options = {});

// HouseExpo JSON (Li et al., 2019): `verts` is the free-space outline in metres; the obstacle
// is the outline's bounding box grown by houseexpo_margin_m with the outline as its hole.
World LoadHouseExpoWorld(const std::string& path, const WorldLoadOptions& options = {});

}  // namespace fleetmap::world
