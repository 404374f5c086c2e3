#pragma once
// Reader for CARMEN laser logs (Radish data sets, e.g. Intel Research Lab, FR079), plain or
// gzip-compressed. Only FLASER lines are used:
//   FLASER n r1..rn x y theta odom_x odom_y odom_theta timestamp host logger_timestamp
// In the "-corrected" logs both pose fields hold the SLAM-corrected pose, which serves as the
// reference trajectory for scan-matching error. Beams span 180 degrees from -90 to +90.
#include <cstddef>
#include <string>
#include <vector>

#include "shared/geometry/pose.hpp"
#include "shared/perception/laser_scan.hpp"

namespace fleetmap::io {

struct CarmenScan {
  perception::LaserScan scan;
  geometry::Pose2 pose;       // laser pose (x y theta fields)
  geometry::Pose2 odometry;   // odom_x odom_y odom_theta fields
  std::size_t line_number = 0;
};

struct CarmenReadOptions {
  // Readings at or above this are "no return" (SICK logs use 81.91, 50, 32.767...). A value
  // <= 0 picks it from the log: the largest reading seen, if it repeats, else 80 m.
  double range_max = 0.0;
  double field_of_view_rad = 3.14159265358979323846;  // 180 degrees
  std::size_t max_scans = 0;  // 0: all
};

// Reads every FLASER scan. Throws InputError naming the file and line on malformed input
// (too few fields, a non-number, a beam count that disagrees with the line).
std::vector<CarmenScan> ReadCarmenLog(const std::string& path, const CarmenReadOptions& options = {});

// Parses the FLASER lines of already-loaded text (used by ReadCarmenLog; `source` names it in
// error messages).
std::vector<CarmenScan> ParseCarmenLog(const std::string& text, const std::string& source,
                                       const CarmenReadOptions& options = {});

}  // namespace fleetmap::io
