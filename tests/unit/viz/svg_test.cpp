#include "shared/viz/svg.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "shared/common/errors.hpp"
#include "tests/unit/viz/svg_parse.hpp"

namespace fleetmap::viz {
namespace {

using testing::ParseElements;
using testing::Select;

geometry::Box2 Box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y1}}; }

std::string OutputDir() {
  const std::filesystem::path dir = std::filesystem::path(FLEETMAP_TEST_OUTPUT_DIR) / "viz";
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST(SvgTest, HeaderHasNamespaceSizeAndViewBox) {
  const SvgDocument doc(Box(0, 0, 10, 5), 10.0, 1.0);
  EXPECT_DOUBLE_EQ(doc.WidthPx(), 120.0);
  EXPECT_DOUBLE_EQ(doc.HeightPx(), 70.0);
  const std::string svg = doc.ToString();
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  const auto root = Select(ParseElements(svg), "svg");
  ASSERT_EQ(root.size(), 1u);
  EXPECT_EQ(root[0].attrs.at("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_EQ(root[0].attrs.at("version"), "1.1");
  EXPECT_EQ(root[0].attrs.at("width"), "120");
  EXPECT_EQ(root[0].attrs.at("height"), "70");
  EXPECT_EQ(root[0].attrs.at("viewBox"), "0 0 120 70");
}

TEST(SvgTest, FlipsYForAKnownPoint) {
  SvgDocument doc(Box(-2, 1, 8, 6), 10.0, 1.0);
  // x: (2 - (-2) + 1) * 10 = 50; y: (6 + 1 - 4) * 10 = 30 (north is up, pixels grow down).
  doc.Circle({2.0, 4.0}, 0.5, Style{});
  const auto circles = Select(ParseElements(doc.ToString()), "circle");
  ASSERT_EQ(circles.size(), 1u);
  EXPECT_DOUBLE_EQ(circles[0].Num("cx"), 50.0);
  EXPECT_DOUBLE_EQ(circles[0].Num("cy"), 30.0);
  EXPECT_DOUBLE_EQ(circles[0].Num("r"), 5.0);
  // The view's bottom-left corner lands one margin in from the image's bottom-left.
  const geometry::Vec2 corner = doc.ToPixel({-2.0, 1.0});
  EXPECT_DOUBLE_EQ(corner.x(), 10.0);
  EXPECT_DOUBLE_EQ(corner.y(), doc.HeightPx() - 10.0);
}

TEST(SvgTest, FormatsNumbersWithAtMostThreeDecimals) {
  EXPECT_EQ(FormatNumber(1.23456), "1.235");
  EXPECT_EQ(FormatNumber(2.0), "2");
  EXPECT_EQ(FormatNumber(-1.5), "-1.5");
  EXPECT_EQ(FormatNumber(-0.0001), "0");
  EXPECT_EQ(FormatNumber(1234567.0), "1234567");
  EXPECT_THROW(FormatNumber(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(FormatNumber(std::numeric_limits<double>::infinity()), std::invalid_argument);
  SvgDocument doc(Box(0, 0, 1, 1), 3.0, 0.0);
  doc.Segment({{1.0 / 3.0, 1.0 / 7.0}, {0.9, 0.1}}, Style{});
  const auto lines = Select(ParseElements(doc.ToString()), "line");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].attrs.at("x1"), "1");
  EXPECT_EQ(lines[0].attrs.at("y1"), "2.571");
}

TEST(SvgTest, EscapesTextAndAttributes) {
  EXPECT_EQ(EscapeXml("a<b & \"c\" 'd' >"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos; &gt;");
  SvgDocument doc(Box(0, 0, 4, 4), 10.0);
  doc.Text({1.0, 1.0}, "<script>&", 12.0, "red");
  doc.Caption(5, 15, "R&D <caption>");
  const std::string svg = doc.ToString();
  EXPECT_EQ(svg.find("<script>"), std::string::npos);
  EXPECT_EQ(svg.find("<caption>"), std::string::npos);
  const auto texts = Select(ParseElements(svg), "text");
  ASSERT_EQ(texts.size(), 2u);
  EXPECT_EQ(texts[0].text, "&lt;script&gt;&amp;");
  EXPECT_EQ(texts[1].text, "R&amp;D &lt;caption&gt;");
  EXPECT_DOUBLE_EQ(texts[0].Num("x"), 20.0);
}

TEST(SvgTest, PolygonWithHolesIsOneEvenOddPath) {
  SvgDocument doc(Box(0, 0, 10, 10), 10.0, 0.0);
  geometry::Polygon square{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{3, 3}, {3, 7}, {7, 7}, {7, 3}}}};
  Style style;
  style.fill = "#ffe600";
  style.fill_opacity = 0.5;
  style.stroke = "none";
  doc.Polygon(square, style);
  const auto paths = Select(ParseElements(doc.ToString()), "path");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].attrs.at("fill-rule"), "evenodd");
  EXPECT_EQ(paths[0].attrs.at("fill"), "#ffe600");
  EXPECT_EQ(paths[0].attrs.at("fill-opacity"), "0.5");
  EXPECT_EQ(paths[0].attrs.count("stroke-width"), 0u);
  const std::string& d = paths[0].attrs.at("d");
  EXPECT_EQ(std::count(d.begin(), d.end(), 'M'), 2);
  EXPECT_EQ(std::count(d.begin(), d.end(), 'Z'), 2);
  EXPECT_EQ(d.rfind("M0 100 L100 100 L100 0 L0 0 Z", 0), 0u);
}

TEST(SvgTest, WritesStyleAttributes) {
  SvgDocument doc(Box(0, 0, 2, 2), 10.0);
  Style style;
  style.stroke = "#e00000";
  style.stroke_width_px = 2.5;
  style.stroke_opacity = 0.25;
  style.dash = "2,3";
  doc.Polyline({{0, 0}, {1, 1}, {2, 0}}, style);
  doc.Ring({{0, 0}, {1, 0}, {0, 1}}, style);
  doc.Polyline({{0, 0}}, style);  // a single point draws nothing
  const auto elements = ParseElements(doc.ToString());
  const auto lines = Select(elements, "polyline", "stroke", "#e00000");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].attrs.at("stroke-width"), "2.5");
  EXPECT_EQ(lines[0].attrs.at("stroke-opacity"), "0.25");
  EXPECT_EQ(lines[0].attrs.at("stroke-dasharray"), "2,3");
  EXPECT_EQ(lines[0].attrs.at("fill"), "none");
  EXPECT_EQ(Select(elements, "polygon", "stroke", "#e00000").size(), 1u);
}

TEST(SvgTest, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SvgDocument(Box(0, 0, 1, 1), 0.0), std::invalid_argument);
  EXPECT_THROW(SvgDocument(Box(0, 0, 1, 1), -5.0), std::invalid_argument);
  EXPECT_THROW(SvgDocument(Box(0, 0, 1, 1), nan), std::invalid_argument);
  EXPECT_THROW(SvgDocument(Box(0, 0, 1, 1), 10.0, -1.0), std::invalid_argument);
  EXPECT_THROW(SvgDocument(geometry::Box2::Empty(), 10.0), std::invalid_argument);
  EXPECT_THROW(SvgDocument(Box(1, 1, 1, 1), 10.0, 0.0), std::invalid_argument);
  SvgDocument doc(Box(0, 0, 1, 1), 10.0);
  EXPECT_THROW(doc.Circle({nan, 0.0}, 1.0, Style{}), std::invalid_argument);
  EXPECT_THROW(doc.Circle({0.0, 0.0}, -1.0, Style{}), std::invalid_argument);
  EXPECT_THROW(doc.Segment({{0, 0}, {0, nan}}, Style{}), std::invalid_argument);
}

TEST(SvgTest, SavesToTheOutputDirectory) {
  SvgDocument doc(Box(0, 0, 5, 5), 20.0);
  doc.Circle({2.5, 2.5}, 1.0, Style{});
  const std::string path = OutputDir() + "/svg_basic.svg";
  doc.Save(path);
  std::ifstream in(path);
  std::stringstream read;
  read << in.rdbuf();
  EXPECT_EQ(read.str(), doc.ToString());
}

TEST(SvgTest, SaveToAnUnwritablePathThrowsInputErrorNamingIt) {
  const SvgDocument doc(Box(0, 0, 5, 5), 20.0);
  for (const std::string& path : {std::string("/nonexistent-dir-fleetmap/x.svg"), OutputDir()}) {
    try {
      doc.Save(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace fleetmap::viz
