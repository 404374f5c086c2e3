#include "shared/exploration/unexplored_edges.hpp"

#include <cmath>

namespace fleetmap::exploration {

UnexploredEdges::UnexploredEdges(UnexploredEdgesOptions options) : options_(options) {}

const std::vector<map::FreeEdge>& UnexploredEdges::Update(
    const std::vector<map::FreeEdge>& free_edges) {
  unexplored_.clear();
  for (const map::FreeEdge& e : free_edges)
    if (!GivenUp({e.Midpoint(), e.length_m})) unexplored_.push_back(e);
  return unexplored_;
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
  for (const map::FreeEdge& e : unexplored_) {
    if (e.id != edge_id) continue;
    const EdgeMark mark{e.Midpoint(), e.length_m};
    CountAttemptAt(mark);
    return mark;
  }
  return std::nullopt;
}

void UnexploredEdges::CountAttemptAt(const EdgeMark& edge) {
  for (EdgeAttempts& a : attempts_) {
    if (Same(a.edge, edge)) {
      ++a.count;
      return;
    }
  }
  attempts_.push_back({edge, 1});
}

void UnexploredEdges::MarkUnobservable(const geometry::Vec2& midpoint) {
  unobservable_.push_back(midpoint);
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
