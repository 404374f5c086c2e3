#include "shared/exploration/unexplored_edges.hpp"

#include <algorithm>
#include <cmath>

namespace fleetmap::exploration {

UnexploredEdges::UnexploredEdges(UnexploredEdgesOptions options) : options_(options) {}

const std::vector<map::FreeEdge>& UnexploredEdges::Update(
    const std::vector<map::FreeEdge>& free_edges) {
  unexplored_ = free_edges;
  DropGivenUp();
  return unexplored_;
}

void UnexploredEdges::DropGivenUp() {
  std::erase_if(unexplored_,
                [this](const map::FreeEdge& e) { return GivenUp({e.Midpoint(), e.length_m}); });
}

bool UnexploredEdges::Same(const EdgeMark& a, const EdgeMark& b) const {
  if ((a.midpoint - b.midpoint).norm() > options_.attempt_radius_m) return false;
  return !(options_.edge_change_m > 0.0) || a.length_m < 0.0 || b.length_m < 0.0 ||
         std::abs(a.length_m - b.length_m) <= options_.edge_change_m;
}

bool UnexploredEdges::GivenUp(const EdgeMark& edge) const {
  for (const geometry::Vec2& p : unobservable_)
    if ((p - edge.midpoint).norm() <= options_.attempt_radius_m) return true;
  if (options_.max_edge_attempts == 0) return false;
  for (const EdgeAttempts& a : attempts_)
    if (a.count >= options_.max_edge_attempts && Same(a.edge, edge)) return true;
  return false;
}

std::optional<EdgeMark> UnexploredEdges::CountAttempt(std::uint64_t edge_id) {
  const auto e = std::find_if(unexplored_.begin(), unexplored_.end(),
                              [edge_id](const map::FreeEdge& f) { return f.id == edge_id; });
  if (e == unexplored_.end()) return std::nullopt;
  const EdgeMark mark{e->Midpoint(), e->length_m};
  CountAttemptAt(mark);  // may drop the edge from U_f: `e` is not used after this
  return mark;
}

void UnexploredEdges::CountAttemptAt(const EdgeMark& edge) {
  const auto a = std::find_if(attempts_.begin(), attempts_.end(),
                              [&](const EdgeAttempts& r) { return Same(r.edge, edge); });
  if (a != attempts_.end())
    ++a->count;
  else
    attempts_.push_back({edge, 1});
  DropGivenUp();
}

void UnexploredEdges::MarkUnobservable(const geometry::Vec2& midpoint) {
  unobservable_.push_back(midpoint);
  DropGivenUp();
}

std::vector<geometry::Vec2> UnexploredEdges::LeaveOutAll() {
  std::vector<geometry::Vec2> midpoints;
  for (const map::FreeEdge& e : unexplored_) midpoints.push_back(e.Midpoint());
  unobservable_.insert(unobservable_.end(), midpoints.begin(), midpoints.end());
  unexplored_.clear();
  return midpoints;
}

UnexploredEdgesState UnexploredEdges::State() const {
  UnexploredEdgesState out;
  out.attempts = attempts_;
  out.unobservable = unobservable_;
  out.unexplored = unexplored_;
  return out;
}

void UnexploredEdges::Restore(const UnexploredEdgesState& state) {
  attempts_ = state.attempts;
  unobservable_ = state.unobservable;
  unexplored_ = state.unexplored;
}

}  // namespace fleetmap::exploration
