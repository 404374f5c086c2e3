// SegmentIndex::Distance (d_l of RDN_SAMPLE) searches squares growing to the cap: it must give
// the minimum over every segment, capped, as the plain scan does, for every cap.
#include "central_planner/core/selection_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "shared/common/rng.hpp"

namespace fleetmap::planner {
namespace {

using geometry::Segment;
using geometry::Vec2;

double PlainDistance(const std::vector<Segment>& segments, const Vec2& p, double cap) {
  double best = cap;
  for (const Segment& s : segments) best = std::min(best, geometry::DistanceToSegment(p, s));
  return best;
}

TEST(SegmentIndexTest, DistanceIsThePlainScansCappedMinimumForEveryCap) {
  Rng rng = MakeRng(5);
  std::uniform_real_distribution<double> u(0.0, 30.0), d(-2.0, 2.0);
  std::vector<Segment> segments;
  for (int k = 0; k < 300; ++k) {  // short walls and a few long ones crossing many cells
    const Vec2 a(u(rng), u(rng));
    segments.push_back({a, a + (k % 25 == 0 ? 6.0 : 1.0) * Vec2(d(rng), d(rng))});
  }
  const SegmentIndex index(segments, 1.0);
  std::uniform_real_distribution<double> q(-3.0, 33.0);
  int below_cap = 0;
  for (const double cap : {0.0, 0.1, 0.5, 0.7, 1.0, 3.0, 40.0}) {
    for (int k = 0; k < 2000; ++k) {
      const Vec2 p(q(rng), q(rng));
      const double expected = PlainDistance(segments, p, cap);
      ASSERT_EQ(index.Distance(p, cap), expected) << "cap " << cap << " at " << p.transpose();
      below_cap += expected < cap;
    }
  }
  EXPECT_GT(below_cap, 5000);
}

TEST(SegmentIndexTest, DistanceWithoutSegmentsIsTheCap) {
  const SegmentIndex index({}, 1.0);
  EXPECT_EQ(index.Distance({1.0, 2.0}, 0.8), 0.8);
}

}  // namespace
}  // namespace fleetmap::planner
