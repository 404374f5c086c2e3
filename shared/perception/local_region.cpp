// The local labelled visibility region of one scan, paper section 3.2 (see local_region.hpp).
// Every vertex lies on or between the rays of consecutive beams, in bearing order, so the
// polygon is star-shaped from the robot and simple by construction; a final check drops
// near-duplicate vertices and rejects (kDegenerate) anything that still fails Validate.
#include "shared/perception/local_region.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace fleetmap::perception {
namespace {

using geometry::EdgeKind;
using geometry::Vec2;

constexpr double kDuplicateEps = 1e-6;   // metres
constexpr double kCollinearEps = 1e-9;   // metres
constexpr double kMinBlockedRange = 0.01;  // where an invalid (too short) reading blocks a beam

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 Dir(double bearing) { return {std::cos(bearing), std::sin(bearing)}; }

// A vertex under construction with the label of the edge arriving at it.
struct Vertex {
  Vec2 p;
  EdgeKind in;
};

// A fitted line placed in walk order: beams pf..pl (walk positions), end points p and q.
struct Placed {
  std::size_t pf = 0, pl = 0, cluster = 0;
  Vec2 p, q;
  bool link_next = false;    // a FULL junction with the next line (corner or neighbour beams)
  bool corner_next = false;  // q is the intersection with the next line (beams between skipped)
};

// Up to this many returns between two lines of one cluster may be bridged by their corner.
constexpr std::size_t kMaxCornerGapBeams = 2;

class RegionPass {
 public:
  RegionPass(const LaserScan& scan, const LineFitResult& fit, const LocalRegionOptions& o,
             double range_limit, double trusted_range)
      : scan_(scan), fit_(fit), o_(o), limit_(range_limit), free_(trusted_range),
        n_(scan.size()), full_(IsFullCircle(scan)) {}
  LocalRegion Run();

 private:
  double Beta(std::size_t k) const {
    return scan_.angle_min + scan_.angle_increment * double(start_ + k);
  }
  std::size_t Idx(std::size_t k) const { return (start_ + k) % n_; }
  void PlaceLines();
  void JoinCorners(Placed& a, Placed& b, std::size_t gap) const;
  std::size_t CountCorners() const;
  double FreeRange(std::size_t k) const;
  void Push(const Vec2& p, EdgeKind in) { out_.push_back({p, in}); }
  void Arc(double from, double to);
  void EmitLine(const Placed& line, EdgeKind join);
  std::size_t EmitUncovered(std::size_t k, std::size_t end);
  EdgeKind JoinKind(std::size_t j) const;
  bool WrapsClosed() const;
  void CloseSeam(std::size_t first);
  void TurnAtDepthSteps();

  const LaserScan& scan_;
  const LineFitResult& fit_;
  const LocalRegionOptions& o_;
  double limit_;  // fitted lines are cut here
  double free_;   // free space without a line is trusted this far (<= limit_, TrustedRange)
  std::size_t n_;
  bool full_;
  std::size_t start_ = 0;
  std::vector<Placed> lines_;
  std::vector<Vertex> out_;
};

void RegionPass::PlaceLines() {
  if (full_ && !fit_.clusters.empty() && !fit_.clusters.front().lines.empty())
    start_ = fit_.clusters.front().lines.front().first_index % n_;
  for (std::size_t c = 0; c < fit_.clusters.size(); ++c)
    for (const FittedLine& l : fit_.clusters[c].lines) {
      if (l.first_index >= n_ || l.last_index >= n_)
        throw std::invalid_argument("LocalRegionBuilder: line beam index outside the scan");
      Placed p;
      p.pf = (l.first_index + n_ - start_) % n_;
      p.pl = (l.last_index + n_ - start_) % n_;
      p.cluster = c;
      if (p.pl <= p.pf || (!lines_.empty() && p.pf <= lines_.back().pl))
        throw std::invalid_argument("LocalRegionBuilder: fitted lines out of bearing order");
      // End points on their beam rays, so that every vertex keeps its angular slot.
      p.p = l.segment.a.norm() * Dir(Beta(p.pf));
      p.q = l.segment.b.norm() * Dir(Beta(p.pl));
      if (!p.p.allFinite() || !p.q.allFinite())
        throw std::invalid_argument("LocalRegionBuilder: non-finite fitted line");
      lines_.push_back(p);
    }
  for (std::size_t j = 0; j + 1 < lines_.size(); ++j)
    if (lines_[j].cluster == lines_[j + 1].cluster)
      JoinCorners(lines_[j], lines_[j + 1], lines_[j + 1].pf - lines_[j].pl - 1);
  if (full_ && lines_.size() >= 2 && lines_.back().cluster == lines_.front().cluster)
    JoinCorners(lines_.back(), lines_.front(), n_ - 1 - lines_.back().pl);
}

// A closed room seen in a full scan: the last line meets the first across the scan's seam.
bool RegionPass::WrapsClosed() const {
  return full_ && lines_.size() >= 2 && lines_.back().link_next;
}

// Lines of one cluster separated by at most kMaxCornerGapBeams returns meet at their
// intersection when it lies between their rays and near both ends (a wall corner). Lines on
// neighbouring beams without such a corner are still linked by a short FULL edge.
void RegionPass::JoinCorners(Placed& a, Placed& b, std::size_t gap) const {
  if (gap > kMaxCornerGapBeams) return;
  const Vec2 da = a.q - a.p, db = b.q - b.p;
  const double denom = Cross(da, db);
  a.link_next = gap == 0;
  if (std::abs(denom) < 1e-12 * da.norm() * db.norm()) return;
  const Vec2 c = a.p + da * (Cross(b.p - a.p, db) / denom);
  const double reach = 2.0 * (a.q - b.p).norm() + 0.05;
  const bool between = Cross(a.q, c) > 0.0 && Cross(c, b.p) > 0.0 && a.q.dot(c) > 0.0;
  if (between && c.allFinite() && (c - a.q).norm() <= reach && (c - b.p).norm() <= reach) {
    a.q = c;
    b.p = c;
    a.link_next = a.corner_next = true;
  }
}

std::size_t RegionPass::CountCorners() const {
  std::size_t corners = 0;
  for (std::size_t j = 0; j < lines_.size(); ++j) {
    const bool last = j + 1 == lines_.size();
    if (last && !WrapsClosed()) break;
    const Placed& a = lines_[j];
    const Placed& b = lines_[last ? 0 : j + 1];
    if (!a.link_next || a.q.norm() > limit_) continue;
    const Vec2 da = a.q - a.p, db = b.q - b.p;
    if (std::abs(std::atan2(Cross(da, db), da.dot(db))) > o_.corner_min_angle_rad) ++corners;
  }
  return corners;
}

// How far beam k (not on a fitted line) shows free space: to its return, to the trusted range
// when nothing came back, or only a centimetre when the reading is invalid (too short).
double RegionPass::FreeRange(std::size_t k) const {
  const std::size_t i = Idx(k);
  const double r = scan_.ranges[i];
  if (std::isnan(r) || r >= scan_.range_max || r > kMaxUsableRangeM) return free_;
  const double min_valid = std::isfinite(scan_.range_min) ? scan_.range_min : 0.0;
  if (r < std::max({min_valid, kMinUsableRangeM, 0.0}))
    return std::min(free_, std::max(min_valid, kMinBlockedRange));
  return std::min(r, free_);
}

// Arc at the trusted range from the last vertex (already at bearing `from`) to bearing `to`.
void RegionPass::Arc(double from, double to) {
  if (!(to > from)) return;
  const auto steps = std::size_t(std::ceil((to - from) / o_.arc_step_rad));
  for (std::size_t s = 1; s <= steps; ++s)
    Push(free_ * Dir(from + (to - from) * double(s) / double(steps)), EdgeKind::kFree);
}

// A FULL line, cut where it leaves the range-limit disc (the rest becomes FREE arc).
void RegionPass::EmitLine(const Placed& line, EdgeKind join) {
  const double ref = Beta(line.pf);
  auto bearing = [ref](const Vec2& v) {
    return ref + geometry::NormalizeAngle(std::atan2(v.y(), v.x()) - ref);
  };
  const Vec2 d = line.q - line.p;
  const double a = d.squaredNorm(), b = line.p.dot(d), c = line.p.squaredNorm() - limit_ * limit_;
  const double disc = b * b - a * c;
  double s0 = 1.0, s1 = 0.0;  // the part of the segment inside the disc
  if (disc >= 0.0 && a > 0.0) {
    s0 = std::max(0.0, (-b - std::sqrt(disc)) / a);
    s1 = std::min(1.0, (-b + std::sqrt(disc)) / a);
  }
  if (!(s1 > s0)) {
    Push(free_ * Dir(bearing(line.p)), EdgeKind::kFree);
    Arc(bearing(line.p), bearing(line.q));
    return;
  }
  const Vec2 entry = line.p + s0 * d, exit = line.p + s1 * d;
  if (s0 > 0.0) {
    Push(free_ * Dir(bearing(line.p)), EdgeKind::kFree);
    Arc(bearing(line.p), bearing(entry));
    out_.back().p = entry;
  } else {
    Push(line.p, join);
  }
  Push(exit, EdgeKind::kFull);
  if (s1 < 1.0) Arc(bearing(exit), bearing(line.q));
}

// Beams k.. not covered by a line, up to `end` (exclusive): their free ranges as vertices, runs
// at the range limit as polygonised arcs. Returns the first walk position after the run.
std::size_t RegionPass::EmitUncovered(std::size_t k, std::size_t end) {
  const double r = FreeRange(k);
  Push(r * Dir(Beta(k)), EdgeKind::kFree);
  if (r < free_) return k + 1;
  std::size_t last = k;
  while (last + 1 < end && FreeRange(last + 1) >= free_) ++last;
  Arc(Beta(k), Beta(last));
  return last + 1;
}

// The label of the edge into line j: FULL between neighbouring lines of one cluster.
EdgeKind RegionPass::JoinKind(std::size_t j) const {
  if (j == 0 || out_.empty()) return EdgeKind::kFree;
  const bool inside = out_.back().p.norm() < limit_ && lines_[j].p.norm() < limit_;
  return lines_[j - 1].link_next && inside ? EdgeKind::kFull : EdgeKind::kFree;
}

// Drops near-duplicate vertices, collinear vertices between equal labels, and spikes: vertices
// where the boundary runs out along a line and straight back (a depth-step turn onto the ray of
// a field-of-view side), which have no area and make the ring touch itself. The label of an
// edge travels with the vertex it arrives at, so labels stay aligned; the edge left by a spike
// keeps the label of the one it lies on.
geometry::LabelledRing Clean(std::vector<Vertex> v) {
  for (bool changed = true; changed && v.size() >= 3;) {
    changed = false;
    for (std::size_t i = 0; i < v.size() && v.size() >= 3; ++i) {
      const std::size_t prev = (i + v.size() - 1) % v.size(), next = (i + 1) % v.size();
      const Vec2 in = v[i].p - v[prev].p, out = v[next].p - v[i].p;
      const bool duplicate = in.norm() <= kDuplicateEps;
      const bool collinear =
          v[next].in == v[i].in &&
          geometry::DistanceToSegment(v[i].p, {v[prev].p, v[next].p}) <= kCollinearEps;
      const bool spike = v.size() > 3 && in.dot(out) < 0.0 &&
                         std::abs(Cross(in, out)) <= kCollinearEps * in.norm() * out.norm();
      if (!(duplicate || collinear || spike)) continue;
      if (spike && out.norm() <= in.norm()) v[next].in = v[i].in;  // prev -> next lies on prev -> i
      v.erase(v.begin() + long(i));
      changed = true;
    }
  }
  geometry::LabelledRing ring;
  for (std::size_t i = 0; i < v.size(); ++i) {
    ring.vertices.push_back(v[i].p);
    ring.kinds.push_back(v[(i + 1) % v.size()].in);
  }
  return ring;
}

// Full circle: closes the seam between the last and the first vertex (an arc when both lie on
// the range limit; FULL when a closed room's last line meets its first).
void RegionPass::CloseSeam(std::size_t first) {
  const Vec2 p0 = out_[first].p, pn = out_.back().p;
  const double on_circle = free_ * (1.0 - 1e-9);
  if (p0.norm() >= on_circle && pn.norm() >= on_circle) {
    const double b_last = Beta(n_ - 1);
    const double b_first = Beta(0) + 2.0 * std::numbers::pi;
    const double from = b_last + geometry::NormalizeAngle(std::atan2(pn.y(), pn.x()) - b_last);
    const double to = b_first + geometry::NormalizeAngle(std::atan2(p0.y(), p0.x()) - b_first);
    Arc(from, to);
    if (out_.size() > first + 1 && to > from) out_.pop_back();  // the arc's end is p0 itself
  }
  const bool inside = p0.norm() < limit_ && pn.norm() < limit_;
  out_[first].in = WrapsClosed() && inside ? EdgeKind::kFull : EdgeKind::kFree;
}

// Each FREE edge between vertices on different rays whose ranges differ by more than
// depth_step_m gets a vertex at the nearer range on the farther vertex's ray: the region keeps
// only what the nearer beam saw between the two rays. The vertex keeps the angular order, so
// the polygon stays star-shaped from the robot.
void RegionPass::TurnAtDepthSteps() {
  if (!(o_.depth_step_m > 0.0) || out_.size() < 3) return;
  std::vector<Vertex> turned;
  turned.reserve(out_.size() + out_.size() / 2);
  for (std::size_t i = 0; i < out_.size(); ++i) {
    const Vertex& a = out_[(i + out_.size() - 1) % out_.size()];
    const Vertex& b = out_[i];
    const double ra = a.p.norm(), rb = b.p.norm();
    const bool on_rays = ra > kDuplicateEps && rb > kDuplicateEps &&
                         std::abs(Cross(a.p, b.p)) > kCollinearEps * ra * rb;
    if (b.in == EdgeKind::kFree && on_rays && std::abs(ra - rb) > o_.depth_step_m) {
      const Vec2 turn = rb > ra ? Vec2(b.p * (ra / rb)) : Vec2(a.p * (rb / ra));
      turned.push_back({turn, EdgeKind::kFree});
    }
    turned.push_back(b);
  }
  out_ = std::move(turned);  // Clean drops the spikes of turns onto a field-of-view side
}

LocalRegion RegionPass::Run() {
  LocalRegion region;
  if (n_ == 0) return region;
  PlaceLines();
  if (!full_) Push({0.0, 0.0}, EdgeKind::kFree);  // the closing FOV side arrives here
  const std::size_t first = out_.size();
  for (std::size_t k = 0, j = 0; k < n_;) {
    if (j < lines_.size() && k == lines_[j].pf) {
      EmitLine(lines_[j], JoinKind(j));
      const bool skip = lines_[j].corner_next;  // the corner bridges the beams in between
      k = skip ? (j + 1 < lines_.size() ? lines_[j + 1].pf : n_) : lines_[j].pl + 1;
      ++j;
    } else {
      k = EmitUncovered(k, j < lines_.size() ? lines_[j].pf : n_);
    }
  }
  if (full_) CloseSeam(first);
  TurnAtDepthSteps();
  const bool sensible = std::any_of(out_.begin(), out_.end(), [this](const Vertex& v) {
    return v.p.norm() > o_.min_region_radius_m;
  });
  region.polygon.outer = Clean(out_);
  if (!sensible || geometry::Validate(region.polygon) != geometry::PolygonCheck::kOk) {
    region.polygon = {};
    return region;  // kDegenerate
  }
  region.status =
      fit_.status == FitStatus::kNoReturns ? RegionStatus::kNoReturns : RegionStatus::kOk;
  region.corners = CountCorners();
  const auto& kinds = region.polygon.outer.kinds;
  for (std::size_t i = 0; i < kinds.size(); ++i)
    if (kinds[i] != kinds[(i + kinds.size() - 1) % kinds.size()]) ++region.end_points;
  return region;
}

}  // namespace

const char* ToString(RegionStatus status) {
  switch (status) {
    case RegionStatus::kOk: return "ok";
    case RegionStatus::kNoReturns: return "no returns";
    case RegionStatus::kDegenerate: return "degenerate";
  }
  return "unknown";
}

LocalRegionBuilder::LocalRegionBuilder(LocalRegionOptions options) : options_(options) {
  const auto& o = options_;
  if (!(o.range_limit_m >= 0.0) || !std::isfinite(o.range_limit_m))
    throw std::invalid_argument("LocalRegionBuilder: range_limit_m must be finite and >= 0");
  if (!(o.arc_step_rad >= 1e-3) || !(o.arc_step_rad <= std::numbers::pi / 2))
    throw std::invalid_argument("LocalRegionBuilder: arc_step_rad must be in [1e-3, pi/2]");
  if (!(o.corner_min_angle_rad >= 0.0) || !std::isfinite(o.corner_min_angle_rad) ||
      !(o.min_region_radius_m >= 0.0) || !std::isfinite(o.min_region_radius_m) ||
      !(o.depth_step_m >= 0.0) || !std::isfinite(o.depth_step_m) ||
      !(o.min_obstacle_width_m >= 0.0) || !std::isfinite(o.min_obstacle_width_m))
    throw std::invalid_argument("LocalRegionBuilder: angles, radii, depth_step_m and "
                                "min_obstacle_width_m must be finite, >= 0");
}

namespace {

// The range limit: range_limit_m, or the scan's range_max when it is 0.
double RangeLimit(const LaserScan& scan, const LocalRegionOptions& options) {
  return options.range_limit_m > 0.0 ? options.range_limit_m : scan.range_max;
}

// At most `limit`, and min_obstacle_width_m / angle_increment when that is set.
double Trusted(double limit, const LaserScan& scan, const LocalRegionOptions& options) {
  if (options.min_obstacle_width_m > 0.0 && scan.angle_increment > 0.0)
    return std::min(limit, options.min_obstacle_width_m / scan.angle_increment);
  return limit;
}

}  // namespace

double TrustedRange(const LaserScan& scan, const LocalRegionOptions& options) {
  return Trusted(RangeLimit(scan, options), scan, options);
}

LocalRegion LocalRegionBuilder::Build(const LaserScan& scan, const LineFitResult& fit) const {
  CheckScanGeometry(scan);
  const double limit = RangeLimit(scan, options_);
  if (!(limit > 0.0) || !std::isfinite(limit))
    throw std::invalid_argument("LocalRegionBuilder: range limit (or scan range_max) must be "
                                "positive and finite");
  return RegionPass(scan, fit, options_, limit, Trusted(limit, scan, options_)).Run();
}

}  // namespace fleetmap::perception
