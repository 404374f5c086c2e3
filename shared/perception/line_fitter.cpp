// Line fitting of one laser scan, paper section 3.2 (after Gonzalez-Banos et al. 1999); the
// steps are described in line_fitter.hpp.
#include "shared/perception/line_fitter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace fleetmap::perception {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The line A x + B y = 1 (robot frame) of one piece and how well its returns fit it.
struct LineModel {
  double a = 0.0, b = 0.0, inv_norm = 0.0;
  double max_dist = 0.0, rms = 0.0;
  std::size_t worst = 0;  // walk position of the farthest return
};

// Per-thread scratch: the beam trigonometry (cached while the scan geometry repeats), the
// Cartesian returns and the split stack, so Fit allocates nothing per beam after warm-up.
struct Workspace {
  double table_min = 0.0, table_inc = 0.0;
  std::size_t table_n = 0;
  bool table_valid = false;
  std::vector<double> cos, sin, x, y, r;
  std::vector<unsigned char> ok;
  std::vector<std::pair<std::size_t, std::size_t>> stack;
  struct Piece {
    std::size_t lo, hi;
    LineModel m;
  };
  std::vector<Piece> pieces;
};

Workspace& ThreadWorkspace() {
  thread_local Workspace ws;
  return ws;
}

void LoadScan(const LaserScan& scan, Workspace& ws) {
  const std::size_t n = scan.size();
  if (!ws.table_valid || ws.table_n != n || ws.table_min != scan.angle_min ||
      ws.table_inc != scan.angle_increment) {
    ws.cos.resize(n);
    ws.sin.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      ws.cos[i] = std::cos(scan.Angle(i));
      ws.sin[i] = std::sin(scan.Angle(i));
    }
    ws.table_min = scan.angle_min, ws.table_inc = scan.angle_increment, ws.table_n = n;
    ws.table_valid = true;
  }
  ws.x.resize(n), ws.y.resize(n), ws.r.resize(n), ws.ok.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    const bool ok = scan.IsReturn(i) && r >= kMinUsableRangeM && r <= kMaxUsableRangeM;
    ws.ok[i] = ok ? 1 : 0;
    ws.r[i] = ok ? r : 0.0;
    ws.x[i] = ws.r[i] * ws.cos[i];
    ws.y[i] = ws.r[i] * ws.sin[i];
  }
}


// One Fit call: walk positions k = 0..n-1 address beam (start + k) mod n, so that a cluster
// crossing the end of a full 360-degree scan is contiguous.
class FitPass {
 public:
  FitPass(const LaserScan& scan, const LineFitterOptions& options, Workspace& ws)
      : scan_(scan), o_(options), ws_(ws), n_(scan.size()) {}
  LineFitResult Run();

 private:
  std::size_t Idx(std::size_t k) const { return start_ + k < n_ ? start_ + k : start_ + k - n_; }
  double Bearing(std::size_t k) const {
    return scan_.angle_min + scan_.angle_increment * double(start_ + k);
  }
  bool Linked(std::size_t i, std::size_t j) const;
  std::size_t ChooseStart(bool& closed_loop) const;
  void FitCluster(std::size_t lo, std::size_t hi, ScanCluster& out) const;
  bool FitLine(std::size_t lo, std::size_t hi, LineModel& m) const;
  std::size_t SplitAt(std::size_t lo, std::size_t hi, const LineModel* m) const;
  bool MakeLine(std::size_t lo, std::size_t hi, const LineModel& m, FittedLine& out) const;
  geometry::Vec2 EndPoint(std::size_t k, const LineModel& m) const;
  double Distance(std::size_t k, const LineModel& m) const;
  void RefineBoundary(std::size_t j) const;
  bool Resize(std::size_t j, std::size_t left_hi, std::size_t right_lo) const;

  const LaserScan& scan_;
  const LineFitterOptions& o_;
  Workspace& ws_;
  std::size_t n_;
  std::size_t start_ = 0;
};

// Beams i and j (neighbours) belong to one cluster: both return and their points are close.
bool FitPass::Linked(std::size_t i, std::size_t j) const {
  if (!ws_.ok[i] || !ws_.ok[j]) return false;
  const double limit = std::max(o_.cluster_gap_m, o_.cluster_gap_ratio *
                                                      std::max(ws_.r[i], ws_.r[j]) *
                                                      scan_.angle_increment);
  const double dx = ws_.x[i] - ws_.x[j], dy = ws_.y[i] - ws_.y[j];
  return dx * dx + dy * dy <= limit * limit;
}

// Limited field of view: beam 0. Full circle: the first return that starts a cluster, or, when
// every beam links to its neighbour (a closed room), the farthest return (usually a corner).
std::size_t FitPass::ChooseStart(bool& closed_loop) const {
  closed_loop = false;
  if (!IsFullCircle(scan_)) return 0;
  for (std::size_t i = 0; i < n_; ++i)
    if (ws_.ok[i] && !Linked(i == 0 ? n_ - 1 : i - 1, i)) return i;
  closed_loop = true;
  return std::size_t(std::max_element(ws_.r.begin(), ws_.r.end()) - ws_.r.begin());
}

// Weighted least squares v = a u + b in the frame rotated so the piece's mean bearing is pi/2:
// u = x'/y' = cot(t), v = 1/y' = 1/(r sin t), weight w = y'^2 (perpendicular residuals).
bool FitPass::FitLine(std::size_t lo, std::size_t hi, LineModel& m) const {
  const double rho = std::numbers::pi / 2 - 0.5 * (Bearing(lo) + Bearing(hi));
  const double c = std::cos(rho), s = std::sin(rho);
  double suu = 0, su = 0, sw = 0, suv = 0, sv = 0;
  for (std::size_t k = lo; k <= hi; ++k) {
    const std::size_t i = Idx(k);
    const double xr = c * ws_.x[i] - s * ws_.y[i], yr = s * ws_.x[i] + c * ws_.y[i];
    const double v = 1.0 / yr, u = xr * v, w = yr * yr;
    suu += w * u * u, su += w * u, sw += w, suv += w * u * v, sv += w * v;
  }
  const double det = suu * sw - su * su;
  double a = 0.0, b = double(hi - lo + 1) / sv;  // fallback: normal along the mean bearing
  if (det > 1e-12 * suu * sw) {
    a = (suv * sw - su * sv) / det;
    b = (suu * sv - su * suv) / det;
  }
  m.a = a * c + b * s;  // back to the robot frame
  m.b = b * c - a * s;
  m.inv_norm = 1.0 / std::hypot(m.a, m.b);
  if (!std::isfinite(m.a) || !std::isfinite(m.b) || !std::isfinite(m.inv_norm)) return false;
  double sum_sq = 0.0;
  m.max_dist = -1.0;
  for (std::size_t k = lo; k <= hi; ++k) {
    const std::size_t i = Idx(k);
    const double e = m.a * ws_.x[i] + m.b * ws_.y[i] - 1.0;
    sum_sq += e * e;
    if (std::abs(e) > m.max_dist) m.max_dist = std::abs(e), m.worst = k;
  }
  m.max_dist *= m.inv_norm;
  m.rms = std::sqrt(sum_sq / double(hi - lo + 1)) * m.inv_norm;
  return std::isfinite(m.rms);
}

// Where to split lo..hi. When the piece must be split for its span (m == nullptr): the
// interior return farthest from the chord, or the middle when the chord fits. Otherwise: the
// return farthest from the chord when it is off by more than split_distance_m (a corner),
// else the return farthest from the fitted line. When that one is an end of the piece (an
// outlier, or a return of the next wall) it is peeled off unless the chord shows a clear
// corner (twice split_distance_m): noisy ends tilt the chord.
std::size_t FitPass::SplitAt(std::size_t lo, std::size_t hi, const LineModel* m) const {
  if (hi - lo < 2) return lo;
  const std::size_t i0 = Idx(lo), i1 = Idx(hi);
  const double ax = ws_.x[i0], ay = ws_.y[i0];
  const double dx = ws_.x[i1] - ax, dy = ws_.y[i1] - ay, len2 = dx * dx + dy * dy;
  const double inv_len2 = len2 > 0.0 ? 1.0 / len2 : 0.0;
  double best = -1.0;
  std::size_t at = lo + 1;
  for (std::size_t k = lo + 1; k < hi; ++k) {
    const std::size_t i = Idx(k);
    const double px = ws_.x[i] - ax, py = ws_.y[i] - ay;
    const double t = std::clamp((px * dx + py * dy) * inv_len2, 0.0, 1.0);
    const double ex = px - t * dx, ey = py - t * dy, d2 = ex * ex + ey * ey;
    if (d2 > best) best = d2, at = k;
  }
  best = best > 0.0 ? std::sqrt(best) : best;
  if (m == nullptr) return best > o_.split_distance_m ? at : (lo + hi) / 2;
  const bool worst_at_end = m->worst == lo || m->worst == hi;
  if (best > (worst_at_end ? 2.0 : 1.0) * o_.split_distance_m) return at;
  return m->worst;
}

// The line's point on the ray of walk position k, or the return's projection (grazing rays).
geometry::Vec2 FitPass::EndPoint(std::size_t k, const LineModel& m) const {
  const std::size_t i = Idx(k);
  const double denom = m.a * ws_.cos[i] + m.b * ws_.sin[i];
  const double hit = denom > 0.0 ? 1.0 / denom : -1.0;
  if (hit > 0.0 && std::abs(hit - ws_.r[i]) <= 4.0 * o_.split_distance_m)
    return {hit * ws_.cos[i], hit * ws_.sin[i]};
  const double e = (m.a * ws_.x[i] + m.b * ws_.y[i] - 1.0) * m.inv_norm * m.inv_norm;
  return {ws_.x[i] - e * m.a, ws_.y[i] - e * m.b};
}

bool FitPass::MakeLine(std::size_t lo, std::size_t hi, const LineModel& m,
                       FittedLine& out) const {
  out.segment = {EndPoint(lo, m), EndPoint(hi, m)};
  out.first_index = Idx(lo);
  out.last_index = Idx(hi);
  out.num_points = hi - lo + 1;
  out.rms_residual_m = m.rms;
  return out.segment.a.allFinite() && out.segment.b.allFinite() && std::isfinite(m.rms);
}

// Divide and conquer over one cluster with an explicit stack (left pieces first, so lines come
// out in bearing order).
void FitPass::FitCluster(std::size_t lo, std::size_t hi, ScanCluster& out) const {
  auto& stack = ws_.stack;
  stack.clear();
  ws_.pieces.clear();
  stack.emplace_back(lo, hi);
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    if (b - a + 1 < o_.min_line_points) continue;
    const bool must_split = Bearing(b) - Bearing(a) > o_.max_piece_span_rad;
    LineModel m;
    const bool fitted = !must_split && FitLine(a, b, m);
    if (fitted && m.max_dist <= o_.split_distance_m) {
      ws_.pieces.push_back({a, b, m});
      continue;
    }
    const std::size_t k = SplitAt(a, b, fitted ? &m : nullptr);
    const std::size_t left_end = k == b ? b - 1 : k;
    stack.emplace_back(left_end + 1, b);
    stack.emplace_back(a, left_end);
  }
  for (std::size_t j = 0; j + 1 < ws_.pieces.size(); ++j) RefineBoundary(j);
  for (const auto& piece : ws_.pieces) {
    FittedLine line;
    if (MakeLine(piece.lo, piece.hi, piece.m, line)) out.lines.push_back(line);
  }
}

// Distance of the return at walk position k from a piece's line.
double FitPass::Distance(std::size_t k, const LineModel& m) const {
  const std::size_t i = Idx(k);
  return std::abs(m.a * ws_.x[i] + m.b * ws_.y[i] - 1.0) * m.inv_norm;
}

// Neighbouring pieces j and j + 1 of one cluster: a return at their boundary (typically at a
// corner) moves to the line it is closer to, and a return left between them joins the closer
// line, as long as both lines still fit.
void FitPass::RefineBoundary(std::size_t j) const {
  for (int moves = 0; moves < 4; ++moves) {
    const auto& l = ws_.pieces[j];
    const auto& r = ws_.pieces[j + 1];
    if (l.hi + 1 == r.lo) {
      if (Distance(l.hi, r.m) < Distance(l.hi, l.m)) {
        if (!Resize(j, l.hi - 1, l.hi)) return;
      } else if (Distance(r.lo, l.m) < Distance(r.lo, r.m)) {
        if (!Resize(j, r.lo, r.lo + 1)) return;
      } else {
        return;
      }
    } else if (r.lo - l.hi - 1 <= 2) {
      const double dl = Distance(l.hi + 1, l.m), dr = Distance(r.lo - 1, r.m);
      if (std::min(dl, dr) > o_.split_distance_m) return;
      if (!(dl <= dr ? Resize(j, l.hi + 1, r.lo) : Resize(j, l.hi, r.lo - 1))) return;
    } else {
      return;
    }
  }
}

// Refits pieces j (ending at left_hi) and j + 1 (starting at right_lo); keeps the change only
// when both still fit within split_distance_m and span.
bool FitPass::Resize(std::size_t j, std::size_t left_hi, std::size_t right_lo) const {
  auto& l = ws_.pieces[j];
  auto& r = ws_.pieces[j + 1];
  if (left_hi < l.lo || left_hi - l.lo + 1 < o_.min_line_points || right_lo > r.hi ||
      r.hi - right_lo + 1 < o_.min_line_points)
    return false;
  if (Bearing(left_hi) - Bearing(l.lo) > o_.max_piece_span_rad ||
      Bearing(r.hi) - Bearing(right_lo) > o_.max_piece_span_rad)
    return false;
  LineModel ml, mr;
  if (!FitLine(l.lo, left_hi, ml) || !FitLine(right_lo, r.hi, mr) ||
      ml.max_dist > o_.split_distance_m || mr.max_dist > o_.split_distance_m)
    return false;
  l.hi = left_hi, l.m = ml;
  r.lo = right_lo, r.m = mr;
  return true;
}

LineFitResult FitPass::Run() {
  LineFitResult result;
  LoadScan(scan_, ws_);
  if (std::none_of(ws_.ok.begin(), ws_.ok.end(), [](unsigned char c) { return c != 0; })) {
    result.status = FitStatus::kNoReturns;
    return result;
  }
  bool closed_loop = false;
  start_ = ChooseStart(closed_loop);
  if (closed_loop && n_ >= o_.min_cluster_points) {
    // A closed room: fit once from the farthest return, then restart the seam at the first
    // refined line boundary (a corner) so that no corner return sits on the seam.
    ScanCluster probe;
    FitCluster(0, n_ - 1, probe);
    if (ws_.pieces.size() >= 2) start_ = Idx(ws_.pieces.front().hi + 1);
  }
  for (std::size_t k = 0; k < n_;) {
    if (!ws_.ok[Idx(k)]) {
      ++k;
      continue;
    }
    const std::size_t lo = k;
    while (k + 1 < n_ && Linked(Idx(k), Idx(k + 1))) ++k;
    const std::size_t hi = k++;
    ScanCluster cluster{Idx(lo), Idx(hi), {}};
    if (hi - lo + 1 >= o_.min_cluster_points) FitCluster(lo, hi, cluster);
    if (cluster.lines.empty()) {
      ++result.dropped_clusters;
    } else {
      result.clusters.push_back(std::move(cluster));
    }
  }
  result.status = result.clusters.empty() ? FitStatus::kNoClusters : FitStatus::kOk;
  return result;
}

}  // namespace

const char* ToString(FitStatus status) {
  switch (status) {
    case FitStatus::kOk: return "ok";
    case FitStatus::kNoReturns: return "no returns";
    case FitStatus::kNoClusters: return "no clusters";
  }
  return "unknown";
}

std::size_t LineFitResult::NumLines() const {
  std::size_t n = 0;
  for (const ScanCluster& c : clusters) n += c.lines.size();
  return n;
}

double LineFitResult::MeanRmsResidual() const {
  double sum = 0.0, weight = 0.0;
  for (const ScanCluster& c : clusters)
    for (const FittedLine& l : c.lines) {
      sum += l.rms_residual_m * double(l.num_points);
      weight += double(l.num_points);
    }
  return weight > 0.0 ? sum / weight : 0.0;
}

bool IsFullCircle(const LaserScan& scan) {
  const double span = double(scan.size()) * scan.angle_increment;
  return scan.size() >= 3 && std::abs(span - kTwoPi) <= 0.5 * scan.angle_increment;
}

void CheckScanGeometry(const LaserScan& scan) {
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment))
    throw std::invalid_argument("LaserScan: angle_min and angle_increment must be finite");
  if (scan.size() >= 2 && !(scan.angle_increment > 0.0))
    throw std::invalid_argument("LaserScan: angle_increment must be positive");
  if (double(scan.size()) * scan.angle_increment > kTwoPi + 0.5 * scan.angle_increment)
    throw std::invalid_argument("LaserScan: beams overlap past 2 pi");
}

LineFitter::LineFitter(LineFitterOptions options) : options_(options) {
  const auto& o = options_;
  if (o.min_line_points < 2) throw std::invalid_argument("LineFitter: min_line_points < 2");
  if (!(o.split_distance_m > 0.0) || !std::isfinite(o.split_distance_m))
    throw std::invalid_argument("LineFitter: split_distance_m must be positive and finite");
  if (!(o.cluster_gap_m >= 0.0) || !std::isfinite(o.cluster_gap_m) ||
      !(o.cluster_gap_ratio >= 0.0) || !std::isfinite(o.cluster_gap_ratio))
    throw std::invalid_argument("LineFitter: cluster gaps must be finite and >= 0");
  if (!(o.max_piece_span_rad > 0.0) || !(o.max_piece_span_rad <= 170.0 * std::numbers::pi / 180))
    throw std::invalid_argument("LineFitter: max_piece_span_rad must be in (0, 170 deg]");
}

LineFitResult LineFitter::Fit(const LaserScan& scan) const {
  CheckScanGeometry(scan);
  if (scan.size() == 0) return {};
  return FitPass(scan, options_, ThreadWorkspace()).Run();
}

}  // namespace fleetmap::perception
