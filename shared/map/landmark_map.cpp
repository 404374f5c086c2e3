#include "shared/map/landmark_map.hpp"

#include <cmath>
#include <stdexcept>

namespace fleetmap::map {

LandmarkMap::LandmarkMap(LandmarkMapOptions options) : options_(options) {
  if (!std::isfinite(options.merge_radius_m) || options.merge_radius_m < 0.0)
    throw std::invalid_argument("LandmarkMapOptions: merge_radius_m must be finite and >= 0");
}

std::uint32_t LandmarkMap::Add(const messages::LandmarkObservation& observation) {
  if (observation.class_name.empty())
    throw std::invalid_argument("LandmarkMap::Add: empty class name");
  if (!std::isfinite(observation.position.x()) || !std::isfinite(observation.position.y()))
    throw std::invalid_argument("LandmarkMap::Add: non-finite position");
  if (!(observation.probability >= 0.0 && observation.probability <= 1.0))
    throw std::invalid_argument("LandmarkMap::Add: probability outside [0, 1]");
  Landmark* best = nullptr;
  double best_distance = options_.merge_radius_m;
  for (Landmark& l : landmarks_) {
    if (l.class_name != observation.class_name) continue;
    const double d = (l.position - observation.position).norm();
    if (d <= best_distance) {
      best = &l;
      best_distance = d;
    }
  }
  if (best == nullptr) {
    landmarks_.push_back({static_cast<std::uint32_t>(landmarks_.size() + 1), observation.class_name,
                          observation.probability, observation.position, 1});
    return landmarks_.back().id;
  }
  ++best->observations;
  best->position += (observation.position - best->position) / double(best->observations);
  best->probability = std::max(best->probability, observation.probability);
  return best->id;
}

std::vector<Landmark> LandmarkMap::Within(const geometry::Polygon& region) const {
  std::vector<Landmark> out;
  for (const Landmark& l : landmarks_)
    if (geometry::Contains(region, l.position)) out.push_back(l);
  return out;
}

std::vector<messages::MapLandmark> LandmarkMap::ToMessages() const {
  std::vector<messages::MapLandmark> out;
  out.reserve(landmarks_.size());
  for (const Landmark& l : landmarks_) out.push_back({l.id, l.class_name, l.probability, l.position});
  return out;
}

}  // namespace fleetmap::map
