// `fleetmap scan`: replays a real CARMEN log (Radish "-corrected" logs) through line fitting
// (paper 3.2) and scan matching by the partial Hausdorff distance (paper 3.3), ARCHITECTURE.md
// "Command-line and output contract". Every scan is line-fitted; every consecutive pair is
// matched, the model being the previous scan (or the previous --model-scans scans) placed by its
// logged pose and the guess the current logged pose perturbed (seeded); the error is the matched
// pose against the logged one.
// As that error also holds the logged poses' own error, a reference-free figure is added: the
// loop closure of three matches, (i-2 -> i-1) then (i-1 -> i) against a direct (i-2 -> i).
// Writes DIR/scan_metrics.json, DIR/scan_first.svg, DIR/trajectory.svg, DIR/match_errors.svg.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <string>
#include <system_error>
#include <unordered_set>
#include <vector>

#include "shared/common/errors.hpp"
#include "shared/common/rng.hpp"
#include "shared/io/carmen_log.hpp"
#include "shared/perception/line_fitter.hpp"
#include "shared/perception/scan_matcher.hpp"
#include "shared/viz/scene.hpp"
#include "tools/fleetmap/output_files.hpp"
#include "tools/fleetmap/verbs.hpp"

namespace fleetmap::cli {
namespace {

using geometry::Pose2;
using geometry::Vec2;
using Clock = std::chrono::steady_clock;
using Log = std::vector<io::CarmenScan>;

struct ScanArgs {
  std::string log_path;
  std::string out_dir;
  std::size_t max_scans = 0;  // 0: all
  std::uint64_t seed = 1;
  double perturb_m = 0.2;
  double perturb_deg = 5.0;
  std::string beam_layout = "carmen";  // io::CarmenBeamLayout: carmen | span
  std::size_t model_scans = 1;  // scans before the matched one that form the model
};

struct Quantiles {
  double median = 0.0, p90 = 0.0, max = 0.0;
};

Quantiles Summarise(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) { return v[std::size_t(std::lround(q * double(v.size() - 1)))]; };
  return {at(0.5), at(0.9), v.back()};
}

struct FitStats {
  double lines_per_scan = 0.0;
  double rms_residual_m = 0.0;  // mean over scans that have lines
  double scans_per_s = 0.0;
  perception::LineFitResult first;
};

// Line fitting of every scan; throughput timed over repeated passes until >= 0.5 s.
FitStats FitAll(const Log& log) {
  const perception::LineFitter fitter;
  FitStats stats;
  std::size_t lines = 0, with_lines = 0;
  for (const auto& s : log) {
    const perception::LineFitResult fit = fitter.Fit(s.scan);
    lines += fit.NumLines();
    if (fit.NumLines() > 0) { stats.rms_residual_m += fit.MeanRmsResidual(); ++with_lines; }
  }
  stats.lines_per_scan = double(lines) / double(log.size());
  if (with_lines > 0) stats.rms_residual_m /= double(with_lines);
  stats.first = fitter.Fit(log.front().scan);
  std::size_t fitted = 0, sink = 0;
  const auto start = Clock::now();
  double elapsed = 0.0;
  do {
    for (const auto& s : log) sink += fitter.Fit(s.scan).NumLines();
    fitted += log.size();
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < 0.5);
  stats.scans_per_s = double(fitted) / elapsed;
  spdlog::debug("scan: {} lines in the timing passes", sink);
  return stats;
}

struct MatchStats {
  std::vector<double> error_m, error_rad, ms;
  std::vector<double> closure_m, closure_rad;  // per triple whose three matches are ok
  std::vector<Pose2> matched;  // per pair (not chained)
  std::map<std::string, std::size_t> refused;
};

Pose2 Perturb(const Pose2& p, double max_m, double max_rad, Rng& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double dx = 0.0, dy = 0.0;
  do { dx = u(rng); dy = u(rng); } while (dx * dx + dy * dy > 1.0);
  return {p.x + max_m * dx, p.y + max_m * dy, geometry::NormalizeAngle(p.theta + max_rad * u(rng))};
}

std::vector<Vec2> ToWorld(const std::vector<Vec2>& pts, const Pose2& pose) {
  std::vector<Vec2> out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.push_back(pose.Transform(p));
  return out;
}

perception::MatchResult MatchTo(const perception::ScanMatcher& matcher, const io::CarmenScan& model_scan,
                                const io::CarmenScan& scan, const Pose2& guess) {
  return matcher.Match(scan.scan.ReturnPoints(), ToWorld(model_scan.scan.ReturnPoints(), model_scan.pose), guess);
}

// Loop closure at scan i (i >= 2): A = (i-2 -> i-1) and B = (i-1 -> i) from the pair matches,
// C = (i-2 -> i) matched here, each relative to its model's logged pose; C^-1 A B is the
// matcher's own inconsistency, whatever the logged poses' error.
void AddClosure(const perception::ScanMatcher& matcher, const Log& log, std::size_t i,
                const std::vector<perception::MatchResult>& pairs, const ScanArgs& args, Rng& rng,
                MatchStats* stats) {
  const perception::MatchResult& a = pairs[i - 2];
  const perception::MatchResult& b = pairs[i - 1];
  const Pose2 guess = Perturb(log[i].pose, args.perturb_m, args.perturb_deg * std::numbers::pi / 180, rng);
  const perception::MatchResult c = MatchTo(matcher, log[i - 2], log[i], guess);
  if (!a.ok() || !b.ok() || !c.ok()) return;
  const Pose2 loop = geometry::Between(geometry::Between(log[i - 2].pose, c.pose),
                                       geometry::Between(log[i - 2].pose, a.pose)
                                           .Compose(geometry::Between(log[i - 1].pose, b.pose)));
  stats->closure_m.push_back(std::hypot(loop.x, loop.y));
  stats->closure_rad.push_back(std::abs(geometry::NormalizeAngle(loop.theta)));
}

MatchStats MatchPairs(const Log& log, const ScanArgs& args) {
  const perception::ScanMatcher matcher;
  Rng rng = MakeRng(args.seed, 33), closure_rng = MakeRng(args.seed, 34);
  MatchStats stats;
  std::vector<perception::MatchResult> results;
  const std::size_t pairs = log.size() - 1;
  for (std::size_t i = 1; i < log.size(); ++i) {
    const Pose2 guess = Perturb(log[i].pose, args.perturb_m, args.perturb_deg * std::numbers::pi / 180, rng);
    const auto scan = log[i].scan.ReturnPoints();
    std::vector<Vec2> model;
    for (std::size_t k = i - std::min(i, args.model_scans); k < i; ++k) {
      const auto pts = ToWorld(log[k].scan.ReturnPoints(), log[k].pose);
      model.insert(model.end(), pts.begin(), pts.end());
    }
    const auto t0 = Clock::now();
    const perception::MatchResult r = matcher.Match(scan, model, guess);
    stats.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!r.ok()) ++stats.refused[perception::ToString(r.status)];
    results.push_back(r);
    stats.matched.push_back(r.pose);
    stats.error_m.push_back(std::hypot(r.pose.x - log[i].pose.x, r.pose.y - log[i].pose.y));
    stats.error_rad.push_back(std::abs(geometry::NormalizeAngle(r.pose.theta - log[i].pose.theta)));
    if (i >= 2) AddClosure(matcher, log, i, results, args, closure_rng, &stats);
    if (i * 10 / pairs > (i - 1) * 10 / pairs)
      spdlog::info("scan: matched {}/{} pairs ({}%)", i, pairs, 100 * i / pairs);
  }
  return stats;
}

nlohmann::json ToJson(const Quantiles& q, bool with_max = true) {
  nlohmann::json j{{"median", q.median}, {"p90", q.p90}};
  if (with_max) j["max"] = q.max;
  return j;
}

nlohmann::json MetricsJson(const ScanArgs& args, const Log& log, const FitStats& fit, const MatchStats& m) {
  nlohmann::json refused = nlohmann::json::object();
  for (const auto status : {perception::MatchStatus::kTooFewPoints, perception::MatchStatus::kInsufficientOverlap,
                            perception::MatchStatus::kNotConverged}) {
    const auto it = m.refused.find(perception::ToString(status));
    refused[perception::ToString(status)] = it == m.refused.end() ? 0 : it->second;
  }
  return {{"log", args.log_path},
          {"scans", log.size()},
          {"model_scans", args.model_scans},
          {"pairs", m.error_m.size()},
          {"lines_per_scan", fit.lines_per_scan},
          {"rms_residual_m", fit.rms_residual_m},
          {"match_error_m", ToJson(Summarise(m.error_m))},
          {"match_error_rad", ToJson(Summarise(m.error_rad))},
          {"match_closure_m", ToJson(Summarise(m.closure_m))},
          {"match_closure_rad", ToJson(Summarise(m.closure_rad))},
          {"match_closures", m.closure_m.size()},
          {"fit_scans_per_s", fit.scans_per_s},
          {"match_ms", ToJson(Summarise(m.ms), false)},
          {"refused", refused}};
}

std::string OutPath(const ScanArgs& args, const std::string& name) {
  return (std::filesystem::path(args.out_dir) / name).string();
}

geometry::Box2 BoxOf(const std::vector<Vec2>& pts) {
  geometry::Box2 box = geometry::Box2::Empty();
  for (const Vec2& p : pts) box.Expand(p);
  return box;
}

// Pixels per metre that fit the box's larger side into about `target_px`.
double Scale(const geometry::Box2& box, double target_px) {
  return std::clamp(target_px / std::max({box.Width(), box.Height(), 1.0}), 5.0, 200.0);
}

// The first scan in its robot frame: returns, fitted lines (paper 3.2), the robot.
void WriteFirstScanSvg(const ScanArgs& args, const Log& log, const FitStats& fit) {
  const auto pts = log.front().scan.ReturnPoints();
  geometry::Box2 box = BoxOf(pts);
  box.Expand(Vec2(0.0, 0.0));
  const double px_per_m = Scale(box, 1200.0);
  viz::SvgDocument doc(box, px_per_m, 0.5);
  std::vector<geometry::Segment> segments;
  for (const auto& cluster : fit.first.clusters)
    for (const auto& line : cluster.lines) segments.push_back(line.segment);
  viz::DrawPoints(doc, pts, "#222222", std::max(0.03, 2.0 / px_per_m));
  viz::DrawSegments(doc, segments);
  viz::DrawRobot(doc, {}, 0.25);
  doc.Caption(10, 20, std::filesystem::path(args.log_path).filename().string() + ": first scan, " +
                          std::to_string(pts.size()) + " returns, " + std::to_string(segments.size()) +
                          " fitted lines (robot frame)");
  doc.Save(OutPath(args, "scan_first.svg"));
}

// The map the log implies: every return placed by its logged pose, thinned to one point per
// cell (5 cm, coarser when that would exceed ~60k points), and the logged trajectory.
std::vector<Vec2> ThinnedMap(const Log& log) {
  std::vector<Vec2> all;
  for (const auto& s : log) {
    const auto pts = ToWorld(s.scan.ReturnPoints(), s.pose);
    all.insert(all.end(), pts.begin(), pts.end());
  }
  for (double cell = 0.05;; cell *= 1.5) {
    std::unordered_set<std::int64_t> seen;
    std::vector<Vec2> kept;
    for (const Vec2& p : all) {
      const auto key = (std::int64_t(std::floor(p.x() / cell)) << 32) ^ std::int64_t(std::floor(p.y() / cell) + (1LL << 31));
      if (seen.insert(key).second) kept.push_back(p);
    }
    if (kept.size() <= 60000) return kept;
  }
}

void WriteTrajectorySvg(const ScanArgs& args, const Log& log) {
  const auto map = ThinnedMap(log);
  std::vector<Vec2> path;
  for (const auto& s : log) path.push_back(s.pose.Translation());
  geometry::Box2 box = BoxOf(map);
  box.Expand(BoxOf(path));
  viz::SvgDocument doc(box, Scale(box, 1400.0), 1.0);
  viz::DrawPoints(doc, map, "#555555", 0.025);
  viz::DrawTrajectory(doc, path);
  viz::DrawRobot(doc, log.front().pose, 0.25);
  doc.Caption(10, 20, std::filesystem::path(args.log_path).filename().string() +
                          ": returns placed by the logged poses, logged trajectory (brown)");
  doc.Save(OutPath(args, "trajectory.svg"));
}

// Histogram of the translational match errors, 5 mm bins up to 10 cm (last bin: beyond).
void WriteErrorHistogramSvg(const ScanArgs& args, const MatchStats& m) {
  constexpr int kBins = 21;
  constexpr double kBinM = 0.005, kW = 680, kH = 360, kLeft = 50, kBottom = 320, kBarW = 26;
  std::vector<std::size_t> count(kBins, 0);
  for (double e : m.error_m) ++count[std::size_t(std::min(kBins - 1.0, std::floor(e / kBinM)))];
  const double peak = double(std::max<std::size_t>(1, *std::max_element(count.begin(), count.end())));
  viz::SvgDocument doc({{0.0, 0.0}, {kW, kH}}, 1.0, 0.0);
  viz::Style bar;
  bar.fill = "#1f77b4";
  bar.stroke = "none";
  for (int b = 0; b < kBins; ++b) {
    const double h = 260.0 * double(count[std::size_t(b)]) / peak;
    doc.RectPx(kLeft + b * (kBarW + 2), kBottom - h, kBarW, h, bar);
    if (b % 4 == 0) doc.Caption(kLeft + b * (kBarW + 2), kBottom + 16, std::to_string(b * 5) + "mm", 10);
  }
  doc.LinePx(kLeft - 4, kBottom, kLeft + kBins * (kBarW + 2), kBottom, viz::Style{});
  const Quantiles q = Summarise(m.error_m);
  doc.Caption(10, 20, "translational match error per pair (" + std::to_string(m.error_m.size()) +
                          " pairs, median " + std::to_string(q.median * 100).substr(0, 4) + " cm, last bin >= 10 cm)");
  doc.Save(OutPath(args, "match_errors.svg"));
}
int RunScan(const ScanArgs& args) {
  if (!(args.perturb_m >= 0.0) || !(args.perturb_deg >= 0.0))
    throw ConfigError("--perturb-m and --perturb-deg must be >= 0");
  io::CarmenReadOptions read;
  read.max_scans = args.max_scans;
  if (args.beam_layout == "span") read.beam_layout = io::CarmenBeamLayout::kSpanFieldOfView;
  else if (args.beam_layout != "carmen") throw ConfigError("--beam-layout must be 'carmen' or 'span'");
  const Log log = io::ReadCarmenLog(args.log_path, read);
  if (log.size() < 2) throw InputError(args.log_path, "need at least two FLASER scans to match");
  PrepareOutputDir(args.out_dir);
  spdlog::info("scan: {}: {} scans, {} beams each", args.log_path, log.size(), log.front().scan.size());
  const FitStats fit = FitAll(log);
  spdlog::info("scan: line fitting {:.2f} lines/scan, {:.0f} scans/s", fit.lines_per_scan, fit.scans_per_s);
  const MatchStats match = MatchPairs(log, args);
  const nlohmann::json metrics = MetricsJson(args, log, fit, match);
  WriteJsonFile(OutPath(args, "scan_metrics.json"), metrics);
  WriteFirstScanSvg(args, log, fit);
  WriteTrajectorySvg(args, log);
  WriteErrorHistogramSvg(args, match);
  spdlog::info("scan: match error median {:.4f} m, {:.3f} deg; {} ms per match (median)",
               double(metrics["match_error_m"]["median"]),
               double(metrics["match_error_rad"]["median"]) * 180 / std::numbers::pi,
               double(metrics["match_ms"]["median"]));
  spdlog::info("scan: loop closure of three matches median {:.4f} m, {:.3f} deg (reference-free)",
               double(metrics["match_closure_m"]["median"]),
               double(metrics["match_closure_rad"]["median"]) * 180 / std::numbers::pi);
  spdlog::info("scan: wrote {}", OutPath(args, "scan_metrics.json"));
  return 0;
}

}  // namespace

void AddScanVerb(CLI::App& app, VerbRunner& run) {
  auto args = std::make_shared<ScanArgs>();
  auto* cmd = app.add_subcommand(
      "scan", "Replay a CARMEN log through line fitting and scan matching (scan_metrics.json, SVGs)");
  cmd->add_option("--log", args->log_path, "CARMEN log, plain or .gz (FLASER lines)")->required();
  cmd->add_option("--out", args->out_dir, "output directory (created if missing)")->required();
  cmd->add_option("--max-scans", args->max_scans, "read at most N scans; 0: all")->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the initial-guess perturbation")->capture_default_str();
  cmd->add_option("--perturb-m", args->perturb_m, "largest guess offset, metres")->capture_default_str();
  cmd->add_option("--perturb-deg", args->perturb_deg, "largest guess rotation, degrees")->capture_default_str();
  cmd->add_option("--beam-layout", args->beam_layout,
                  "FLASER beam angles: carmen (CARMEN's SICK steps) or span (fov/(n-1))")->capture_default_str();
  cmd->add_option("--model-scans", args->model_scans,
                  "scans before the matched one, placed by their logged poses, that form the model")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{50}));
  cmd->callback([&run, args] { run = [args] { return RunScan(*args); }; });
}

}  // namespace fleetmap::cli
