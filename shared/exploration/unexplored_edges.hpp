#pragma once
// ID_UNXP_AREAS with termination bookkeeping (issue 3, section 4), shared by the in-process
// run and the multi-robot planner service: the map's free edges minus those given up. A free
// edge is given up after robots were sent max_edge_attempts times to look at it (a position
// chosen for it, within attempt_radius_m of its midpoint) and it is still free, or when
// RDN_SAMPLE keeps no position for it (unobservable: a sliver in a wall corner, a wall end
// seen edge-on). Without this the paper's loop would never return on real maps. With
// edge_change_m > 0 a visit counts only toward the edge as it was then: when the edge's length
// has changed by more than edge_change_m since, the visit extended or cut it (a corridor or a
// yard seen farther each time), and the changed edge gets max_edge_attempts visits of its own.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "shared/map/union_map.hpp"

namespace fleetmap::exploration {

struct UnexploredEdgesOptions {
  std::size_t max_edge_attempts = 2;  // 0 disables giving up after visits
  double attempt_radius_m = 0.5;
  double edge_change_m = 0.0;  // a length change beyond this makes it another edge (0: off)
};

// Where and how long a free edge was when a robot was sent to look at it. length_m < 0:
// unknown (matches every length).
struct EdgeMark {
  geometry::Vec2 midpoint{0.0, 0.0};
  double length_m = -1.0;
};

// Visits counted for one edge.
struct EdgeAttempts {
  EdgeMark edge;
  std::size_t count = 0;
};

// The bookkeeping of UnexploredEdges (issue 5: the planner's snapshot).
struct UnexploredEdgesState {
  std::vector<EdgeAttempts> attempts;
  std::vector<geometry::Vec2> unobservable;
  std::vector<map::FreeEdge> unexplored;
};

class UnexploredEdges {
 public:
  explicit UnexploredEdges(UnexploredEdgesOptions options = {});

  // U_f: `free_edges` minus the edges given up; kept until the next Update, and kept in step
  // with every attempt or unobservable edge counted meanwhile (as a replay rebuilds it).
  const std::vector<map::FreeEdge>& Update(const std::vector<map::FreeEdge>& free_edges);
  const std::vector<map::FreeEdge>& edges() const { return unexplored_; }

  // A robot was sent to look at the edge `edge_id` of the current U_f; returns the edge's mark
  // (nullopt when U_f holds no such edge, and nothing is counted).
  std::optional<EdgeMark> CountAttempt(std::uint64_t edge_id);
  // The same for the edge with this mark (a journal's replay, planner_journal.hpp).
  void CountAttemptAt(const EdgeMark& edge);
  // RDN_SAMPLE kept no position for the edge with this midpoint: leave it out from now on.
  void MarkUnobservable(const geometry::Vec2& midpoint);
  // Every edge of U_f is left out as unobservable (SELECT_NEW_POS found nothing for any of
  // them in all its retries); returns their midpoints, for the journal.
  std::vector<geometry::Vec2> LeaveOutAll();
  // True when this edge was given up (visits or unobservable).
  bool GivenUp(const EdgeMark& edge) const;

  UnexploredEdgesState State() const;
  void Restore(const UnexploredEdgesState& state);

 private:
  bool Same(const EdgeMark& a, const EdgeMark& b) const;
  void DropGivenUp();  // U_f minus what the bookkeeping gives up now

  UnexploredEdgesOptions options_;
  std::vector<EdgeAttempts> attempts_;
  std::vector<geometry::Vec2> unobservable_;
  std::vector<map::FreeEdge> unexplored_;
};

}  // namespace fleetmap::exploration
