// Rounded union boundary -> simple labelled rings (see boundary.hpp). No CGAL here: Clipper
// through shared/geometry/polygon_ops does the cleaning, a hash grid finds the source edges.
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "shared/geometry/polygon_ops.hpp"
#include "shared/map/boundary.hpp"

namespace fleetmap::map::detail {

namespace {

using geometry::EdgeKind;
using geometry::Segment;
using geometry::Vec2;

// Cleaned vertices are source vertices snapped to Clipper's 1e-5 m grid, or crossings of
// source edges: 1e-4 m is well above the snapping error and far below any feature.
constexpr double kRelabelEpsM = 1e-4;
constexpr double kDuplicateEpsM = 1e-9;

struct Vertex {
  Vec2 p;
  EdgeKind kind;  // of the edge leaving p
  std::uint32_t robot;
};

// Merges the middle vertex of a -> m -> b into the edge a -> b when m lies within `tol` of it
// and the labels agree or one of the two edges is a sliver; `a` receives the merged label.
bool TryMerge(Vertex& a, const Vertex& m, const Vertex& b, double tol) {
  if (geometry::DistanceToSegment(m.p, {a.p, b.p}) > tol) return false;
  if (a.kind == m.kind) return true;
  const double in = (m.p - a.p).norm(), out = (b.p - m.p).norm();
  if (std::min(in, out) > 2.0 * tol) return false;
  if (out > in) {
    a.kind = m.kind;
    a.robot = m.robot;
  }
  return true;
}

TaggedRing FromVertices(const std::vector<Vertex>& vs) {
  TaggedRing ring;
  for (const Vertex& v : vs) ring.Push(v.p, v.kind, v.robot);
  return ring;
}

std::vector<Vertex> Dedupe(const TaggedRing& ring) {
  std::vector<Vertex> out;
  for (std::size_t i = 0; i < ring.vertices.size(); ++i) {
    const Vertex v{ring.vertices[i], ring.kinds[i], ring.robots[i]};
    if (!out.empty() && (v.p - out.back().p).norm() <= kDuplicateEpsM) {
      out.back() = {out.back().p, v.kind, v.robot};  // the zero-length edge goes
      continue;
    }
    out.push_back(v);
  }
  while (out.size() > 1 && (out.front().p - out.back().p).norm() <= kDuplicateEpsM) out.pop_back();
  return out;
}

// Source edges in a hash grid, for relabelling the cleaned rings.
class EdgeIndex {
 public:
  EdgeIndex(const std::vector<TaggedRing>& rings) {
    geometry::Box2 box = geometry::Box2::Empty();
    for (const TaggedRing& r : rings)
      for (std::size_t i = 0; i < r.vertices.size(); ++i) {
        edges_.push_back({geometry::Edge(r.vertices, i), r.kinds[i], r.robots[i]});
        box.Expand(r.vertices[i]);
      }
    const double extent = box.IsEmpty() ? 1.0 : std::max(box.Width(), box.Height());
    cell_ = std::max(0.25, extent / std::sqrt(double(edges_.size()) + 1.0));
    for (std::size_t i = 0; i < edges_.size(); ++i)
      ForCells(edges_[i].segment, 0.0, [&](std::int64_t key) { cells_[key].push_back(i); });
    stamp_.assign(edges_.size(), 0);
  }

  struct Entry {
    Segment segment;
    EdgeKind kind;
    std::uint32_t robot;
  };

  // Calls f(entry) once for every source edge whose cell range meets the segment's box.
  template <class F>
  void Near(const Segment& s, F f) {
    ++visit_;
    ForCells(s, kRelabelEpsM, [&](std::int64_t key) {
      const auto it = cells_.find(key);
      if (it == cells_.end()) return;
      for (std::size_t i : it->second)
        if (stamp_[i] != visit_) {
          stamp_[i] = visit_;
          f(edges_[i]);
        }
    });
  }

 private:
  template <class F>
  void ForCells(const Segment& s, double pad, F f) const {
    const auto lo = [&](double v) { return std::int64_t(std::floor((v - pad) / cell_)); };
    const auto hi = [&](double v) { return std::int64_t(std::floor((v + pad) / cell_)); };
    for (std::int64_t x = lo(std::min(s.a.x(), s.b.x())); x <= hi(std::max(s.a.x(), s.b.x())); ++x)
      for (std::int64_t y = lo(std::min(s.a.y(), s.b.y())); y <= hi(std::max(s.a.y(), s.b.y()));
           ++y)
        f(x * 73856093LL ^ y * 19349663LL);
  }

  std::vector<Entry> edges_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
  std::vector<std::uint64_t> stamp_;
  std::uint64_t visit_ = 0;
  double cell_ = 1.0;
};

// The cover of edge a -> b by a source edge lying along it (within kRelabelEpsM), if any.
bool SourceCover(const Vec2& a, const Vec2& b, const Segment& s, Cover<double>& cover) {
  const Vec2 d = b - a, e = s.b - s.a;
  const double len = d.norm(), elen = e.norm();
  if (elen < kDuplicateEpsM) return false;
  const auto off_line = [&](const Vec2& p) {
    return std::abs(e.x() * (p.y() - s.a.y()) - e.y() * (p.x() - s.a.x())) / elen;
  };
  if (off_line(a) > kRelabelEpsM || off_line(b) > kRelabelEpsM) return false;
  double t0 = (s.a - a).dot(d) / (len * len), t1 = (s.b - a).dot(d) / (len * len);
  if (t1 < t0) std::swap(t0, t1);
  const double snap = kRelabelEpsM / len;
  t0 = t0 < snap ? 0.0 : t0;
  t1 = t1 > 1.0 - snap ? 1.0 : t1;
  if (t1 - t0 <= snap) return false;
  cover.t0 = t0;
  cover.t1 = t1;
  return true;
}

TaggedRing Relabel(const geometry::Ring& ring, EdgeIndex& index, std::size_t& unlabelled) {
  TaggedRing out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Segment c = geometry::Edge(ring, i);
    const double len = c.Length();
    std::vector<Cover<double>> covers;
    index.Near(c, [&](const EdgeIndex::Entry& e) {
      Cover<double> cover{0.0, 0.0, e.kind, e.robot};
      if (SourceCover(c.a, c.b, e.segment, cover)) covers.push_back(cover);
    });
    const double tol = kRelabelEpsM / std::max(len, kDuplicateEpsM);
    const auto pieces =
        LabelPieces(covers, [tol](double x, double y) { return std::abs(x - y) <= tol; });
    for (const Piece<double>& piece : pieces) {
      if (!piece.covered) ++unlabelled;
      out.Push(c.a + piece.t0 * (c.b - c.a), piece.kind, piece.robot);
    }
  }
  return out;
}

}  // namespace

TaggedRing SimplifyTagged(const TaggedRing& ring, double tolerance_m) {
  const std::vector<Vertex> in = Dedupe(ring);
  if (in.size() <= 3 || tolerance_m <= 0.0) return FromVertices(in);
  std::vector<Vertex> out;
  for (const Vertex& v : in) {
    out.push_back(v);
    while (out.size() >= 3 && TryMerge(out[out.size() - 3], out[out.size() - 2], out.back(),
                                       tolerance_m))
      out.erase(out.end() - 2);
  }
  for (bool changed = true; changed && out.size() > 3;) {
    changed = false;
    if (TryMerge(out[out.size() - 2], out.back(), out.front(), tolerance_m)) {
      out.pop_back();
      changed = true;
    } else if (out.size() > 3 && TryMerge(out.back(), out.front(), out[1], tolerance_m)) {
      out.erase(out.begin());
      changed = true;
    }
  }
  return FromVertices(out);
}

CleanResult CleanBoundary(const std::vector<TaggedRing>& rings, const CleanOptions& options) {
  std::vector<TaggedRing> sources;
  std::vector<geometry::Ring> oriented;
  for (const TaggedRing& ring : rings) {
    TaggedRing simple = SimplifyTagged(ring, options.simplify_tolerance_m);
    if (simple.vertices.size() < 3) continue;
    if (std::abs(geometry::SignedArea(simple.vertices)) < options.min_ring_area_m2) continue;
    oriented.push_back(simple.vertices);
    sources.push_back(std::move(simple));
  }
  CleanResult result;
  if (oriented.empty()) return result;
  const geometry::MultiPolygon cleaned = geometry::FromOrientedRings(oriented);
  EdgeIndex index(sources);
  for (const geometry::Polygon& polygon : cleaned) {
    if (std::abs(geometry::Area(polygon)) < options.min_ring_area_m2) continue;
    TaggedPolygon tagged{Relabel(polygon.outer, index, result.unlabelled_pieces), {}};
    for (const geometry::Ring& hole : polygon.holes)
      if (std::abs(geometry::SignedArea(hole)) >= options.min_ring_area_m2)
        tagged.holes.push_back(Relabel(hole, index, result.unlabelled_pieces));
    result.polygons.push_back(std::move(tagged));
  }
  return result;
}

}  // namespace fleetmap::map::detail
