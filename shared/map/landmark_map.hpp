#pragma once
// The landmarks of the multi-representational map (paper section 3.1): every camera
// observation (class by Bayes rule, identification probability p_j, world position) is merged
// into the landmark of the same class nearest to it within a radius, keeping the highest
// probability and a running mean of the position; otherwise it starts a new landmark. The
// utility T (equation 1) averages p_j over the landmarks inside a candidate's visibility region.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "shared/geometry/polygon.hpp"
#include "shared/messages/messages.hpp"

namespace fleetmap::map {

struct LandmarkMapOptions {
  // Observations of one class closer than this to a landmark are the same landmark.
  double merge_radius_m = 0.5;
};

struct Landmark {
  std::uint32_t id = 0;  // 1, 2, ... in order of first observation
  std::string class_name;
  double probability = 0.0;  // the highest identification probability observed
  geometry::Vec2 position{0.0, 0.0};  // mean of the observed positions
  std::size_t observations = 0;
};

class LandmarkMap {
 public:
  // Throws std::invalid_argument for a negative or non-finite merge radius.
  explicit LandmarkMap(LandmarkMapOptions options = {});

  // Merges one observation and returns the id of its landmark. Throws std::invalid_argument
  // for an empty class name, a non-finite position or a probability outside [0, 1].
  std::uint32_t Add(const messages::LandmarkObservation& observation);

  const std::vector<Landmark>& Landmarks() const { return landmarks_; }
  // The landmarks inside `region` (boundary included), e.g. a predicted visibility region.
  std::vector<Landmark> Within(const geometry::Polygon& region) const;
  // Messages form (MapUpdate.landmarks).
  std::vector<messages::MapLandmark> ToMessages() const;

 private:
  LandmarkMapOptions options_;
  std::vector<Landmark> landmarks_;
};

}  // namespace fleetmap::map
