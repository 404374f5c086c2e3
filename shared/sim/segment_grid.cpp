#include "shared/sim/segment_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace fleetmap::sim {
namespace {

using geometry::Box2;
using geometry::Segment;
using geometry::Vec2;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxCellsPerSide = 2048;

// Liang-Barsky clipping of the parametric line origin + t * d, t in [t0, t1], against the
// box; on success [t0, t1] is narrowed to the part inside the box (borders included).
bool ClipToBox(const Vec2& origin, const Vec2& d, const Box2& box, double& t0, double& t1) {
  for (int k = 0; k < 2; ++k) {
    const double p[2] = {-d[k], d[k]};
    const double q[2] = {origin[k] - box.min[k], box.max[k] - origin[k]};
    for (int side = 0; side < 2; ++side) {
      if (p[side] == 0.0) {
        if (q[side] < 0.0) return false;
        continue;
      }
      const double r = q[side] / p[side];
      if (p[side] < 0.0) {
        t0 = std::max(t0, r);
      } else {
        t1 = std::min(t1, r);
      }
      if (t0 > t1) return false;
    }
  }
  return true;
}

bool SegmentTouchesBox(const Segment& s, const Box2& box) {
  double t0 = 0.0, t1 = 1.0;
  return ClipToBox(s.a, s.b - s.a, box, t0, t1);
}

std::size_t ClampIndex(double v, std::size_t n) {
  if (!(v > 0.0)) return 0;
  if (v >= double(n)) return n - 1;
  return static_cast<std::size_t>(v);
}

}  // namespace

SegmentGrid::SegmentGrid(std::vector<Segment> segments, double cell_size_m)
    : segments_(std::move(segments)), cell_(cell_size_m) {
  for (const Segment& s : segments_) {
    if (!s.a.allFinite() || !s.b.allFinite())
      throw std::invalid_argument("SegmentGrid: non-finite segment end point");
    box_.Expand(s.a);
    box_.Expand(s.b);
  }
  if (segments_.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("SegmentGrid: too many segments");
  Build();
}

Box2 SegmentGrid::CellBox(std::size_t col, std::size_t row, double inflate) const {
  Box2 b;
  b.min = box_.min + Vec2(double(col) * cell_ - inflate, double(row) * cell_ - inflate);
  b.max = box_.min + Vec2(double(col + 1) * cell_ + inflate, double(row + 1) * cell_ + inflate);
  return b;
}

void SegmentGrid::Build() {
  if (segments_.empty()) return;
  const double scale = std::max({1.0, box_.min.cwiseAbs().maxCoeff(), box_.max.cwiseAbs().maxCoeff()});
  inflate_ = 1e-9 * scale;
  box_.min -= Vec2::Constant(4.0 * inflate_);
  box_.max += Vec2::Constant(4.0 * inflate_);
  const double extent = std::max(box_.Width(), box_.Height());
  if (!(cell_ > 0.0)) cell_ = std::sqrt(box_.Width() * box_.Height() / double(segments_.size()));
  cell_ = std::max(cell_, extent / double(kMaxCellsPerSide));
  cols_ = std::max<std::size_t>(1, std::size_t(std::ceil(box_.Width() / cell_)));
  rows_ = std::max<std::size_t>(1, std::size_t(std::ceil(box_.Height() / cell_)));

  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (cell, segment)
  for (std::uint32_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    const Vec2 lo = s.a.cwiseMin(s.b) - box_.min - Vec2::Constant(inflate_);
    const Vec2 hi = s.a.cwiseMax(s.b) - box_.min + Vec2::Constant(inflate_);
    for (std::size_t r = ClampIndex(lo.y() / cell_, rows_); r <= ClampIndex(hi.y() / cell_, rows_); ++r)
      for (std::size_t c = ClampIndex(lo.x() / cell_, cols_); c <= ClampIndex(hi.x() / cell_, cols_); ++c)
        if (SegmentTouchesBox(s, CellBox(c, r, inflate_)))
          pairs.emplace_back(std::uint32_t(CellIndex(c, r)), i);
  }
  starts_.assign(cols_ * rows_ + 1, 0);
  for (const auto& p : pairs) ++starts_[p.first + 1];
  for (std::size_t c = 0; c + 1 < starts_.size(); ++c) starts_[c + 1] += starts_[c];
  items_.resize(pairs.size());
  std::vector<std::uint32_t> fill(starts_.begin(), starts_.end() - 1);
  for (const auto& p : pairs) items_[fill[p.first]++] = p.second;
}

double SegmentGrid::CastRay(const Vec2& origin, const Vec2& dir, double max_range) const {
  if (!origin.allFinite() || !dir.allFinite() || dir.squaredNorm() == 0.0)
    throw std::invalid_argument("SegmentGrid::CastRay: non-finite origin or direction");
  if (!(max_range >= 0.0)) throw std::invalid_argument("SegmentGrid::CastRay: max_range < 0");
  if (segments_.empty()) return max_range;
  double t0 = 0.0, t1 = max_range;
  if (!ClipToBox(origin, dir, box_, t0, t1)) return max_range;
  return Traverse(origin, dir, t0, t1, max_range);
}

double SegmentGrid::Traverse(const Vec2& origin, const Vec2& dir, double t_enter,
                             double t_leave, double max_range) const {
  const Vec2 start = origin + t_enter * dir - box_.min;
  long col = long(ClampIndex(start.x() / cell_, cols_));
  long row = long(ClampIndex(start.y() / cell_, rows_));
  const int step_x = (dir.x() > 0.0) - (dir.x() < 0.0);
  const int step_y = (dir.y() > 0.0) - (dir.y() < 0.0);
  double best = max_range;
  for (;;) {
    const std::size_t cell = CellIndex(std::size_t(col), std::size_t(row));
    for (std::uint32_t k = starts_[cell]; k < starts_[cell + 1]; ++k) {
      const auto hit = geometry::RayHit(origin, dir, segments_[items_[k]]);
      if (hit && *hit < best) best = *hit;
    }
    // Cell borders are recomputed from the index (no accumulated drift).
    const double next_x = step_x == 0 ? kInf
        : (box_.min.x() + double(col + (step_x > 0)) * cell_ - origin.x()) / dir.x();
    const double next_y = step_y == 0 ? kInf
        : (box_.min.y() + double(row + (step_y > 0)) * cell_ - origin.y()) / dir.y();
    const double t_exit = std::min(next_x, next_y);
    if (best <= t_exit || t_exit >= t_leave) break;
    if (next_x < next_y) {
      col += step_x;
    } else {
      row += step_y;
    }
    if (col < 0 || row < 0 || col >= long(cols_) || row >= long(rows_)) break;
  }
  return best;
}

}  // namespace fleetmap::sim
