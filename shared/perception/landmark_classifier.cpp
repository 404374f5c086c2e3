#include "shared/perception/landmark_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>

namespace fleetmap::perception {
namespace {

std::optional<LandmarkClassProblem> Problem(const char* field, const std::string& message) {
  return LandmarkClassProblem{field, message};
}

std::optional<LandmarkClassProblem> CheckCovariance(const LandmarkClass& c) {
  const Eigen::Index d = c.mean.size();
  if (c.covariance.rows() != d || c.covariance.cols() != d)
    return Problem("covariance", "must be " + std::to_string(d) + "x" + std::to_string(d) +
                                     " like the mean, got " + std::to_string(c.covariance.rows()) +
                                     "x" + std::to_string(c.covariance.cols()));
  if (!c.covariance.allFinite()) return Problem("covariance", "has a non-finite entry");
  const double scale = std::max(1.0, c.covariance.cwiseAbs().maxCoeff());
  if ((c.covariance - c.covariance.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    return Problem("covariance", "is not symmetric");
  const Eigen::LLT<Eigen::MatrixXd> llt(c.covariance);
  if (llt.info() != Eigen::Success || !(llt.matrixL().toDenseMatrix().diagonal().minCoeff() > 0.0))
    return Problem("covariance", "is not positive definite");
  return std::nullopt;
}

}  // namespace

std::optional<LandmarkClassProblem> CheckLandmarkClass(const LandmarkClass& c) {
  if (c.name.empty()) return Problem("name", "must not be empty");
  if (!(std::isfinite(c.known_size_m) && c.known_size_m > 0.0))
    return Problem("known_size_m", "must be > 0, got " + std::to_string(c.known_size_m));
  if (c.mean.size() == 0) return Problem("mean", "must have at least one feature");
  if (!c.mean.allFinite()) return Problem("mean", "has a non-finite entry");
  if (auto p = CheckCovariance(c)) return p;
  if (!(std::isfinite(c.prior) && c.prior > 0.0))
    return Problem("prior", "must be > 0, got " + std::to_string(c.prior));
  return std::nullopt;
}

const char* ToString(ClassifyStatus status) {
  switch (status) {
    case ClassifyStatus::kLandmark: return "landmark";
    case ClassifyStatus::kObstacle: return "obstacle";
    case ClassifyStatus::kOutOfDatabase: return "out_of_database";
    case ClassifyStatus::kBadInput: return "bad_input";
  }
  return "unknown";
}

LandmarkClassifier::LandmarkClassifier(std::vector<LandmarkClass> classes,
                                       LandmarkClassifierOptions options)
    : classes_(std::move(classes)), options_(options) {
  if (classes_.empty()) throw std::invalid_argument("LandmarkClassifier: empty class database");
  if (!(options_.threshold >= 0.0 && options_.threshold <= 1.0))
    throw std::invalid_argument("LandmarkClassifier: threshold must be in [0, 1]");
  if (!(std::isfinite(options_.max_mahalanobis) && options_.max_mahalanobis >= 0.0))
    throw std::invalid_argument("LandmarkClassifier: max_mahalanobis must be >= 0");
  dimension_ = std::size_t(classes_.front().mean.size());
  std::set<std::string> names;
  double prior_sum = 0.0;
  for (std::size_t i = 0; i < classes_.size(); ++i) {
    const LandmarkClass& c = classes_[i];
    const std::string where = "LandmarkClassifier: class " + std::to_string(i) + " ('" + c.name + "') ";
    if (auto p = CheckLandmarkClass(c)) throw std::invalid_argument(where + p->field + ": " + p->message);
    if (std::size_t(c.mean.size()) != dimension_)
      throw std::invalid_argument(where + "mean: dimension differs from class 0");
    if (!names.insert(c.name).second) throw std::invalid_argument(where + "name: duplicate");
    prior_sum += c.prior;
  }
  const double log_2pi = std::log(2.0 * std::numbers::pi);
  for (const LandmarkClass& c : classes_) {
    const Eigen::MatrixXd l = Eigen::LLT<Eigen::MatrixXd>(c.covariance).matrixL();
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(l.rows(), l.cols());
    inverse_cholesky_.push_back(l.triangularView<Eigen::Lower>().solve(identity));
    const double log_det = 2.0 * l.diagonal().array().log().sum();
    log_normaliser_.push_back(std::log(c.prior / prior_sum) -
                              0.5 * (double(dimension_) * log_2pi + log_det));
  }
}

Classification LandmarkClassifier::Classify(const std::vector<double>& features) const {
  return Classify(Eigen::Map<const Eigen::VectorXd>(features.data(), Eigen::Index(features.size())));
}

Classification LandmarkClassifier::Classify(const Eigen::VectorXd& x) const {
  Classification out;
  if (std::size_t(x.size()) != dimension_ || !x.allFinite()) return out;  // kBadInput
  const std::size_t n = classes_.size();
  std::vector<double> log_joint(n), mahalanobis(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double m2 = (inverse_cholesky_[k] * (x - classes_[k].mean)).squaredNorm();
    mahalanobis[k] = std::sqrt(m2);
    log_joint[k] = log_normaliser_[k] - 0.5 * m2;
  }
  const double peak = *std::max_element(log_joint.begin(), log_joint.end());
  double sum = 0.0;
  for (const double lj : log_joint) sum += std::exp(lj - peak);
  const double log_evidence = peak + std::log(sum);
  out.posteriors.resize(n);
  for (std::size_t k = 0; k < n; ++k) out.posteriors[k] = std::exp(log_joint[k] - log_evidence);
  out.best_class = std::size_t(std::max_element(log_joint.begin(), log_joint.end()) - log_joint.begin());
  out.probability = out.posteriors[out.best_class];
  out.mahalanobis = mahalanobis[out.best_class];
  if (options_.max_mahalanobis > 0.0 && out.mahalanobis > options_.max_mahalanobis) {
    out.status = ClassifyStatus::kOutOfDatabase;
  } else {
    out.status = out.probability > options_.threshold ? ClassifyStatus::kLandmark
                                                      : ClassifyStatus::kObstacle;
  }
  return out;
}

ObservationResult MakeObservation(const LandmarkClassifier& classifier,
                                  const LandmarkDetection& detection,
                                  const geometry::Pose2& robot_pose, double focal_px) {
  if (!(std::isfinite(focal_px) && focal_px > 0.0))
    throw std::invalid_argument("MakeObservation: focal_px must be > 0 and finite");
  ObservationResult result;
  const bool pose_ok = std::isfinite(robot_pose.x) && std::isfinite(robot_pose.y) &&
                       std::isfinite(robot_pose.theta);
  if (!pose_ok || !std::isfinite(detection.bearing_rad) ||
      !(std::isfinite(detection.size_px) && detection.size_px > 0.0))
    return result;  // kBadInput
  result.classification = classifier.Classify(detection.features);
  if (result.classification.status != ClassifyStatus::kLandmark) return result;
  const LandmarkClass& c = classifier.classes()[result.classification.best_class];
  messages::LandmarkObservation obs;
  obs.landmark_id = detection.landmark_id;
  obs.class_name = c.name;
  obs.probability = result.classification.probability;
  obs.range_m = focal_px * c.known_size_m / detection.size_px;
  obs.bearing_rad = detection.bearing_rad;
  obs.position = robot_pose.Transform(
      {obs.range_m * std::cos(obs.bearing_rad), obs.range_m * std::sin(obs.bearing_rad)});
  result.observation = obs;
  return result;
}

}  // namespace fleetmap::perception
