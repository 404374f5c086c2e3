#pragma once
// The strategies compared in the benchmark (issue 3, section 5), all choosing among the same
// RDN_SAMPLE candidates with the same admissible path lengths:
// - kPaperGlimpse, kPaperPredicted: the paper's SELECT_NEW_POS with equation 1, step 2 by
//   glimpse or predicted perception (select_new_pos.hpp);
// - kNearestFrontier: frontier-based exploration (Yamauchi, "A frontier-based approach for
//   autonomous exploration", CIRA 1997): go to the frontier position with the shortest path;
// - kGainMinusDistance: next-best view of Gonzalez-Banos and Latombe ("Navigation strategies
//   for exploring indoor environments", IJRR 2002): maximise g(q) = A(q) e^(-lambda L(q)),
//   A(q) the unexplored area visible from q, L(q) the path length to q.
#include <cstdint>
#include <optional>
#include <string>

#include "central_planner/core/select_new_pos.hpp"

namespace fleetmap::planner {

enum class Strategy : std::uint8_t {
  kPaperGlimpse,
  kPaperPredicted,
  kNearestFrontier,
  kGainMinusDistance,
};

// "paper_glimpse", "paper_predicted", "nearest_frontier", "gain_minus_distance".
const char* ToString(Strategy strategy);
// The inverse of ToString; nullopt for an unknown name.
std::optional<Strategy> ParseStrategy(const std::string& name);

struct StrategyOptions {
  SelectOptions select;            // sampling, sensor, utility, step 2 (paper strategies)
  double gain_lambda = 0.2;        // lambda of Gonzalez-Banos and Latombe 2002, per metre
  std::size_t disc_segments = 48;  // polygon sides of a full visibility disc for A(q)
};

// Throws std::invalid_argument naming the field when an option is out of range.
void Validate(const StrategyOptions& options);

// The sensor's footprint at `pose`: a disc of max_range_m (omnidirectional) or the sector of
// the field of view centred on the heading, as a counter-clockwise polygon.
geometry::Polygon SensorFootprint(const geometry::Pose2& pose, const SensorModel& sensor,
                                  std::size_t disc_segments);

// A(q): the area of SensorFootprint minus its overlap with `explored` (polygon_ops
// Intersection). An estimate: occlusion by unseen walls is ignored.
double UnexploredVisibleArea(const geometry::Pose2& pose, const geometry::MultiPolygon& explored,
                             const SensorModel& sensor, std::size_t disc_segments);

// Chooses the next position with `strategy`. `glimpse` is required for kPaperGlimpse.
// The result's score is what the strategy maximised (log T; -L(q); A(q) e^(-lambda L(q))).
SelectResult SelectWithStrategy(Strategy strategy, const SelectionScene& scene,
                                const RobotContext& robot, const StrategyOptions& options, Rng& rng,
                                const GlimpseFn& glimpse = {});

}  // namespace fleetmap::planner
