// `fleetmap render`: draws a world and one simulated perception in it (ARCHITECTURE.md
// "Command-line and output contract"): DIR/world.svg with the whole world and the pose used,
// DIR/scan.svg with the scan points, the fitted lines (paper 3.2) and the labelled local
// visibility region in the paper's colours (section 5: region yellow, FULL blue, FREE red).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "shared/common/errors.hpp"
#include "shared/common/rng.hpp"
#include "shared/config/sensor_config.hpp"
#include "shared/perception/line_fitter.hpp"
#include "shared/perception/local_region.hpp"
#include "shared/sim/laser_simulator.hpp"
#include "shared/viz/scene.hpp"
#include "shared/world/load_world.hpp"
#include "shared/world/reachable_space.hpp"
#include "tools/fleetmap/output_files.hpp"
#include "tools/fleetmap/verbs.hpp"

namespace fleetmap::cli {
namespace {

constexpr double kRobotRadiusM = 0.25;
constexpr double kScanPxPerM = 40.0;
constexpr double kWorldTargetPx = 1400.0;
constexpr double kMaxPxPerM = 1000.0;

struct RenderArgs {
  std::string world_path;
  std::string out_dir;
  std::string pose_text;
  bool pose_given = false;  // --pose was on the command line (even if empty)
  std::string config_path;
  std::uint64_t seed = 1;
  double px_per_m = 0.0;  // when not given: 40 px/m for the scan, the world fitted to ~1400 px
  bool px_per_m_given = false;
};

// One simulated perception at the render pose, all in the robot frame.
struct Perception {
  perception::LaserScan scan;
  perception::LineFitResult fit;
  perception::LocalRegion region;
};

// `decimals` < 0: the shortest "%g" form.
std::string Fixed(double v, int decimals) {
  char buf[64];
  if (decimals < 0) std::snprintf(buf, sizeof(buf), "%g", v);
  else std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

std::string PoseText(const geometry::Pose2& p) {
  return "x=" + Fixed(p.x, 2) + " m, y=" + Fixed(p.y, 2) + " m, theta=" + Fixed(p.theta, 3) +
         " rad";
}

// The plan's bounds, or the obstacles' box when a world has none.
geometry::Box2 WorldBox(const world::World& world) {
  return world.bounds.IsEmpty() ? geometry::BoundingBox(world.obstacles) : world.bounds;
}

[[noreturn]] void BadFlag(const std::string& flag, const std::string& value,
                          const std::string& why) {
  throw ConfigError(flag + " '" + value + "': " + why);
}

// "X,Y,THETA" in metres and radians; each part a finite number, spaces around parts allowed.
geometry::Pose2 ParsePoseFlag(const std::string& flag, const std::string& text) {
  double v[3] = {0.0, 0.0, 0.0};
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos))
      BadFlag(flag, text, "expected three comma-separated numbers X,Y,THETA");
    std::string part = text.substr(start, comma == std::string::npos ? std::string::npos
                                                                     : comma - start);
    part.erase(0, part.find_first_not_of(" \t"));
    part.erase(part.find_last_not_of(" \t") + 1);
    const auto res = std::from_chars(part.data(), part.data() + part.size(), v[i]);
    if (part.empty() || res.ec != std::errc() || res.ptr != part.data() + part.size())
      BadFlag(flag, text, "'" + part + "' is not a number");
    if (!std::isfinite(v[i])) BadFlag(flag, text, "'" + part + "' is not a finite number");
    start = comma + 1;
  }
  return {v[0], v[1], geometry::NormalizeAngle(v[2])};
}

// The sensor must stand in free space inside the world's bounds.
void CheckPoseInWorld(const world::World& world, const geometry::Pose2& pose,
                      const std::string& flag, const std::string& text) {
  const geometry::Box2 box = WorldBox(world);
  if (!box.Contains(pose.Translation()))
    BadFlag(flag, text, "lies outside the world (bounds x " + Fixed(box.min.x(), 2) + ".." +
                            Fixed(box.max.x(), 2) + ", y " + Fixed(box.min.y(), 2) + ".." +
                            Fixed(box.max.y(), 2) + ")");
  if (geometry::Contains(world.obstacles, pose.Translation()))
    BadFlag(flag, text, "lies inside an obstacle");
}

geometry::Pose2 ChoosePose(const world::World& world, const RenderArgs& args) {
  if (args.pose_given) {
    const geometry::Pose2 pose = ParsePoseFlag("--pose", args.pose_text);
    CheckPoseInWorld(world, pose, "--pose", args.pose_text);
    return pose;
  }
  if (!world.start_poses.empty()) return world.start_poses.front();
  const auto picked = world::PickStartPoses(world, 1, kRobotRadiusM, args.seed);
  if (picked.empty())
    throw InputError(args.world_path, "no free start pose for a robot of radius 0.25 m");
  return picked.front();
}

Perception Perceive(const world::World& world, const config::SensorConfig& sensors,
                    const geometry::Pose2& pose, std::uint64_t seed) {
  const sim::LaserSimulator laser(world, sensors.laser);
  Rng rng = MakeRng(seed, 1);
  Perception p;
  p.scan = laser.Scan(pose, rng, 0.0);
  p.fit = perception::LineFitter(sensors.line_fitter).Fit(p.scan);
  p.region = perception::LocalRegionBuilder(sensors.local_region).Build(p.scan, p.fit);
  return p;
}

std::vector<geometry::Segment> LinesInWorld(const perception::LineFitResult& fit,
                                            const geometry::Pose2& pose) {
  std::vector<geometry::Segment> out;
  for (const perception::ScanCluster& c : fit.clusters)
    for (const perception::FittedLine& l : c.lines)
      out.push_back({pose.Transform(l.segment.a), pose.Transform(l.segment.b)});
  return out;
}

std::vector<geometry::Vec2> PointsInWorld(const perception::LaserScan& scan,
                                          const geometry::Pose2& pose) {
  std::vector<geometry::Vec2> out = scan.ReturnPoints();
  for (geometry::Vec2& p : out) p = pose.Transform(p);
  return out;
}

double BandPx(std::size_t legend_items, std::size_t caption_lines) {
  return std::max(viz::LegendHeightPx(legend_items),
                  16.0 + 18.0 * static_cast<double>(caption_lines));
}

// A canvas for `box` with a band on top for the legend and the caption lines.
viz::SvgDocument Canvas(geometry::Box2 box, double px, double margin_m,
                        std::size_t legend_items, std::size_t caption_lines) {
  box.max.y() += BandPx(legend_items, caption_lines) / px;
  return viz::SvgDocument(box, px, margin_m);
}

// Blanks the band (the world drawn under it) and writes the legend and the caption in it.
void Header(viz::SvgDocument& doc, const std::vector<viz::LegendItem>& legend,
            const std::vector<std::string>& lines) {
  viz::Style blank;
  blank.stroke = "none";
  blank.fill = "white";
  doc.RectPx(0.0, 0.0, doc.WidthPx(), BandPx(legend.size(), lines.size()), blank);
  viz::DrawLegend(doc, legend);
  double y = 22.0;
  for (const std::string& line : lines) {
    doc.Caption(viz::LegendWidthPx() + 12.0, y, line, 13.0);
    y += 18.0;
  }
}

std::string SaveIn(const viz::SvgDocument& doc, const std::string& dir, const char* name) {
  const std::string path = (std::filesystem::path(dir) / name).string();
  doc.Save(path);
  return path;
}

std::string RenderWorldSvg(const world::World& world, const geometry::Pose2& pose,
                           const RenderArgs& args) {
  geometry::Box2 box = WorldBox(world);
  box.Expand(pose.Translation());
  const double side = std::max({box.Width(), box.Height(), 1.0});
  const double px =
      args.px_per_m_given ? args.px_per_m : std::clamp(kWorldTargetPx / side, 2.0, 60.0);
  std::vector<viz::LegendItem> legend = {viz::LegendItem::kObstacle, viz::LegendItem::kRobot};
  if (!world.landmarks.empty()) legend.push_back(viz::LegendItem::kLandmark);
  const std::vector<std::string> caption = {
      "world: " + world.name,
      std::to_string(world.obstacles.size()) + " obstacles, " +
          std::to_string(world.landmarks.size()) + " landmarks, " +
          std::to_string(world.start_poses.size()) + " start poses" +
          (world.start_poses.empty() ? "" : " (light blue)"),
      "render pose (dark blue disc): " + PoseText(pose)};
  viz::SvgDocument doc = Canvas(box, px, 1.0, legend.size(), caption.size());
  viz::DrawWorld(doc, world);
  // At a whole-building scale the true radius is a few pixels: draw a marker at least 5 px.
  const double marker_m = std::max(kRobotRadiusM, 5.0 / px);
  for (const geometry::Pose2& s : world.start_poses) viz::DrawRobot(doc, s, marker_m, "#9ecae1");
  viz::DrawRobot(doc, pose, marker_m);
  Header(doc, legend, caption);
  return SaveIn(doc, args.out_dir, "world.svg");
}

std::string RenderScanSvg(const world::World& world, const geometry::Pose2& pose,
                          const Perception& p, const RenderArgs& args) {
  // The sensor's reach around the robot, cut to the world's box (a long-range sensor in a
  // small building needs no empty yard around it).
  const double reach = p.scan.range_max + 0.5;
  geometry::Box2 box{pose.Translation() - geometry::Vec2(reach, reach),
                     pose.Translation() + geometry::Vec2(reach, reach)};
  const geometry::Box2 world_box = WorldBox(world);
  box.min = box.min.cwiseMax(world_box.min - geometry::Vec2(0.5, 0.5));
  box.max = box.max.cwiseMin(world_box.max + geometry::Vec2(0.5, 0.5));
  const double side = std::max({box.Width(), box.Height(), 1.0});
  const double px = args.px_per_m_given ? args.px_per_m
                                        : std::min(kScanPxPerM, kWorldTargetPx / side);
  const geometry::LabelledPolygon region = geometry::Transform(p.region.polygon, pose);
  const std::vector<viz::LegendItem> legend = {
      viz::LegendItem::kObstacle,   viz::LegendItem::kRegion,     viz::LegendItem::kFullEdge,
      viz::LegendItem::kFreeEdge,   viz::LegendItem::kFittedLine, viz::LegendItem::kLaserPoint,
      viz::LegendItem::kRobot};
  const std::vector<std::string> caption = {
      "world: " + world.name, "pose: " + PoseText(pose),
      std::to_string(p.fit.NumLines()) + " fitted lines, " + std::to_string(p.region.corners) +
          " corners; region " + perception::ToString(p.region.status),
      "FULL " + Fixed(geometry::LengthOfKind(region, geometry::EdgeKind::kFull), 1) +
          " m (blue), FREE " + Fixed(geometry::LengthOfKind(region, geometry::EdgeKind::kFree), 1) +
          " m (red)"};
  viz::SvgDocument doc = Canvas(box, px, 0.5, legend.size(), caption.size());
  viz::DrawWorld(doc, world);
  viz::DrawRegionFill(doc, region);
  viz::DrawSegments(doc, LinesInWorld(p.fit, pose));
  viz::DrawLabelledEdges(doc, region);
  viz::DrawPoints(doc, PointsInWorld(p.scan, pose));
  viz::DrawRobot(doc, pose, kRobotRadiusM);
  Header(doc, legend, caption);
  return SaveIn(doc, args.out_dir, "scan.svg");
}

int RunRender(const RenderArgs& args) {
  if (args.px_per_m_given &&
      !(std::isfinite(args.px_per_m) && args.px_per_m > 0.0 && args.px_per_m <= kMaxPxPerM))
    BadFlag("--px-per-m", Fixed(args.px_per_m, -1), "must be in (0, 1000] pixels per metre");
  const config::SensorConfig sensors =
      args.config_path.empty() ? config::SensorConfig{} : config::LoadSensorConfig(args.config_path);
  world::World world = world::LoadWorld(args.world_path);
  if (world.name.empty()) world.name = std::filesystem::path(args.world_path).stem().string();
  const geometry::Pose2 pose = ChoosePose(world, args);
  const Perception p = Perceive(world, sensors, pose, args.seed);
  PrepareOutputDir(args.out_dir);
  const std::string world_svg = RenderWorldSvg(world, pose, args);
  const std::string scan_svg = RenderScanSvg(world, pose, p, args);
  spdlog::info("render: world '{}', pose {}: {} returns, {} lines, region {}", world.name,
               PoseText(pose), p.scan.ReturnPoints().size(), p.fit.NumLines(),
               perception::ToString(p.region.status));
  spdlog::info("render: wrote {}", world_svg);
  spdlog::info("render: wrote {}", scan_svg);
  return 0;
}

}  // namespace

void AddRenderVerb(CLI::App& app, VerbRunner& run) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand(
      "render", "Draw a world (world.svg) and one simulated scan with its labelled region (scan.svg)");
  cmd->add_option("--world", args->world_path, "world file (.yaml, .world/.sdf, .json)")->required();
  cmd->add_option("--out", args->out_dir, "output directory")->required();
  auto* pose = cmd->add_option(
      "--pose", args->pose_text,
      "sensor pose X,Y,THETA (m, m, rad); default: the world's first start pose, else a "
      "picked one");
  cmd->add_option("--config", args->config_path, "sensor configuration YAML");
  cmd->add_option("--seed", args->seed, "seed for the picked pose and the laser noise")
      ->capture_default_str();
  auto* px = cmd->add_option("--px-per-m", args->px_per_m,
                             "scale; default 40 for the scan, the world fitted to ~1400 px");
  cmd->callback([&run, args, pose, px] {
    args->pose_given = pose->count() > 0;
    args->px_per_m_given = px->count() > 0;
    run = [args] { return RunRender(*args); };
  });
}

}  // namespace fleetmap::cli
