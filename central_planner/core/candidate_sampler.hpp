#pragma once
// RDN_SAMPLE(n, u_f, R, M) of the paper's SELECT_NEW_POS (section 3): random positions near a
// free edge u_f, drawn uniformly in a band on the explored side of it, kept only if they lie in
// the safe region C_r- (section 4), keep a clearance from full edges (the paper: "positions
// near walls and objects will be discarded because many sensors become blind when the objects
// are very near") and see the free edge within the sensor's range. A candidate faces the point
// of the edge it sees, so a limited field of view contains it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "central_planner/core/selection_index.hpp"
#include "central_planner/core/selection_scene.hpp"

namespace fleetmap::planner {

struct SamplerOptions {
  std::size_t samples_per_edge = 12;    // the paper's n: positions kept per free edge
  std::size_t max_draws_per_edge = 48;  // draws per edge before giving up on reaching n
  double band_min_m = 0.3;              // distance of the band from the free edge, inner bound
  double band_max_m = 2.0;              // outer bound
  // When the band keeps no position, one more round of draws out to this distance (0: none).
  // A free edge seen through a gap ends a thin wedge of explored space whose band lies outside
  // C_r-; farther back along the wedge, through the gap, are the positions that see it
  // (docs/benchmark.md, problems 9 and 10).
  double far_band_max_m = 5.0;
  // Minimum distance to a full edge. The default is the safe region's own clearance (robot
  // radius 0.25 m + margin 0.05 m): the simulated laser sees from 2 cm on, so closeness to walls
  // is left to the utility's f_min step (paper figure 1) rather than refused outright; a larger
  // value refuses every position in a passage narrower than twice it (0.4 m lost the 0.8 m wide
  // way along KTH 0510034691's outer wall, docs/benchmark.md problem 4).
  double wall_clearance_m = 0.3;
  double d_l_search_m = 1.0;            // d_l is exact up to this distance, reported as it beyond
                                        // (f_min needs it only below its threshold t)
  double sight_tolerance_m = 0.02;      // sight lines end this far before their boundary target
};

// Throws std::invalid_argument naming the field when an option is out of range.
void Validate(const SamplerOptions& options);

// One sampled position that passed every test.
struct Candidate {
  geometry::Pose2 pose;             // position; heading faces `target`
  std::size_t edge_index = 0;       // index into SelectionScene::free_edges it was drawn for
  std::uint64_t edge_id = 0;        // that free edge's id
  geometry::Vec2 target{0.0, 0.0};  // the point of that free edge seen from here
  double d_l = 0.0;                 // distance to the nearest full edge (capped at d_l_search_m)
};

// How many draws were made and why the rejected ones were rejected.
struct SampleStats {
  std::size_t drawn = 0;
  std::size_t kept = 0;
  std::size_t outside_safe_region = 0;
  std::size_t near_wall = 0;
  std::size_t edge_not_visible = 0;
};

struct SampleResult {
  std::vector<Candidate> candidates;
  SampleStats stats;
};

// RDN_SAMPLE for the free edge scene.free_edges[edge_index]; appends to `out`.
// Throws std::invalid_argument on a bad index or options.
void SampleNearFreeEdge(const SelectionScene& scene, const SceneIndex& index,
                        std::size_t edge_index, const SensorModel& sensor,
                        const SamplerOptions& options, Rng& rng, SampleResult& out);

// Step 1 of SELECT_NEW_POS: RDN_SAMPLE for every free edge, in order (L_q = union of l_n).
SampleResult SampleCandidates(const SelectionScene& scene, const SceneIndex& index,
                              const SensorModel& sensor, const SamplerOptions& options, Rng& rng);

// The same, indexing the scene itself.
SampleResult SampleCandidates(const SelectionScene& scene, const SensorModel& sensor,
                              const SamplerOptions& options, Rng& rng);

}  // namespace fleetmap::planner
