#include "shared/viz/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "tests/unit/viz/svg_parse.hpp"

namespace fleetmap::viz {
namespace {

using geometry::EdgeKind;
using testing::Element;
using testing::ParseElements;
using testing::Select;

constexpr double kPx = 10.0;

SvgDocument Canvas() { return SvgDocument({{0, 0}, {10, 10}}, kPx, 1.0); }

// A right triangle with FULL legs and a FREE hypotenuse, plus a square hole (all FULL).
geometry::LabelledPolygon Region() {
  geometry::LabelledPolygon p;
  p.outer = {{{0, 0}, {8, 0}, {0, 8}}, {EdgeKind::kFull, EdgeKind::kFree, EdgeKind::kFull}};
  p.holes.push_back({{{1, 1}, {1, 2}, {2, 2}, {2, 1}}, std::vector<EdgeKind>(4, EdgeKind::kFull)});
  return p;
}

bool LineJoins(const Element& line, const geometry::Vec2& a, const geometry::Vec2& b) {
  return std::abs(line.Num("x1") - a.x()) < 1e-3 && std::abs(line.Num("y1") - a.y()) < 1e-3 &&
         std::abs(line.Num("x2") - b.x()) < 1e-3 && std::abs(line.Num("y2") - b.y()) < 1e-3;
}

TEST(SceneTest, FullEdgesAreBlueAndFreeEdgesRed) {
  SvgDocument doc = Canvas();
  DrawLabelledPolygon(doc, Region());
  const auto elements = ParseElements(doc.ToString());
  const auto full = Select(elements, "line", "stroke", kFullEdgeColour);
  const auto free = Select(elements, "line", "stroke", kFreeEdgeColour);
  EXPECT_EQ(full.size(), 6u);
  ASSERT_EQ(free.size(), 1u);
  // The red line is the hypotenuse (8,0)-(0,8), in pixels.
  EXPECT_TRUE(LineJoins(free[0], doc.ToPixel({8, 0}), doc.ToPixel({0, 8})));
  EXPECT_TRUE(LineJoins(free[0], {90, 110}, {10, 30}));
  const auto fills = Select(elements, "path", "fill", kRegionColour);
  ASSERT_EQ(fills.size(), 1u);
  EXPECT_EQ(fills[0].attrs.at("fill-opacity"), "0.45");
  EXPECT_EQ(fills[0].attrs.at("fill-rule"), "evenodd");
  EXPECT_EQ(fills[0].attrs.at("stroke"), "none");
}

TEST(SceneTest, DrawsWorldObstaclesLandmarksAndBounds) {
  world::World w;
  w.name = "test";
  w.obstacles.push_back({{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{1, 1}, {1, 9}, {9, 9}, {9, 1}}}});
  w.obstacles.push_back({{{4, 4}, {5, 4}, {5, 5}}, {}});
  w.landmarks.push_back({1, "column", {3, 3, 0}, 0.4, {}});
  w.landmarks.push_back({2, "poster", {6, 6, 0}, 0.5, {}});
  w.bounds = {{0, 0}, {10, 10}};
  SvgDocument doc = Canvas();
  DrawWorld(doc, w);
  const auto elements = ParseElements(doc.ToString());
  EXPECT_EQ(Select(elements, "path", "fill", kObstacleColour).size(), 2u);
  EXPECT_EQ(Select(elements, "polygon").size(), 1u);  // the dashed bounds frame
  const auto discs = Select(elements, "circle");
  ASSERT_EQ(discs.size(), 2u);
  EXPECT_DOUBLE_EQ(discs[0].Num("r"), 0.2 * kPx);  // a column is drawn at its diameter
  EXPECT_DOUBLE_EQ(discs[0].Num("cx"), 40.0);
  EXPECT_DOUBLE_EQ(discs[0].Num("cy"), 80.0);
}

TEST(SceneTest, RobotHeadingTickPointsAlongTheta) {
  SvgDocument doc = Canvas();
  DrawRobot(doc, {5, 5, std::numbers::pi / 2}, 0.25);
  const auto elements = ParseElements(doc.ToString());
  const auto disc = Select(elements, "circle");
  ASSERT_EQ(disc.size(), 1u);
  EXPECT_DOUBLE_EQ(disc[0].Num("r"), 2.5);
  const auto tick = Select(elements, "line");
  ASSERT_EQ(tick.size(), 1u);
  // Facing +y (north) is up on the image: same x, smaller pixel y.
  EXPECT_NEAR(tick[0].Num("x2"), tick[0].Num("x1"), 1e-3);
  EXPECT_NEAR(tick[0].Num("y1") - tick[0].Num("y2"), 1.6 * 0.25 * kPx, 1e-3);
}

TEST(SceneTest, PointsSegmentsTrajectoryAndLandmarks) {
  SvgDocument doc = Canvas();
  DrawPoints(doc, {{1, 1}, {2, 2}, {3, 3}});
  DrawSegments(doc, {{{0, 0}, {1, 0}}, {{1, 0}, {1, 1}}});
  DrawTrajectory(doc, {{0, 0}, {1, 1}, {2, 1}});
  messages::LandmarkObservation seen;
  seen.class_name = "door<&>";
  seen.probability = 0.875;
  seen.position = {4, 4};
  DrawLandmarks(doc, {seen});
  const std::string svg = doc.ToString();
  const auto elements = ParseElements(svg);
  EXPECT_EQ(Select(elements, "circle", "fill", kLaserPointColour).size(), 3u);
  EXPECT_EQ(Select(elements, "line", "stroke", kFittedLineColour).size(), 2u);
  const auto path = Select(elements, "polyline", "stroke", kRoadmapColour);
  ASSERT_EQ(path.size(), 1u);
  EXPECT_EQ(path[0].attrs.at("stroke-dasharray"), "2,3");
  const auto label = Select(elements, "text");
  ASSERT_EQ(label.size(), 1u);
  EXPECT_EQ(label[0].text, "door&lt;&amp;&gt; 0.88");
}

TEST(SceneTest, LegendListsItsItemsInsideItsRoom) {
  SvgDocument doc = Canvas();
  DrawLegend(doc, {LegendItem::kFullEdge, LegendItem::kFreeEdge, LegendItem::kRegion});
  const auto elements = ParseElements(doc.ToString());
  const auto labels = Select(elements, "text");
  ASSERT_EQ(labels.size(), 3u);
  EXPECT_EQ(labels[0].text, "FULL edge");
  EXPECT_EQ(labels[1].text, "FREE edge");
  EXPECT_EQ(Select(elements, "line", "stroke", kFullEdgeColour).size(), 1u);
  EXPECT_EQ(Select(elements, "line", "stroke", kFreeEdgeColour).size(), 1u);
  EXPECT_EQ(Select(elements, "rect", "fill", kRegionColour).size(), 1u);
  for (const Element& t : labels) EXPECT_LT(t.Num("y"), LegendHeightPx(3));
  SvgDocument all = Canvas();
  DrawLegend(all);
  EXPECT_EQ(Select(ParseElements(all.ToString()), "text").size(), 9u);
}

TEST(SceneTest, WritesACombinedSceneForALook) {
  SvgDocument doc({{-1, -1}, {9, 9}}, 40.0, 0.5);
  world::World w;
  w.obstacles.push_back({{{-1, -1}, {9, -1}, {9, 9}, {-1, 9}}, {{{-0.5, -0.5}, {-0.5, 8.5}, {8.5, 8.5}, {8.5, -0.5}}}});
  DrawWorld(doc, w);
  DrawLabelledPolygon(doc, Region());
  DrawRobot(doc, {2, 2, 0.3}, 0.25);
  DrawLegend(doc);
  const std::filesystem::path dir = std::filesystem::path(FLEETMAP_TEST_OUTPUT_DIR) / "viz";
  std::filesystem::create_directories(dir);
  doc.Save((dir / "scene_combined.svg").string());
  EXPECT_TRUE(std::filesystem::exists(dir / "scene_combined.svg"));
}

}  // namespace
}  // namespace fleetmap::viz
