#pragma once
// Reader for CARMEN laser logs (Radish data sets, e.g. Intel Research Lab, FR079), plain or
// gzip-compressed. Only FLASER lines are used:
//   FLASER n r1..rn x y theta odom_x odom_y odom_theta timestamp host logger_timestamp
// In the "-corrected" logs both pose fields hold the SLAM-corrected pose, which serves as the
// reference trajectory for scan-matching error.
//
// Beam layout: FLASER lines carry no angles. CARMEN itself (carmen_laser_get_angle_increment,
// laser_interface.c) reads them as a SICK LMS sweep starting at -90 degrees with the SICK's
// own step: 180 or 181 beams 1 degree apart, 360 or 361 beams 0.5 degree apart (the 180- and
// 360-beam forms drop the SICK's last beam, so they end at +89 and +89.5 degrees); other
// counts spread over the field of view, fov / (n - 1) (181 and 361 included). The logs
// agree: placing every Intel (180 beams) and FR079 (360 beams) scan by its logged corrected
// pose, the mean truncated distance of each scan to its neighbours is lowest at exactly this
// step and start (Intel, neighbours +-1..2: 2.175 cm, against 2.230 cm for fov / (n - 1),
// 2.216 cm for a half-degree offset; a 0.2% step change or a 5 cm laser offset is worse too.
// FR079, neighbours +-8..16: 2.147 cm against 2.154 and 2.170 cm).
#include <cstddef>
#include <cstdint>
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

// kCarmen: CARMEN's SICK step (above). kSpanFieldOfView: n beams evenly from -fov/2 to +fov/2,
// fov / (n - 1) apart (the reader's layout before the evidence above; kept for comparison).
enum class CarmenBeamLayout : std::uint8_t { kCarmen, kSpanFieldOfView };

struct CarmenReadOptions {
  // Readings at or above this are "no return" (SICK logs use 81.91, 50, 32.767...). A value
  // <= 0 picks it from the log: the largest reading seen, if it repeats, else 80 m.
  double range_max = 0.0;
  // 180 degrees. The first beam is at -fov/2; kCarmen's 180- and 360-beam steps ignore it.
  double field_of_view_rad = 3.14159265358979323846;
  CarmenBeamLayout beam_layout = CarmenBeamLayout::kCarmen;
  std::size_t max_scans = 0;  // 0: all
};

// Reads every FLASER scan. Throws InputError naming the file and line on malformed input
// (too few fields, a non-number, a beam count that disagrees with the line).
std::vector<CarmenScan> ReadCarmenLog(const std::string& path, const CarmenReadOptions& options = {});

// The angle between consecutive beams of an n-beam FLASER line under `options` (radians).
// Throws std::invalid_argument unless field_of_view_rad is in (0, 2 pi] (ParseCarmenLog too).
double CarmenAngleIncrement(std::size_t beams, const CarmenReadOptions& options = {});

// Parses the FLASER lines of already-loaded text (used by ReadCarmenLog; `source` names it in
// error messages).
std::vector<CarmenScan> ParseCarmenLog(const std::string& text, const std::string& source,
                                       const CarmenReadOptions& options = {});

}  // namespace fleetmap::io
