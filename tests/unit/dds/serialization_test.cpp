// Serialisation through the generated PubSubTypes (what Fast DDS does on write and on receive):
// core -> IDL -> CDR payload -> IDL -> core for VisibilityRegion and MapUpdate, keys per robot,
// and malformed payloads (truncated, absurd sequence length, out-of-range enum on the wire).
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "shared/dds/conversions.hpp"
#include "shared/dds/idl_types.hpp"
#include "tests/unit/dds/sample_messages.hpp"

namespace fleetmap::dds {
namespace {

using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using testing::ExpectEqual;

template <typename PubSub, typename Idl>
SerializedPayload_t Serialize(PubSub& type, Idl& sample) {
  SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  EXPECT_GT(payload.length, 4u);
  EXPECT_LE(payload.length, payload.max_size);
  return payload;
}

TEST(SerializationTest, VisibilityRegionThroughCdr) {
  const auto core = testing::SampleRegion();
  auto idl = ToIdl(core);
  ::fleetmap::VisibilityRegionPubSubType type;
  EXPECT_EQ(type.getName(), std::string("fleetmap::VisibilityRegion"));
  auto payload = Serialize(type, idl);
  ::fleetmap::VisibilityRegion received;
  ASSERT_TRUE(type.deserialize(&payload, &received));
  const auto back = FromIdl(received);
  ASSERT_TRUE(back.Ok()) << ToString(back.status);
  ExpectEqual(core, back.value);
}

TEST(SerializationTest, MapUpdateThroughCdr) {
  const auto core = testing::SampleMapUpdate();
  auto idl = ToIdl(core);
  ::fleetmap::MapUpdatePubSubType type;
  auto payload = Serialize(type, idl);
  ::fleetmap::MapUpdate received;
  ASSERT_TRUE(type.deserialize(&payload, &received));
  const auto back = FromIdl(received);
  ASSERT_TRUE(back.Ok()) << ToString(back.status);
  ExpectEqual(core, back.value);
}

TEST(SerializationTest, RegionIsKeyedByRobotId) {
  ::fleetmap::VisibilityRegionPubSubType type;
  EXPECT_TRUE(type.m_isGetKeyDefined);
  auto a = ToIdl(testing::SampleRegion(1));
  auto a_later = ToIdl(testing::SampleRegion(1));
  a_later.sequence_number(a.sequence_number() + 1);
  auto b = ToIdl(testing::SampleRegion(2));
  InstanceHandle_t key_a, key_a_later, key_b;
  ASSERT_TRUE(type.getKey(&a, &key_a));
  ASSERT_TRUE(type.getKey(&a_later, &key_a_later));
  ASSERT_TRUE(type.getKey(&b, &key_b));
  EXPECT_EQ(key_a, key_a_later);
  EXPECT_NE(key_a, key_b);
  EXPECT_FALSE(::fleetmap::MapUpdatePubSubType().m_isGetKeyDefined);
}

TEST(SerializationTest, TruncatedPayloadIsRejected) {
  auto idl = ToIdl(testing::SampleRegion());
  ::fleetmap::VisibilityRegionPubSubType type;
  auto payload = Serialize(type, idl);
  for (const std::uint32_t length : {payload.length / 2, 20u, 6u}) {
    payload.length = length;
    ::fleetmap::VisibilityRegion received;
    EXPECT_FALSE(type.deserialize(&payload, &received)) << "length " << length;
  }
}

TEST(SerializationTest, AbsurdSequenceLengthIsRejectedWithoutAllocating) {
  messages::MapUpdate core;
  core.milestones = {{1, 2, 3}};
  auto idl = ToIdl(core);
  ::fleetmap::MapUpdatePubSubType type;
  auto payload = Serialize(type, idl);
  // Layout after the 4-byte encapsulation: version (8), stamp (8), polygons length (4) ...
  const std::uint32_t huge = 0xFFFFFFF0u;
  std::memcpy(payload.data + 4 + 16, &huge, sizeof(huge));  // host order = the payload's (LE)
  ::fleetmap::MapUpdate received;
  EXPECT_FALSE(type.deserialize(&payload, &received));
}

TEST(SerializationTest, OutOfRangeEnumOnTheWireBecomesAnErrorStatus) {
  auto idl = ToIdl(testing::SampleState(messages::RobotMode::kMoving));
  ::fleetmap::RobotStatePubSubType type;
  auto payload = Serialize(type, idl);
  // RobotState: robot_id (4), pad (4), stamp (8), pose 3 x 8, covariance 9 x 8, then mode.
  const std::size_t mode_offset = 4 + 4 + 4 + 8 + 24 + 72;
  std::uint32_t mode = 0;
  std::memcpy(&mode, payload.data + mode_offset, sizeof(mode));
  ASSERT_EQ(mode, static_cast<std::uint32_t>(::fleetmap::ROBOT_MOVING));
  const std::uint32_t bad = 1234;
  std::memcpy(payload.data + mode_offset, &bad, sizeof(bad));
  ::fleetmap::RobotState received;
  ASSERT_TRUE(type.deserialize(&payload, &received));  // CDR carries enums as plain uint32
  EXPECT_EQ(FromIdl(received).status, ConversionStatus::kBadRobotMode);
}

}  // namespace
}  // namespace fleetmap::dds
