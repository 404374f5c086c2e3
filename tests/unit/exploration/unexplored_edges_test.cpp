// ID_UNXP_AREAS' termination bookkeeping (shared/exploration/unexplored_edges.hpp): a free edge
// is left out after max_edge_attempts visits while it stays the same edge, and a visit that
// changed the edge (a corridor or a yard seen farther) does not count toward the changed one.
#include <gtest/gtest.h>

#include "shared/exploration/unexplored_edges.hpp"

namespace fleetmap::exploration {
namespace {

// A straight free edge from (0, y) to (length, y).
map::FreeEdge Edge(std::uint64_t id, double length, double y = 0.0) {
  map::FreeEdge e;
  e.id = id;
  e.chain = {{0.0, y}, {length, y}};
  e.length_m = length;
  return e;
}

TEST(UnexploredEdges, AnUnchangedEdgeIsGivenUpAfterMaxAttempts) {
  UnexploredEdges u({2, 0.5, 0.5});
  ASSERT_EQ(u.Update({Edge(1, 4.0)}).size(), 1u);
  ASSERT_TRUE(u.CountAttempt(1).has_value());
  EXPECT_EQ(u.Update({Edge(1, 4.0)}).size(), 1u);  // one visit: still in U_f
  u.CountAttempt(1);
  EXPECT_TRUE(u.edges().empty());  // U_f follows the count at once, as a journal replay has it
  EXPECT_TRUE(u.Update({Edge(1, 4.2)}).empty());   // two visits, 0.2 m change: given up
  EXPECT_TRUE(u.GivenUp({{2.0, 0.0}, 4.0}));
}

TEST(UnexploredEdges, AVisitThatChangedTheEdgeDoesNotCountTowardTheNewEdge) {
  UnexploredEdges u({2, 0.5, 0.5});
  // The edge grows by 0.6 m after each visit and its midpoint moves 0.3 m: within
  // attempt_radius_m of the last visit, but another edge each time, so it is never given up.
  for (int visit = 0; visit < 5; ++visit) {
    const double length = 4.0 + 0.6 * visit;
    const auto& left = u.Update({Edge(7, length)});
    ASSERT_EQ(left.size(), 1u) << "visit " << visit;
    const auto mark = u.CountAttempt(7);
    ASSERT_TRUE(mark.has_value());
    EXPECT_DOUBLE_EQ(mark->length_m, length);
  }
  // Back to the first edge (4.0 m): one visit was counted for it, a second gives it up.
  EXPECT_FALSE(u.GivenUp({{2.0, 0.0}, 4.0}));
  u.Update({Edge(7, 4.0)});
  u.CountAttempt(7);
  EXPECT_TRUE(u.Update({Edge(7, 4.0)}).empty());
}

TEST(UnexploredEdges, AnUnknownLengthMatchesEveryLengthAndOtherPlacesDoNotCount) {
  UnexploredEdges u({2, 0.5, 0.5});
  u.CountAttemptAt({{2.0, 0.0}, -1.0});  // e.g. a snapshot without lengths
  u.CountAttemptAt({{2.0, 0.0}, -1.0});
  EXPECT_TRUE(u.GivenUp({{2.1, 0.0}, 9.0}));
  EXPECT_FALSE(u.GivenUp({{2.0, 1.0}, 4.0}));  // 1 m away: another edge
  EXPECT_FALSE(UnexploredEdges({0, 0.5, 0.5}).GivenUp({{2.0, 0.0}, 4.0}));
  // edge_change_m 0 (the default): every visit near the midpoint counts, whatever the length.
  UnexploredEdges any({2, 0.5, 0.0});
  any.CountAttemptAt({{2.0, 0.0}, 4.0});
  any.CountAttemptAt({{2.0, 0.0}, 7.0});
  EXPECT_TRUE(any.GivenUp({{2.0, 0.0}, 9.0}));
}

TEST(UnexploredEdges, LeaveOutAllEmptiesUfAndKeepsItsEdgesOut) {
  UnexploredEdges u({2, 0.5, 0.5});
  u.Update({Edge(1, 4.0), Edge(2, 3.0, 5.0)});
  const std::vector<geometry::Vec2> left = u.LeaveOutAll();
  ASSERT_EQ(left.size(), 2u);
  EXPECT_DOUBLE_EQ(left[1].y(), 5.0);
  EXPECT_TRUE(u.edges().empty());
  EXPECT_TRUE(u.Update({Edge(1, 4.0), Edge(2, 3.0, 5.0), Edge(3, 2.0, 9.0)}).size() == 1u);
  EXPECT_TRUE(u.LeaveOutAll().size() == 1u);
  EXPECT_TRUE(u.LeaveOutAll().empty());
}

TEST(UnexploredEdges, StateRoundTripKeepsLengthsAndCounts) {
  UnexploredEdges u({2, 0.5, 0.5});
  u.Update({Edge(1, 4.0), Edge(2, 3.0, 5.0)});
  u.CountAttempt(1);
  u.CountAttempt(1);
  u.CountAttempt(2);
  u.MarkUnobservable({9.0, 9.0});
  UnexploredEdges v({2, 0.5, 0.5});
  v.Restore(u.State());
  ASSERT_EQ(v.State().attempts.size(), 2u);
  EXPECT_DOUBLE_EQ(v.State().attempts[0].edge.length_m, 4.0);
  EXPECT_EQ(v.State().attempts[0].count, 2u);
  EXPECT_TRUE(v.GivenUp({{2.0, 0.0}, 4.0}));
  EXPECT_FALSE(v.GivenUp({{2.0, 0.0}, 5.0}));
  EXPECT_FALSE(v.GivenUp({{1.5, 5.0}, 3.0}));
  EXPECT_TRUE(v.GivenUp({{9.0, 9.0}, 1.0}));
}

}  // namespace
}  // namespace fleetmap::exploration
