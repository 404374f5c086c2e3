#pragma once
// The figure of an exploration run in the paper's style (section 5, figures 6-7, 11 and 14):
// the explored polygons filled light, FULL edges blue, FREE edges red, the last visibility
// region yellow, landmarks as discs, the roadmap as brown dotted lines, and the trajectory,
// over the true walls in light grey. Builds the document; the caller saves it.
#include <string>
#include <vector>

#include "shared/exploration/exploration_loop.hpp"
#include "shared/viz/svg.hpp"

namespace fleetmap::exploration {

// `caption` lines are printed in a band above the map, next to the legend.
viz::SvgDocument DrawExploration(const ExplorationRun& run,
                                 const std::vector<std::string>& caption);

}  // namespace fleetmap::exploration
