#pragma once
// One sweep of a 2D laser range finder, ordered by angle (paper section 3.2: an ordered
// list of polar points, theta taken as error free). Angles are in the robot frame, x forward,
// counter-clockwise positive: a SICK LMS 180-degree scan runs from -pi/2 to +pi/2.
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "shared/geometry/pose.hpp"

namespace fleetmap::perception {

struct LaserScan {
  double angle_min = -std::numbers::pi / 2; // bearing of ranges[0], radians
  double angle_increment = std::numbers::pi / 180;  // radians between consecutive beams
  double range_min = 0.02;            // readings below are invalid
  double range_max = 8.0;             // readings at or beyond mean "no return"
  double stamp = 0.0;                 // seconds
  std::vector<double> ranges;         // metres; NaN or >= range_max: no return

  std::size_t size() const { return ranges.size(); }
  double Angle(std::size_t i) const { return angle_min + angle_increment * double(i); }
  bool IsReturn(std::size_t i) const {
    const double r = ranges[i];
    return std::isfinite(r) && r >= range_min && r < range_max;
  }
  // Cartesian end point of beam i in the robot frame (valid for returns).
  geometry::Vec2 Point(std::size_t i) const {
    return {ranges[i] * std::cos(Angle(i)), ranges[i] * std::sin(Angle(i))};
  }
  // The end points of all returns, robot frame.
  std::vector<geometry::Vec2> ReturnPoints() const {
    std::vector<geometry::Vec2> pts;
    pts.reserve(ranges.size());
    for (std::size_t i = 0; i < ranges.size(); ++i)
      if (IsReturn(i)) pts.push_back(Point(i));
    return pts;
  }
};

}  // namespace fleetmap::perception
