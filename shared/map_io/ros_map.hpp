#pragma once
// The map as a ROS map_server occupancy image (http://wiki.ros.org/map_server, "YAML format"),
// so navigation stacks can load what the robots built: a binary PGM (P5) where explored cells
// are free (254), cells on FULL edges rasterised with a thickness are occupied (0) and the
// rest unknown (205), plus the YAML text that describes it (trinary thresholds 0.65 / 0.196).
// Pure: returns bytes and text; callers write the files.
#include <cstdint>
#include <string>
#include <vector>

#include "shared/map/union_map.hpp"

namespace fleetmap::map_io {

struct RosMapOptions {
  double resolution_m = 0.05;      // metres per pixel
  double wall_thickness_m = 0.1;   // FULL edges are drawn this thick
  double margin_m = 0.5;           // unknown border around the explored bounding box
  std::string image_file = "map.pgm";  // the name written into the YAML's `image:`
  std::size_t max_pixels = 100'000'000;
};

inline constexpr std::uint8_t kRosFree = 254;
inline constexpr std::uint8_t kRosOccupied = 0;
inline constexpr std::uint8_t kRosUnknown = 205;

struct RosMap {
  int width = 0;
  int height = 0;
  geometry::Vec2 origin{0.0, 0.0};  // world position of the lower-left pixel's corner
  std::vector<std::uint8_t> cells;  // row-major, row 0 at the top (highest y), as in the PGM
  std::vector<std::uint8_t> pgm;    // "P5\n<w> <h>\n255\n" + cells
  std::string yaml;
};

// Rasterises the map. An empty map gives a 1 x 1 unknown image. Throws std::invalid_argument
// on a non-positive or non-finite resolution, a negative thickness or margin, or an image
// larger than max_pixels.
RosMap ToRosMap(const map::UnionMap& map, const RosMapOptions& options = {});

}  // namespace fleetmap::map_io
