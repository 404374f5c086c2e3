#pragma once
// Landmark identification, paper section 3.1: a detected object's feature vector is compared
// with a database of classes (posters, doors, columns, ...) learnt beforehand; the posterior of
// each class follows from Bayes rule over class-conditional Gaussians,
//   P(c | x) = p(x | c) P(c) / sum_k p(x | k) P(k),
// computed in the log domain and normalised with log-sum-exp. The best class's posterior is
// the paper's identification probability p_j; the object becomes a landmark only when p_j
// exceeds a threshold, otherwise it is a mere visibility obstacle. Range follows from the
// class's known size through the pinhole model: range = focal_px * known_size_m / size_px.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "shared/geometry/pose.hpp"
#include "shared/messages/messages.hpp"

namespace fleetmap::perception {

// One class of the database: name, physical size (width of posters and doors, diameter of
// columns), and the Gaussian of its features (mean and full covariance; a diagonal one is a
// covariance with zeros off the diagonal). Priors need not sum to one; they are normalised.
struct LandmarkClass {
  std::string name;
  double known_size_m = 0.5;
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
  double prior = 1.0;
};

// What is wrong with one class, if anything: `field` is "name", "known_size_m", "mean",
// "covariance" or "prior". Used by the constructor and by shared/config to name bad keys.
struct LandmarkClassProblem {
  std::string field;
  std::string message;
};
std::optional<LandmarkClassProblem> CheckLandmarkClass(const LandmarkClass& c);

struct LandmarkClassifierOptions {
  // p_j must exceed this for a detection to be a landmark (paper 3.1), in [0, 1].
  double threshold = 0.8;
  // When > 0, a detection whose Mahalanobis distance to the best class exceeds this is
  // outside the database (an unknown object) whatever its posterior; 0 disables the gate.
  double max_mahalanobis = 0.0;
};

enum class ClassifyStatus : std::uint8_t {
  kLandmark,        // p_j > threshold
  kObstacle,        // p_j <= threshold: a visibility obstacle only
  kOutOfDatabase,   // too far from every class (gate enabled)
  kBadInput,        // wrong feature dimension or a non-finite value; nothing computed
};

const char* ToString(ClassifyStatus status);

struct Classification {
  ClassifyStatus status = ClassifyStatus::kBadInput;
  std::size_t best_class = 0;
  double probability = 0.0;        // p_j, the posterior of best_class
  double mahalanobis = 0.0;        // to best_class
  std::vector<double> posteriors;  // one per class, summing to 1 (empty on bad input)
};

class LandmarkClassifier {
 public:
  // Throws std::invalid_argument on an empty database, a bad class (CheckLandmarkClass),
  // classes of different feature dimensions, duplicate names or options out of range.
  explicit LandmarkClassifier(std::vector<LandmarkClass> classes,
                              LandmarkClassifierOptions options = {});

  Classification Classify(const std::vector<double>& features) const;
  Classification Classify(const Eigen::VectorXd& features) const;

  const std::vector<LandmarkClass>& classes() const { return classes_; }
  std::size_t dimension() const { return dimension_; }
  const LandmarkClassifierOptions& options() const { return options_; }

 private:
  std::vector<LandmarkClass> classes_;
  LandmarkClassifierOptions options_;
  std::size_t dimension_ = 0;
  std::vector<Eigen::MatrixXd> inverse_cholesky_;  // L^-1 with covariance = L L^T
  std::vector<double> log_normaliser_;             // log prior - 0.5 log det(2 pi covariance)
};

// A camera detection in the robot frame, before classification: bearing of the object's
// centre (counter-clockwise from the heading), apparent size in pixels, feature vector.
// landmark_id is a data association when one is known (the simulator's ground truth or a
// tracker), else 0.
struct LandmarkDetection {
  std::uint32_t landmark_id = 0;
  double bearing_rad = 0.0;
  double size_px = 0.0;
  std::vector<double> features;
};

struct ObservationResult {
  Classification classification;
  // Filled only when classification.status == kLandmark.
  std::optional<messages::LandmarkObservation> observation;
};

// Classifies `detection` and, for a landmark, builds the message: range from the best class's
// known size (pinhole), position in the world frame from `robot_pose`. A non-positive or
// non-finite size or bearing gives kBadInput; throws std::invalid_argument on a bad focal_px.
ObservationResult MakeObservation(const LandmarkClassifier& classifier,
                                  const LandmarkDetection& detection,
                                  const geometry::Pose2& robot_pose, double focal_px);

}  // namespace fleetmap::perception
