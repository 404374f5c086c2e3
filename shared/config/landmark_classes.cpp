#include "shared/config/landmark_classes.hpp"

#include <set>

#include "shared/config/yaml_fields.hpp"

namespace fleetmap::config {
namespace detail {
namespace {

Eigen::MatrixXd ReadCovariance(Fields& f, std::size_t dim) {
  const bool has_sigma = f.Has("sigma"), has_cov = f.Has("covariance");
  if (has_sigma == has_cov) f.FailInput(has_sigma ? "covariance" : "sigma", "give exactly one of sigma or covariance");
  if (has_sigma) {
    const std::vector<double> sigma = f.Numbers("sigma");
    if (sigma.size() != dim)
      f.Fail("sigma", "must have " + std::to_string(dim) + " entries like mean, got " + std::to_string(sigma.size()));
    Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(Eigen::Index(dim), Eigen::Index(dim));
    for (std::size_t i = 0; i < dim; ++i) {
      if (!(sigma[i] > 0.0))
        f.Fail("sigma[" + std::to_string(i) + "]", "must be > 0, got " + FormatValue(sigma[i]));
      cov(Eigen::Index(i), Eigen::Index(i)) = sigma[i] * sigma[i];
    }
    return cov;
  }
  const std::vector<std::vector<double>> rows = f.Rows("covariance");
  Eigen::MatrixXd cov(Eigen::Index(rows.size()), Eigen::Index(dim));
  if (rows.size() != dim) f.Fail("covariance", "must have " + std::to_string(dim) + " rows, got " + std::to_string(rows.size()));
  for (std::size_t r = 0; r < dim; ++r) {
    if (rows[r].size() != dim)
      f.Fail("covariance[" + std::to_string(r) + "]", "must have " + std::to_string(dim) +
                                                          " entries, got " + std::to_string(rows[r].size()));
    for (std::size_t c = 0; c < dim; ++c) cov(Eigen::Index(r), Eigen::Index(c)) = rows[r][c];
  }
  return cov;
}

perception::LandmarkClass ReadClass(Fields& f) {
  perception::LandmarkClass c;
  c.name = f.String("name", "");
  if (c.name.empty()) f.FailInput("name", "is required");
  c.known_size_m = f.Number("known_size_m", 0.0, Range::Above(0.0));
  if (!f.Has("known_size_m")) f.FailInput("known_size_m", "is required");
  c.prior = f.Number("prior", 1.0, Range::Above(0.0));
  const std::vector<double> mean = f.Numbers("mean");
  if (mean.empty()) f.FailInput("mean", "is required (a non-empty list of numbers)");
  c.mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), Eigen::Index(mean.size()));
  c.covariance = ReadCovariance(f, mean.size());
  f.Finish();
  if (auto problem = perception::CheckLandmarkClass(c)) f.Fail(problem->field, problem->message);
  return c;
}

}  // namespace

std::vector<perception::LandmarkClass> ReadClassList(Fields& fields, const std::string& key) {
  std::vector<perception::LandmarkClass> classes;
  std::set<std::string> names;
  for (Fields& item : fields.SectionList(key)) {
    classes.push_back(ReadClass(item));
    const perception::LandmarkClass& c = classes.back();
    if (!names.insert(c.name).second) item.Fail("name", "duplicate class name '" + c.name + "'");
    if (c.mean.size() != classes.front().mean.size())
      item.Fail("mean", "has " + std::to_string(c.mean.size()) + " features, class '" +
                            classes.front().name + "' has " + std::to_string(classes.front().mean.size()));
  }
  if (fields.Has(key) && classes.empty()) fields.Fail(key, "must list at least one class");
  return classes;
}

}  // namespace detail

std::vector<perception::LandmarkClass> ParseLandmarkClasses(const std::string& yaml_text,
                                                            const std::string& source) {
  detail::Fields root = detail::ParseDocument(yaml_text, source);
  if (!root.Has("classes")) root.FailInput("classes", "is required");
  auto classes = detail::ReadClassList(root, "classes");
  root.Finish();
  return classes;
}

std::vector<perception::LandmarkClass> LoadLandmarkClasses(const std::string& path) {
  return ParseLandmarkClasses(detail::ReadFile(path), path);
}

}  // namespace fleetmap::config
