#pragma once
// Drawing of fleetmap's objects on an SvgDocument, in the paper's colours (section 5, figures
// 6-9 and 16-17): world walls grey, FULL edges blue, FREE edges red, the visibility region
// filled yellow, landmarks as discs, the roadmap brown and dotted, the robot as a disc with a
// heading tick.
#include <vector>

#include "shared/geometry/labelled_polygon.hpp"
#include "shared/messages/messages.hpp"
#include "shared/perception/line_fitter.hpp"
#include "shared/viz/svg.hpp"
#include "shared/world/world.hpp"

namespace fleetmap::viz {

// Obstacles filled grey; world landmarks as small discs coloured by class.
void DrawWorld(SvgDocument& doc, const world::World& world);
// Fill (default yellow, translucent) plus every edge stroked blue (FULL) or red (FREE).
void DrawLabelledPolygon(SvgDocument& doc, const geometry::LabelledPolygon& polygon,
                         const std::string& fill = "#ffe600", double fill_opacity = 0.45);
// Laser end points (world frame) as small dots.
void DrawPoints(SvgDocument& doc, const std::vector<geometry::Vec2>& points,
                const std::string& colour = "#222222", double radius_m = 0.03);
// Fitted lines (world frame) as thick blue segments.
void DrawSegments(SvgDocument& doc, const std::vector<geometry::Segment>& segments,
                  const std::string& colour = "#0050ff", double width_px = 2.5);
void DrawRobot(SvgDocument& doc, const geometry::Pose2& pose, double radius_m,
               const std::string& colour = "#1f77b4");
void DrawLandmarks(SvgDocument& doc, const std::vector<messages::LandmarkObservation>& seen);
void DrawTrajectory(SvgDocument& doc, const std::vector<geometry::Vec2>& path,
                    const std::string& colour = "#8b4513");
// A small legend box at the top-left listing the colours used.
void DrawLegend(SvgDocument& doc);

}  // namespace fleetmap::viz
