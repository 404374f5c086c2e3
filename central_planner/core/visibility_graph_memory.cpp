#include "central_planner/core/visibility_graph_memory.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "shared/geometry/segment.hpp"

namespace fleetmap::planner {

using geometry::Box2;
using geometry::Segment;
using geometry::Vec2;

namespace {

constexpr std::uint32_t kGone = std::numeric_limits<std::uint32_t>::max();
// Distance (m) under which a segment counts as meeting a changed edge: far above the touch
// tolerance of the region tests (kTouchEpsM), so every edge that can change an answer counts.
constexpr double kChangedEpsM = 1e-6;

// Exact coordinates as a hash key (-0 and +0 hash alike, as they compare equal).
template <std::size_t N>
struct Key {
  std::array<double, N> v;
  bool operator==(const Key&) const = default;
};
template <std::size_t N>
struct KeyHash {
  std::size_t operator()(const Key<N>& k) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (const double d : k.v) {
      const auto bits = std::bit_cast<std::uint64_t>(d + 0.0);
      h ^= bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return static_cast<std::size_t>(h);
  }
};
using NodeKey = Key<6>;
using EdgeKey = Key<4>;

NodeKey KeyOf(const GraphNode& n) {
  return {{n.p.x(), n.p.y(), n.prev.x(), n.prev.y(), n.next.x(), n.next.y()}};
}
EdgeKey KeyOf(const Segment& e) {
  return {{e.a.x(), e.a.y(), e.b.x(), e.b.y()}};
}

// The boundary edges of `region` in RegionIndex's order, each oriented with the region on its
// left (outer rings counter-clockwise, holes clockwise).
std::vector<Segment> OrientedEdges(const geometry::MultiPolygon& region) {
  std::vector<Segment> out;
  const auto add = [&out](const geometry::Ring& ring, bool outer) {
    const bool flip = geometry::IsCounterClockwise(ring) != outer;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Segment e = geometry::Edge(ring, i);
      out.push_back(flip ? Segment{e.b, e.a} : e);
    }
  };
  for (const geometry::Polygon& polygon : region) {
    add(polygon.outer, true);
    for (const geometry::Ring& hole : polygon.holes) add(hole, false);
  }
  return out;
}

double SegmentDistance(const Segment& s, const Segment& t) {
  if (geometry::SegmentsIntersect(s, t)) return 0.0;
  return std::min({geometry::DistanceToSegment(s.a, t), geometry::DistanceToSegment(s.b, t),
                   geometry::DistanceToSegment(t.a, s), geometry::DistanceToSegment(t.b, s)});
}

// The changed edges of one update, bucketed in a coarse grid over their bounding box.
class ChangedEdges {
 public:
  explicit ChangedEdges(std::vector<Segment> edges) : edges_(std::move(edges)) {
    if (edges_.empty()) return;
    for (const Segment& e : edges_) box_.Expand(geometry::BoundingBox(e, kChangedEpsM));
    const double area = std::max(box_.Width() * box_.Height(), 1e-12);
    cell_ = std::max(std::sqrt(area / static_cast<double>(edges_.size())) * 2.0, 1e-3);
    nx_ = static_cast<long>(box_.Width() / cell_) + 1;
    ny_ = static_cast<long>(box_.Height() / cell_) + 1;
    cells_.resize(static_cast<std::size_t>(nx_ * ny_));
    for (std::uint32_t i = 0; i < edges_.size(); ++i) {
      const Box2 b = geometry::BoundingBox(edges_[i], kChangedEpsM);
      for (long cy = Row(b.min.y()); cy <= Row(b.max.y()); ++cy)
        for (long cx = Column(b.min.x()); cx <= Column(b.max.x()); ++cx)
          cells_[static_cast<std::size_t>(cy * nx_ + cx)].push_back(i);
    }
  }

  // True when the segment comes within kChangedEpsM of a changed edge.
  bool Meet(const Segment& s) const {
    if (edges_.empty()) return false;
    const Box2 b = geometry::BoundingBox(s, kChangedEpsM);
    if (!b.Meets(box_)) return false;
    for (long cy = Row(b.min.y()); cy <= Row(b.max.y()); ++cy)
      for (long cx = Column(b.min.x()); cx <= Column(b.max.x()); ++cx)
        for (const std::uint32_t i : cells_[static_cast<std::size_t>(cy * nx_ + cx)])
          if (SegmentDistance(s, edges_[i]) <= kChangedEpsM) return true;
    return false;
  }

 private:
  long Column(double x) const {
    return std::clamp(static_cast<long>(std::floor((x - box_.min.x()) / cell_)), 0L, nx_ - 1);
  }
  long Row(double y) const {
    return std::clamp(static_cast<long>(std::floor((y - box_.min.y()) / cell_)), 0L, ny_ - 1);
  }

  std::vector<Segment> edges_;
  Box2 box_ = Box2::Empty();
  double cell_ = 1.0;
  long nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace

// Node and edge records have ids that last while the vertex or edge stays in the region; pairs
// are stored by node id. Every pair of live nodes is either not bitangent (for good: that
// depends on the two nodes only), in `visible`, in `leaves`, or in the `blocked` list of the
// live edge it properly crosses.
struct VisibilityGraphMemory::Impl {
  using Pair = std::pair<std::uint32_t, std::uint32_t>;  // node ids
  struct NodeRecord {
    GraphNode node;
    std::uint32_t index = kGone;  // in the current nodes, kGone once the node has left
  };
  struct EdgeRecord {
    Segment edge;
    std::uint64_t seen = 0;     // the last update that saw it in the region: alive while current
    std::vector<Pair> blocked;  // pairs whose segment properly crosses it
  };

  geometry::ErosionTiles node_source;  // not reset by a failed update: it checks itself
  std::unordered_map<NodeKey, std::uint32_t, KeyHash<6>> node_ids;
  std::vector<NodeRecord> node_records;
  std::unordered_map<EdgeKey, std::uint32_t, KeyHash<4>> edge_ids;
  std::vector<EdgeRecord> edge_records;
  std::vector<Pair> visible, leaves;
  std::size_t gone_records = 0;
  std::uint64_t update = 0;
  Stats stats;

  // Scratch of one update.
  const std::vector<GraphNode>* nodes = nullptr;
  const RegionIndex* index = nullptr;
  std::vector<std::uint32_t> ids;        // node index -> id
  std::vector<std::uint32_t> new_nodes;  // indices of the nodes without a record before
  std::vector<std::uint32_t> edge_of;    // RegionIndex edge -> edge id
  std::vector<std::uint32_t> removed;    // edge ids that left the region
  std::vector<Segment> changed;
  std::vector<Pair> next_visible, next_leaves;

  bool Live(const Pair& p) const {
    return node_records[p.first].index != kGone && node_records[p.second].index != kGone;
  }
  // The pair's node indices, lower first (the order a rebuild from scratch tests them in).
  std::pair<std::uint32_t, std::uint32_t> Indices(const Pair& p) const {
    return std::minmax(node_records[p.first].index, node_records[p.second].index);
  }

  void MapNodes();
  void MapEdges(const geometry::MultiPolygon& region);
  void Test(std::uint32_t i, std::uint32_t j);
  // Keeps each pair of `pairs` (visible when `inside`, else leaving through a vertex) whose
  // segment meets no changed edge, and tests the others.
  void Revisit(const std::vector<Pair>& pairs, const ChangedEdges& changes, bool inside);
  // Tests the pairs blocked by an edge that left the region.
  void TestBlockedByRemoved();
  // Tests the bitangent pairs with a new node.
  void TestNewNodes();
  void Compact();
  NodePairs Result() const;
  NodePairs Run(const std::vector<GraphNode>& current, const geometry::MultiPolygon& region,
                const RegionIndex& region_index);
};

void VisibilityGraphMemory::Impl::MapNodes() {
  for (NodeRecord& r : node_records) r.index = kGone;
  ids.resize(nodes->size());
  new_nodes.clear();
  for (std::uint32_t k = 0; k < nodes->size(); ++k) {
    const GraphNode& node = (*nodes)[k];
    const auto [it, inserted] =
        node_ids.try_emplace(KeyOf(node), static_cast<std::uint32_t>(node_records.size()));
    std::uint32_t id = it->second;
    if (inserted || node_records[id].index != kGone) {  // new, or a repeated vertex
      id = static_cast<std::uint32_t>(node_records.size());
      node_records.push_back({node, kGone});
      new_nodes.push_back(k);
    }
    node_records[id].index = k;
    ids[k] = id;
  }
  std::erase_if(node_ids, [this](const auto& entry) {
    const bool gone = node_records[entry.second].index == kGone;
    gone_records += gone ? 1 : 0;
    return gone;
  });
}

void VisibilityGraphMemory::Impl::MapEdges(const geometry::MultiPolygon& region) {
  const std::vector<Segment> edges = OrientedEdges(region);
  if (edges.size() != index->EdgeCount())
    throw std::logic_error("VisibilityGraphMemory: region and index disagree");
  edge_of.resize(edges.size());
  changed.clear();
  removed.clear();
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const auto [it, inserted] =
        edge_ids.try_emplace(KeyOf(edges[k]), static_cast<std::uint32_t>(edge_records.size()));
    if (inserted) {
      edge_records.push_back({edges[k], update, {}});
      changed.push_back(edges[k]);
    }
    edge_records[it->second].seen = update;
    edge_of[k] = it->second;
  }
  for (std::uint32_t id = 0; id < edge_records.size(); ++id) {
    EdgeRecord& r = edge_records[id];
    if (r.seen + 1 != update) continue;  // still here, or gone before the last update
    ++gone_records;
    changed.push_back(r.edge);
    removed.push_back(id);
    edge_ids.erase(KeyOf(r.edge));
  }
}

void VisibilityGraphMemory::Impl::Test(std::uint32_t i, std::uint32_t j) {
  ++stats.tested_pairs;
  const Pair pair{ids[i], ids[j]};
  const std::uint32_t blocker = index->SegmentBlocker({(*nodes)[i].p, (*nodes)[j].p});
  if (blocker == RegionIndex::kSegmentInside) {
    next_visible.push_back(pair);
  } else if (blocker == RegionIndex::kSegmentLeaves) {
    next_leaves.push_back(pair);
  } else {
    edge_records[edge_of[blocker]].blocked.push_back(pair);
  }
}

void VisibilityGraphMemory::Impl::Revisit(const std::vector<Pair>& pairs,
                                          const ChangedEdges& changes, bool inside) {
  for (const Pair& pair : pairs) {
    if (!Live(pair)) continue;
    const auto [i, j] = Indices(pair);
    if (changes.Meet({(*nodes)[i].p, (*nodes)[j].p})) {
      Test(i, j);
    } else {
      (inside ? next_visible : next_leaves).push_back(pair);
      ++stats.kept_pairs;
    }
  }
}

void VisibilityGraphMemory::Impl::TestBlockedByRemoved() {
  for (const std::uint32_t id : removed) {
    const std::vector<Pair> blocked = std::move(edge_records[id].blocked);
    edge_records[id].blocked = {};
    for (const Pair& pair : blocked) {
      if (!Live(pair)) continue;
      const auto [i, j] = Indices(pair);
      Test(i, j);
    }
  }
}

void VisibilityGraphMemory::Impl::TestNewNodes() {
  const std::vector<GraphNode>& n = *nodes;
  std::vector<bool> is_new(n.size(), false);
  for (const std::uint32_t k : new_nodes) is_new[k] = true;
  for (const std::uint32_t k : new_nodes) {
    for (std::uint32_t j = 0; j < n.size(); ++j) {
      if (j == k || (is_new[j] && j < k)) continue;  // each pair of new nodes once
      const auto [lo, hi] = std::minmax(j, k);
      if (Tangent(n[lo], n[hi].p) && Tangent(n[hi], n[lo].p)) Test(lo, hi);
    }
  }
}

void VisibilityGraphMemory::Impl::Compact() {
  std::vector<std::uint32_t> node_map(node_records.size(), kGone);
  std::vector<NodeRecord> nodes_kept;
  for (std::uint32_t id = 0; id < node_records.size(); ++id) {
    if (node_records[id].index == kGone) continue;
    node_map[id] = static_cast<std::uint32_t>(nodes_kept.size());
    nodes_kept.push_back(node_records[id]);
  }
  const auto remap = [&](std::vector<Pair>& pairs) {
    std::erase_if(pairs, [&](const Pair& p) {
      return node_map[p.first] == kGone || node_map[p.second] == kGone;
    });
    for (Pair& p : pairs) p = {node_map[p.first], node_map[p.second]};
  };
  std::vector<EdgeRecord> edges_kept;
  for (EdgeRecord& r : edge_records) {
    if (r.seen != update) continue;
    remap(r.blocked);
    edges_kept.push_back(std::move(r));
  }
  remap(visible);
  remap(leaves);
  node_records = std::move(nodes_kept);
  edge_records = std::move(edges_kept);
  for (auto& [key, id] : node_ids) id = node_map[id];
  edge_ids.clear();
  for (std::uint32_t id = 0; id < edge_records.size(); ++id)
    edge_ids.emplace(KeyOf(edge_records[id].edge), id);
  gone_records = 0;
}

NodePairs VisibilityGraphMemory::Impl::Result() const {
  NodePairs out;
  out.reserve(visible.size());
  for (const Pair& pair : visible) out.push_back(Indices(pair));
  std::sort(out.begin(), out.end());
  return out;
}

VisibilityGraphMemory::VisibilityGraphMemory() : impl_(std::make_unique<Impl>()) {}
VisibilityGraphMemory::~VisibilityGraphMemory() = default;

const VisibilityGraphMemory::Stats& VisibilityGraphMemory::LastStats() const {
  return impl_->stats;
}

geometry::ErosionTiles& VisibilityGraphMemory::NodeSourceTiles() { return impl_->node_source; }

NodePairs VisibilityGraphMemory::Update(const std::vector<GraphNode>& nodes,
                                        const geometry::MultiPolygon& region,
                                        const RegionIndex& index) {
  try {
    return impl_->Run(nodes, region, index);
  } catch (...) {
    impl_ = std::make_unique<Impl>();  // forget a half-done update: the next one starts afresh
    throw;
  }
}

NodePairs VisibilityGraphMemory::Impl::Run(const std::vector<GraphNode>& current,
                                           const geometry::MultiPolygon& region,
                                           const RegionIndex& region_index) {
  ++update;
  stats = {};
  nodes = &current;
  index = &region_index;
  MapNodes();
  MapEdges(region);
  const ChangedEdges changes(changed);
  next_visible.clear();
  next_leaves.clear();
  Revisit(visible, changes, true);
  Revisit(leaves, changes, false);
  TestBlockedByRemoved();
  TestNewNodes();
  std::swap(visible, next_visible);
  std::swap(leaves, next_leaves);
  stats.nodes = current.size();
  stats.new_nodes = new_nodes.size();
  stats.changed_edges = changed.size();
  if (gone_records > current.size() + edge_ids.size()) Compact();
  NodePairs out = Result();
  nodes = nullptr;
  index = nullptr;
  return out;
}

}  // namespace fleetmap::planner
