#pragma once
// Options of the agent's perception pipeline (perception_pipeline.hpp) and of the rules by
// which it trusts a scan match (match_gate.hpp): paper sections 3.2-3.3 plus the localisation
// between sensing operations that keeps odometry errors small (ARCHITECTURE.md, "Localisation
// under odometry noise").
#include <cstddef>

#include "shared/perception/line_fitter.hpp"
#include "shared/perception/local_region.hpp"
#include "shared/perception/scan_matcher.hpp"

namespace fleetmap::agent {

struct PerceptionPipelineOptions {
  perception::LineFitterOptions fit;
  perception::LocalRegionOptions region;
  perception::ScanMatcherOptions match;
  bool matching_enabled = true;
  std::size_t model_scans = 3;  // recent scans kept as the matching model
  // Spacing of the model points along the map's FULL edges and the scans' fitted lines.
  double model_point_spacing_m = 0.05;
  // Below: the correction is refused, odometry kept. Low on purpose: the confidence is
  // overlap * (1 - H / truncation), and a scan that looks half into unmapped space (a robot
  // entering a room) scores about 0.25 however well its mapped half fits. Refusing such
  // scans let odometry error into the map (docs/benchmark.md, problem 1, 20 Dec 2026); the
  // matcher's own overlap floor and the Mahalanobis gate below still refuse bad matches.
  double min_match_confidence = 0.05;
  // Without the odometry prior, a correction must lower the two-sided partial Hausdorff
  // distance of the odometry guess by at least this (metres); otherwise the guess is as good
  // an explanation and is kept. This refuses corrections along ambiguous corridors that only
  // trade one alignment for another.
  double min_score_improvement_m = 0.002;
  // The same with the prior. A match within confirm_mahalanobis, confirm_max_m and
  // confirm_max_rad of the estimate needs no improvement: it confirms the estimate, whose
  // covariance it replaces. A larger correction needs min_correction_confidence too: partly
  // new views slid onto known walls score lower.
  double min_score_improvement_with_prior_m = 0.002;
  double confirm_mahalanobis = 1.0;
  double confirm_max_m = 0.02;
  double confirm_max_rad = 0.0087;  // 0.5 degree
  double min_correction_confidence = 0.5;
  // Position variance (m^2) added per perception when matching is refused or off; the
  // heading variance grows by the same number in rad^2. 0 by default: the odometry model
  // already grows the covariance with the motion, and a robot that did not move is not less
  // sure of its pose because one scan was refused (with 0.01 the next match searched +-0.3 m
  // and slid along a lone wall; problem 1).
  double unmatched_variance = 0.0;

  // The estimate's covariance is a Gaussian prior of the match (ScanMatcher::Match with a
  // covariance), widened to at least these standard deviations (the covariance a match
  // leaves is optimistic); false matches without a prior, as before.
  bool use_odometry_prior = true;
  double prior_min_sigma_m = 0.02;
  double prior_min_sigma_rad = 0.01;
  // With the prior, the search window is this many prior standard deviations, within the
  // bounds below: a long turn's heading error stays inside it, and a well-localised robot
  // does not search as far as a wall's other face or the next parallel wall.
  double window_sigmas = 3.0;
  double min_search_window_m = 0.1;
  double max_search_window_m = 0.6;
  double min_search_window_rad = 0.035;
  double max_search_window_rad = 0.35;
  // A correction farther from the estimate than this Mahalanobis distance under the prior
  // (chi-square, 3 degrees of freedom: 4 keeps 99.9 %) is refused as implausible for the
  // odometry: typically a partly new view slid onto known walls.
  double max_correction_mahalanobis = 4.0;

  // Between sensing operations the agent matches a scan after every motion command
  // (RobotBelief::Localise; no region is emitted), so odometry errors are corrected while the
  // robot still sees mapped walls instead of growing until the next sensing operation, which
  // faces the unexplored side of a free edge.
  bool match_during_motion = true;
  // Turns longer than this are made in steps of at most this, each followed by such a scan
  // (0: in one piece): consecutive scans of a 180-degree laser then overlap by seven eighths.
  double max_turn_per_match_rad = 0.39269908169872414;  // 22.5 degrees
  // When the model refuses a localisation scan, match it against the previous scan alone
  // (scan odometry: the motion since that scan is measured, its error is not removed).
  bool relative_matching = true;
  double min_relative_confidence = 0.15;
};

}  // namespace fleetmap::agent
