// Integration: Fast DDS 2.9 -> Cyclone DDS 0.10 on loopback. fleetmap_test_publisher (Fast DDS,
// types by fastddsgen) and cyclone_reader (Cyclone, types by idlc from the same
// idl/fleetmap.idl) run as separate processes on a random domain id; Cyclone is kept on
// 127.0.0.1 by tests/interop/cyclonedds_loopback.xml. The regions and the map the reader decodes
// must equal what was published: robot id, sequence number, stamp, pose, every vertex and edge
// label, holes, landmark ids and class names (one with a quote and a non-ASCII character), map
// version and sizes. Run once per Fast DDS participant profile: the default (UDP on lo plus
// shared memory) and UDP only.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/interop/child_process.hpp"
#include "tests/interop/interop_samples.hpp"
#include "tests/test_domains.hpp"

namespace fleetmap::interop {
namespace {

using nlohmann::json;
constexpr std::uint32_t kRobot = 5;
constexpr std::uint64_t kRegions = 4;
constexpr std::uint64_t kMapVersion = 9;

void ExpectRing(const json& got, const geometry::LabelledRing& want) {
  ASSERT_EQ(got.at("vertices").size(), want.vertices.size());
  for (std::size_t i = 0; i < want.vertices.size(); ++i) {
    EXPECT_EQ(got["vertices"][i][0].get<double>(), want.vertices[i].x()) << "vertex " << i;
    EXPECT_EQ(got["vertices"][i][1].get<double>(), want.vertices[i].y()) << "vertex " << i;
  }
  ASSERT_EQ(got.at("kinds").size(), want.kinds.size());
  for (std::size_t i = 0; i < want.kinds.size(); ++i)
    EXPECT_EQ(got["kinds"][i], geometry::ToString(want.kinds[i])) << "edge " << i;
}

void ExpectPolygon(const json& got, const geometry::LabelledPolygon& want) {
  ExpectRing(got.at("outer"), want.outer);
  ASSERT_EQ(got.at("holes").size(), want.holes.size());
  for (std::size_t h = 0; h < want.holes.size(); ++h) ExpectRing(got["holes"][h], want.holes[h]);
}

void ExpectRegion(const json& got, const messages::VisibilityRegion& want) {
  EXPECT_EQ(got.at("robot_id"), want.robot_id);
  EXPECT_EQ(got.at("stamp").get<double>(), want.stamp);
  EXPECT_EQ(got.at("pose").at("x").get<double>(), want.pose.pose.x);
  EXPECT_EQ(got.at("pose").at("theta").get<double>(), want.pose.pose.theta);
  ExpectPolygon(got.at("region"), want.region);
  ASSERT_EQ(got.at("landmarks").size(), want.landmarks.size());
  for (std::size_t i = 0; i < want.landmarks.size(); ++i) {
    EXPECT_EQ(got["landmarks"][i].at("landmark_id"), want.landmarks[i].landmark_id);
    EXPECT_EQ(got["landmarks"][i].at("class_name"), want.landmarks[i].class_name);
    EXPECT_EQ(got["landmarks"][i].at("probability").get<double>(), want.landmarks[i].probability);
  }
  EXPECT_EQ(got.at("corners"), want.corners);
  EXPECT_EQ(got.at("end_points"), want.end_points);
}

void ExpectMap(const json& got, const messages::MapUpdate& want) {
  EXPECT_EQ(got.at("version"), want.version);
  EXPECT_EQ(got.at("stamp").get<double>(), want.stamp);
  ASSERT_EQ(got.at("polygons").size(), want.polygons.size());
  for (std::size_t i = 0; i < want.polygons.size(); ++i) {
    EXPECT_EQ(got["polygons"][i].at("robot_id"), want.polygons[i].robot_id);
    ExpectPolygon(got["polygons"][i].at("polygon"), want.polygons[i].polygon);
  }
  ASSERT_EQ(got.at("landmarks").size(), want.landmarks.size());
  for (std::size_t i = 0; i < want.landmarks.size(); ++i)
    EXPECT_EQ(got["landmarks"][i].at("class_name"), want.landmarks[i].class_name);
  EXPECT_EQ(got.at("milestones"), want.milestones.size());
  EXPECT_EQ(got.at("roadmap"), want.roadmap.size());
}

class CycloneInteropTest : public ::testing::TestWithParam<const char*> {};

TEST_P(CycloneInteropTest, CycloneDecodesWhatFastDdsPublished) {
  const int domain = static_cast<int>(test::RandomTestDomain("cyclone_interop_test"));
  ChildProcess publisher(
      {FLEETMAP_TEST_PUBLISHER, "--domain", std::to_string(domain), "--regions",
       std::to_string(kRegions), "--robot-id", std::to_string(kRobot), "--map-version",
       std::to_string(kMapVersion), "--participant-profile", GetParam(), "--wait-for", "region,map",
       "--timeout", "40", "--linger", "0.5"},
      {});
  ChildProcess reader(
      {FLEETMAP_CYCLONE_READER, std::to_string(domain), std::to_string(kRegions), "40"},
      {std::string("CYCLONEDDS_URI=file://") + FLEETMAP_CYCLONE_CONFIG});
  const auto lines = Lines(reader.ReadAll());
  EXPECT_EQ(reader.Wait(), 0) << "Cyclone did not get every sample; domain " << domain;
  EXPECT_EQ(publisher.Wait(), 0) << "Fast DDS saw no acknowledging Cyclone reader";
  std::map<std::uint64_t, json> regions;
  std::vector<json> maps;
  for (const auto& line : lines) {
    const json sample = json::parse(line);
    if (sample.at("topic") == "fleetmap/robot/region")
      regions[sample.at("sequence_number").get<std::uint64_t>()] = sample;
    else
      maps.push_back(sample);
  }
  ASSERT_EQ(regions.size(), kRegions);
  for (std::uint64_t seq = 1; seq <= kRegions; ++seq) {
    SCOPED_TRACE("region " + std::to_string(seq));
    ASSERT_EQ(regions.count(seq), 1u);
    ExpectRegion(regions[seq], InteropRegion(kRobot, seq));
  }
  ASSERT_EQ(maps.size(), 1u);
  ExpectMap(maps[0], InteropMap(kMapVersion));
}

INSTANTIATE_TEST_SUITE_P(FastDdsProfiles, CycloneInteropTest,
                         ::testing::Values("fleetmap_loopback_participant",
                                           "fleetmap_loopback_udp_only"));

}  // namespace
}  // namespace fleetmap::interop
