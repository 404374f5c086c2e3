#pragma once
// Loading the landmark class database (paper section 3.1: "a database composed of different
// classes, issued from a learning process") from YAML. Format (config/README.md):
//   classes:
//     - name: poster          # unique
//       known_size_m: 0.6     # > 0: width of posters and doors, diameter of columns
//       prior: 1.0            # > 0, optional (default 1); priors are normalised
//       mean: [1.4, 0.7, 0.6] # the feature vector's mean; every class the same dimension
//       sigma: [0.15, 0.1, 0.1]            # diagonal standard deviations (> 0), or
//       covariance: [[..], [..], [..]]     # a full symmetric positive definite matrix
// Errors throw fleetmap::InputError (syntax, types, unknown keys) or fleetmap::ConfigError
// (values), naming the file and the key path, e.g. "classes[1].sigma[0]".
#include <string>
#include <vector>

#include "shared/perception/landmark_classifier.hpp"

namespace fleetmap::config {

std::vector<perception::LandmarkClass> LoadLandmarkClasses(const std::string& path);
std::vector<perception::LandmarkClass> ParseLandmarkClasses(const std::string& yaml_text,
                                                            const std::string& source);

namespace detail {
class Fields;
// Reads the list under `key` of `fields` (shared with the inline form in sensor configs).
std::vector<perception::LandmarkClass> ReadClassList(Fields& fields, const std::string& key);
}  // namespace detail

}  // namespace fleetmap::config
