#include "robot_agent/node/agent_report.hpp"

namespace fleetmap::agent {

namespace {

nlohmann::json Trajectory(const std::vector<geometry::Pose2>& poses) {
  nlohmann::json out = nlohmann::json::array();
  for (const geometry::Pose2& p : poses) out.push_back({p.x, p.y, p.theta});
  return out;
}

}  // namespace

double MeanLocalizationError(const std::vector<AgentSensing>& sensing) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const AgentSensing& s : sensing) {
    if (!s.truth) continue;
    sum += (s.estimate.Translation() - s.truth->Translation()).norm();
    ++n;
  }
  return n == 0 ? 0.0 : sum / static_cast<double>(n);
}

nlohmann::json AgentReportJson(const AgentService& service, const std::string& exit_reason,
                               std::size_t regions_resent, const LinkRecoveries& recoveries) {
  return {{"robot_id", service.robot_id()},
          {"backend", service.backend().Name()},
          {"exit", exit_reason},
          {"distance_m", service.distance_m()},
          {"rotation_rad", service.rotation_rad()},
          {"sensing_operations", service.sensing().size()},
          {"localization_error_m", MeanLocalizationError(service.sensing())},
          {"scan_matches", {{"attempted", service.belief().matches_attempted()},
                            {"accepted", service.belief().matches_accepted()},
                            {"motion_attempted", service.belief().motion_matches_attempted()},
                            {"motion_accepted", service.belief().motion_matches_accepted()}}},
          {"map_version", service.map_version()},
          {"regions_resent", regions_resent},
          {"link_recoveries", {{"region_writers", recoveries.region_writers},
                               {"participants", recoveries.participants},
                               {"interface_changes", recoveries.interface_changes}}},
          {"wall_crossings", service.backend().WallCrossings()},
          {"trajectory", {{"true", Trajectory(service.true_trajectory())},
                          {"estimated", Trajectory(service.estimated_trajectory())}}}};
}

}  // namespace fleetmap::agent
