// UnionMap: the exact union (CGAL Polygon_set_2, Epeck) and the labelling of its boundary.
// The only CGAL translation unit of the map library (ARCHITECTURE.md: compile cost).
#include "shared/map/union_map.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/box_intersection_d.h>

#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "shared/map/boundary.hpp"

namespace fleetmap::map {

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = K::FT;
using Point = K::Point_2;
using ESegment = K::Segment_2;
using EPolygon = CGAL::Polygon_2<K>;
using EPwh = CGAL::Polygon_with_holes_2<K>;
using ESet = CGAL::Polygon_set_2<K>;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t,
                                                      CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;
using geometry::EdgeKind;

// One edge the union boundary may lie on: of a queued region, or of the previous boundary.
struct InputEdge {
  ESegment segment;
  EdgeKind kind;
  std::uint32_t robot;
};

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

geometry::Vec2 ToDouble(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

// The ring as an exact polygon oriented counter-clockwise when `ccw`, else clockwise; its
// labelled edges go to `edges`.
EPolygon ToExact(const geometry::Ring& ring, const std::vector<EdgeKind>& kinds,
                 const std::vector<std::uint32_t>& robots, bool ccw,
                 std::vector<InputEdge>& edges) {
  EPolygon polygon;
  for (const geometry::Vec2& p : ring) polygon.push_back(Point(p.x(), p.y()));
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i)
    edges.push_back({ESegment(polygon[i], polygon[(i + 1) % n]), kinds[i], robots[i]});
  if (geometry::IsCounterClockwise(ring) != ccw) polygon.reverse_orientation();
  return polygon;
}

// Adds the part of union edge `u` that input edge `e` covers, when `e` lies along `u`
// (exact collinearity). Shared end points are recognised first: most union edges are input
// edges unchanged, and comparing points needs no exact arithmetic, unlike a zero orientation.
void AddCover(const ESegment& u, const InputEdge& e, std::vector<detail::Cover<FT>>& covers) {
  const Point& p = e.segment.source();
  const Point& q = e.segment.target();
  const Point& a = u.source();
  const Point& b = u.target();
  const bool a_end = a == p || a == q, b_end = b == p || b == q;
  if (a_end && b_end) {
    covers.push_back({FT(0), FT(1), e.kind, e.robot});
    return;
  }
  if ((!a_end && !CGAL::collinear(p, q, a)) || (!b_end && !CGAL::collinear(p, q, b))) return;
  const K::Vector_2 d = b - a;
  const FT dd = d.squared_length();
  const auto param = [&](const Point& x) {
    if (x == a) return FT(0);
    if (x == b) return FT(1);
    return FT(((x - a) * d) / dd);
  };
  FT t0 = param(p), t1 = param(q);
  if (t1 < t0) std::swap(t0, t1);
  if (t0 < FT(0)) t0 = FT(0);
  if (FT(1) < t1) t1 = FT(1);
  if (t0 < t1) covers.push_back({t0, t1, e.kind, e.robot});
}

// The carving strips (UnionMapOptions) behind the FULL edges of `region`'s outer ring seen
// from `viewpoint` (counter-clockwise, so behind is on the right), counter-clockwise; their
// edges, FULL, go to `edges`.
void CarveStrips(const geometry::LabelledPolygon& region, const geometry::Vec2& viewpoint,
                 std::uint32_t robot, const UnionMapOptions& options,
                 std::vector<EPolygon>& strips, std::vector<InputEdge>& edges) {
  const geometry::Ring& ring = region.outer.vertices;
  const auto near = [&](const geometry::Vec2& p) {
    return (p - viewpoint).norm() <= options.carve_range_m;
  };
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (region.outer.kinds[i] != EdgeKind::kFull) continue;
    const geometry::Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
    const double length = (b - a).norm();
    if (!(length >= options.carve_min_edge_m) || !(length > 0.0) || !near(a) || !near(b))
      continue;
    const geometry::Vec2 behind((b.y() - a.y()) / length, (a.x() - b.x()) / length);
    const std::array<geometry::Vec2, 4> corners{a + behind * options.carve_to_m,
                                                b + behind * options.carve_to_m,
                                                b + behind * options.carve_from_m,
                                                a + behind * options.carve_from_m};
    EPolygon strip;
    for (const geometry::Vec2& p : corners) strip.push_back(Point(p.x(), p.y()));
    for (std::size_t k = 0; k < 4; ++k)
      edges.push_back({ESegment(strip[k], strip[(k + 1) % 4]), EdgeKind::kFull, robot});
    strips.push_back(std::move(strip));
  }
}

// Every boundary ring of the exact union, each edge split into labelled pieces (exact), then
// rounded to doubles.
std::vector<detail::TaggedRing> LabelBoundary(const std::vector<EPwh>& pwhs,
                                              const std::vector<InputEdge>& inputs,
                                              std::size_t& unlabelled, std::size_t& vertices) {
  std::vector<const EPolygon*> rings;
  for (const EPwh& pwh : pwhs) {
    if (!pwh.is_unbounded()) rings.push_back(&pwh.outer_boundary());
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) rings.push_back(&*h);
  }
  std::vector<ESegment> edges;
  for (const EPolygon* ring : rings)
    for (auto e = ring->edges_begin(); e != ring->edges_end(); ++e) edges.push_back(*e);
  vertices = edges.size();
  std::vector<Box> union_boxes, input_boxes;
  union_boxes.reserve(edges.size());
  input_boxes.reserve(inputs.size());
  for (std::size_t i = 0; i < edges.size(); ++i) union_boxes.emplace_back(edges[i].bbox(), i);
  for (std::size_t i = 0; i < inputs.size(); ++i)
    input_boxes.emplace_back(inputs[i].segment.bbox(), i);
  std::vector<Box*> up, ip;
  for (Box& b : union_boxes) up.push_back(&b);
  for (Box& b : input_boxes) ip.push_back(&b);
  std::vector<std::vector<detail::Cover<FT>>> covers(edges.size());
  CGAL::box_intersection_d(up.begin(), up.end(), ip.begin(), ip.end(),
                           [&](const Box* a, const Box* b) {
                             AddCover(edges[a->info()], inputs[b->info()], covers[a->info()]);
                           });
  std::vector<detail::TaggedRing> out;
  std::size_t k = 0;
  for (const EPolygon* ring : rings) {
    detail::TaggedRing tagged;
    for (std::size_t j = 0; j < ring->size(); ++j, ++k) {
      const auto pieces =
          detail::LabelPieces(covers[k], [](const FT& a, const FT& b) { return a == b; });
      for (const auto& piece : pieces) {
        unlabelled += piece.covered ? 0 : 1;
        const Point at = CGAL::is_zero(piece.t0)
                             ? edges[k].source()
                             : edges[k].source() + (edges[k].target() - edges[k].source()) * piece.t0;
        tagged.Push(ToDouble(at), piece.kind, piece.robot);
      }
    }
    out.push_back(std::move(tagged));
  }
  return out;
}

// Holes must lie inside the outer ring and apart from each other (geometry::Validate checks
// each ring alone).
bool HolesNested(const geometry::LabelledPolygon& region) {
  std::vector<const geometry::Ring*> rings{&region.outer.vertices};
  for (const auto& h : region.holes) {
    if (!geometry::Contains(region.outer.vertices, h.vertices.front())) return false;
    rings.push_back(&h.vertices);
  }
  for (std::size_t a = 0; a < rings.size(); ++a)
    for (std::size_t b = a + 1; b < rings.size(); ++b)
      for (std::size_t i = 0; i < rings[a]->size(); ++i)
        for (std::size_t j = 0; j < rings[b]->size(); ++j)
          if (geometry::SegmentsIntersect(geometry::Edge(*rings[a], i),
                                          geometry::Edge(*rings[b], j)))
            return false;
  return true;
}

bool InRange(const geometry::LabelledPolygon& region) {
  constexpr double kMaxCoordM = 1e7;
  const auto ok = [&](const geometry::Ring& ring) {
    for (const geometry::Vec2& p : ring)
      if (std::abs(p.x()) > kMaxCoordM || std::abs(p.y()) > kMaxCoordM) return false;
    return true;
  };
  if (!ok(region.outer.vertices)) return false;
  for (const auto& h : region.holes)
    if (!ok(h.vertices)) return false;
  return true;
}

// The robot with the longest share of the polygon's boundary.
std::uint32_t MainRobot(const detail::TaggedPolygon& polygon) {
  std::map<std::uint32_t, double> share;
  const auto add = [&](const detail::TaggedRing& r) {
    for (std::size_t i = 0; i < r.vertices.size(); ++i)
      share[r.robots[i]] += geometry::Edge(r.vertices, i).Length();
  };
  add(polygon.outer);
  for (const auto& h : polygon.holes) add(h);
  return detail::MajorityRobot(share);
}

}  // namespace

const char* ToString(AddStatus status) {
  switch (status) {
    case AddStatus::kAdded: return "added";
    case AddStatus::kInvalidPolygon: return "invalid polygon";
    case AddStatus::kEmpty: return "empty";
  }
  return "unknown";
}

struct UnionMap::Impl {
  struct Queued {
    geometry::LabelledPolygon region;
    std::uint32_t robot;
    std::optional<geometry::Vec2> viewpoint;
  };

  UnionMapOptions options;
  ESet set;                          // exact union of everything integrated
  std::vector<InputEdge> boundary;   // its labelled boundary (the cleaned rings, exact)
  std::vector<Queued> queue;
  std::size_t regions = 0;
  std::vector<detail::TaggedPolygon> tagged;
  geometry::MultiPolygon explored;
  std::vector<geometry::LabelledPolygon> labelled;
  std::vector<std::uint32_t> polygon_robots;
  std::vector<FreeEdge> free_edges, short_free_edges;
  double area = 0.0;
  std::uint64_t next_id = 1;
  UnionMapStats stats;

  void Flush() {
    if (queue.empty()) return;
    for (std::size_t first = 0; first < queue.size(); first += options.max_batch)
      IntegrateBatch(first, std::min(queue.size(), first + options.max_batch));
    queue.clear();
    Publish();
  }

  void IntegrateBatch(std::size_t first, std::size_t last) {
    auto t0 = std::chrono::steady_clock::now();
    std::vector<InputEdge> inputs = boundary;
    std::vector<EPwh> batch;
    std::vector<EPolygon> strips;
    for (std::size_t i = first; i < last; ++i) {
      const auto& r = queue[i].region;
      const auto robots = [&](std::size_t n) { return std::vector<std::uint32_t>(n, queue[i].robot); };
      EPolygon outer =
          ToExact(r.outer.vertices, r.outer.kinds, robots(r.outer.kinds.size()), true, inputs);
      std::vector<EPolygon> holes;
      for (const auto& h : r.holes)
        holes.push_back(ToExact(h.vertices, h.kinds, robots(h.kinds.size()), false, inputs));
      batch.emplace_back(outer, holes.begin(), holes.end());
      if (options.carve_to_m > options.carve_from_m && queue[i].viewpoint)
        CarveStrips(r, *queue[i].viewpoint, queue[i].robot, options, strips, inputs);
    }
    set.join(batch.begin(), batch.end());
    if (!strips.empty()) {
      ESet cut;
      cut.join(strips.begin(), strips.end());
      set.difference(cut);
    }
    stats.join_ms += MsSince(t0);
    ++stats.batches;

    t0 = std::chrono::steady_clock::now();
    std::vector<EPwh> pwhs;
    set.polygons_with_holes(std::back_inserter(pwhs));
    const auto rings = LabelBoundary(pwhs, inputs, stats.unlabelled_pieces, stats.last_exact_vertices);
    stats.label_ms += MsSince(t0);

    t0 = std::chrono::steady_clock::now();
    auto cleaned = detail::CleanBoundary(rings, {options.simplify_tolerance_m, options.min_ring_area_m2});
    stats.unlabelled_pieces += cleaned.unlabelled_pieces;
    tagged = std::move(cleaned.polygons);
    stats.clean_ms += MsSince(t0);

    t0 = std::chrono::steady_clock::now();
    Rebuild();
    stats.rebuild_ms += MsSince(t0);
  }

  // The exact set becomes the cleaned rings (each ring simple, so their symmetric difference
  // is exactly the polygons with holes) and their edges the labelled boundary.
  void Rebuild() {
    boundary.clear();
    std::vector<EPolygon> rings;
    for (const auto& p : tagged) {
      rings.push_back(ToExact(p.outer.vertices, p.outer.kinds, p.outer.robots, true, boundary));
      for (const auto& h : p.holes)
        rings.push_back(ToExact(h.vertices, h.kinds, h.robots, true, boundary));
    }
    set.clear();
    if (!rings.empty()) set.symmetric_difference(rings.begin(), rings.end());
  }

  void Publish() {
    explored.clear();
    labelled.clear();
    polygon_robots.clear();
    area = 0.0;
    stats.vertices = 0;
    const auto to_labelled = [](const detail::TaggedRing& r) {
      return geometry::LabelledRing{r.vertices, r.kinds};
    };
    for (const auto& p : tagged) {
      geometry::LabelledPolygon lp{to_labelled(p.outer), {}};
      for (const auto& h : p.holes) lp.holes.push_back(to_labelled(h));
      explored.push_back(geometry::ToPolygon(lp));
      area += geometry::Area(explored.back());
      stats.vertices += lp.outer.vertices.size();
      for (const auto& h : lp.holes) stats.vertices += h.vertices.size();
      labelled.push_back(std::move(lp));
      polygon_robots.push_back(MainRobot(p));
    }
    auto chains = detail::ExtractFreeChains(tagged, options.min_free_edge_m);
    std::vector<FreeEdge> previous = std::move(free_edges);
    previous.insert(previous.end(), short_free_edges.begin(), short_free_edges.end());
    std::vector<FreeEdge> all = std::move(chains.long_edges);
    const std::size_t n_long = all.size();
    all.insert(all.end(), chains.short_edges.begin(), chains.short_edges.end());
    detail::AssignIds(all, previous, options.id_match_tolerance_m, next_id);
    free_edges.assign(all.begin(), all.begin() + long(n_long));
    short_free_edges.assign(all.begin() + long(n_long), all.end());
  }
};

UnionMap::UnionMap(UnionMapOptions options) : impl_(std::make_unique<Impl>()) {
  const auto bad = [](double v) { return !std::isfinite(v) || v < 0.0; };
  if (bad(options.min_free_edge_m) || bad(options.simplify_tolerance_m) ||
      bad(options.min_ring_area_m2) || bad(options.id_match_tolerance_m) ||
      bad(options.carve_from_m) || bad(options.carve_to_m) || bad(options.carve_min_edge_m) ||
      bad(options.carve_range_m))
    throw std::invalid_argument("UnionMapOptions: lengths and areas must be finite and >= 0");
  if (options.max_batch == 0) throw std::invalid_argument("UnionMapOptions: max_batch must be > 0");
  impl_->options = options;
}

UnionMap::~UnionMap() = default;
UnionMap::UnionMap(UnionMap&&) noexcept = default;
UnionMap& UnionMap::operator=(UnionMap&&) noexcept = default;

AddStatus UnionMap::Add(const geometry::LabelledPolygon& region, std::uint32_t robot_id,
                        std::optional<geometry::Vec2> viewpoint) {
  if (region.outer.vertices.empty() && region.holes.empty()) return AddStatus::kEmpty;
  if (geometry::Validate(region) != geometry::PolygonCheck::kOk || !InRange(region) ||
      !HolesNested(region))
    return AddStatus::kInvalidPolygon;
  if (viewpoint && !viewpoint->allFinite()) return AddStatus::kInvalidPolygon;
  impl_->queue.push_back({region, robot_id, viewpoint});
  ++impl_->regions;
  return AddStatus::kAdded;
}

const geometry::MultiPolygon& UnionMap::Explored() const {
  impl_->Flush();
  return impl_->explored;
}
const std::vector<geometry::LabelledPolygon>& UnionMap::Labelled() const {
  impl_->Flush();
  return impl_->labelled;
}
const std::vector<std::uint32_t>& UnionMap::PolygonRobots() const {
  impl_->Flush();
  return impl_->polygon_robots;
}
const std::vector<FreeEdge>& UnionMap::FreeEdges() const {
  impl_->Flush();
  return impl_->free_edges;
}
const std::vector<FreeEdge>& UnionMap::ShortFreeEdges() const {
  impl_->Flush();
  return impl_->short_free_edges;
}
std::vector<geometry::Segment> UnionMap::FullEdges() const {
  std::vector<geometry::Segment> out;
  for (const auto& p : Labelled()) {
    const auto edges = geometry::EdgesOfKind(p, EdgeKind::kFull);
    out.insert(out.end(), edges.begin(), edges.end());
  }
  return out;
}
double UnionMap::ExploredArea() const {
  impl_->Flush();
  return impl_->area;
}
std::size_t UnionMap::RegionCount() const { return impl_->regions; }
std::size_t UnionMap::PendingCount() const { return impl_->queue.size(); }
void UnionMap::Flush() const { impl_->Flush(); }
const UnionMapStats& UnionMap::Stats() const { return impl_->stats; }

UnionMapState UnionMap::State() const {
  impl_->Flush();
  UnionMapState out;
  for (const detail::TaggedPolygon& p : impl_->tagged) {
    geometry::LabelledPolygon lp{{p.outer.vertices, p.outer.kinds}, {}};
    std::vector<std::vector<std::uint32_t>> robots{p.outer.robots};
    for (const detail::TaggedRing& h : p.holes) {
      lp.holes.push_back({h.vertices, h.kinds});
      robots.push_back(h.robots);
    }
    out.polygons.push_back(std::move(lp));
    out.edge_robots.push_back(std::move(robots));
  }
  out.free_edges = impl_->free_edges;
  out.short_free_edges = impl_->short_free_edges;
  out.next_id = impl_->next_id;
  out.regions = impl_->regions;
  return out;
}

UnionMap UnionMap::FromState(UnionMapOptions options, const UnionMapState& state) {
  UnionMap out(options);
  if (state.edge_robots.size() != state.polygons.size())
    throw std::invalid_argument("UnionMapState: edge_robots and polygons differ in count");
  const auto ring = [](const geometry::LabelledRing& r, const std::vector<std::uint32_t>& robots) {
    if (r.kinds.size() != r.vertices.size() || robots.size() != r.vertices.size() ||
        r.vertices.size() < 3)
      throw std::invalid_argument("UnionMapState: a ring's vertices, kinds and robots disagree");
    detail::TaggedRing t;
    for (std::size_t i = 0; i < r.vertices.size(); ++i) t.Push(r.vertices[i], r.kinds[i], robots[i]);
    return t;
  };
  for (std::size_t i = 0; i < state.polygons.size(); ++i) {
    const geometry::LabelledPolygon& p = state.polygons[i];
    if (state.edge_robots[i].size() != 1 + p.holes.size())
      throw std::invalid_argument("UnionMapState: edge_robots and rings differ in count");
    detail::TaggedPolygon t{ring(p.outer, state.edge_robots[i][0]), {}};
    for (std::size_t h = 0; h < p.holes.size(); ++h)
      t.holes.push_back(ring(p.holes[h], state.edge_robots[i][h + 1]));
    out.impl_->tagged.push_back(std::move(t));
  }
  out.impl_->Rebuild();
  out.impl_->Publish();
  out.impl_->free_edges = state.free_edges;
  out.impl_->short_free_edges = state.short_free_edges;
  out.impl_->next_id = state.next_id;
  out.impl_->regions = state.regions;
  return out;
}
const UnionMapOptions& UnionMap::options() const { return impl_->options; }

}  // namespace fleetmap::map
