// config/dds/fastdds_profiles.xml loads, every profile named in topics.hpp exists in it, the
// participant profile keeps traffic on loopback, and bad profile files give a clear error.
// No participant is created here (no middleware traffic in unit tests).
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "shared/common/errors.hpp"
#include "shared/dds/participant.hpp"
#include "shared/dds/return_code.hpp"
#include "shared/dds/topics.hpp"

namespace fleetmap::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace xml = eprosima::fastrtps::xmlparser;

std::string ProfilesFile() {
  return std::string(FLEETMAP_SOURCE_DIR) + "/" + std::string(kProfilesFileRelative);
}

TEST(ProfilesTest, ParticipantProfileIsLoopbackOnly) {
  ASSERT_NO_THROW(LoadProfiles(ProfilesFile()));
  fdds::DomainParticipantQos qos;
  ASSERT_EQ(fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                std::string(kLoopbackParticipantProfile), qos),
            ReturnCode::RETCODE_OK);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  int udp = 0;
  int shm = 0;
  for (const auto& descriptor : qos.transport().user_transports) {
    if (auto* u =
            dynamic_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(descriptor.get())) {
      ++udp;
      ASSERT_EQ(u->interfaceWhiteList.size(), 1u);
      EXPECT_EQ(u->interfaceWhiteList[0], "127.0.0.1");
    } else if (dynamic_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(
                   descriptor.get())) {
      ++shm;
    }
  }
  EXPECT_EQ(udp, 1);
  EXPECT_EQ(shm, 1);
  EXPECT_EQ(qos.transport().user_transports.size(), 2u);
  const auto& discovery = qos.wire_protocol().builtin.discovery_config;
  EXPECT_DOUBLE_EQ(discovery.leaseDuration.to_ns() * 1e-9, 2.0);
  EXPECT_DOUBLE_EQ(discovery.leaseDuration_announcementperiod.to_ns() * 1e-9, 0.5);
}

struct ExpectedQos {
  const TopicInfo& topic;
  eprosima::fastrtps::DurabilityQosPolicyKind durability;
  std::int32_t depth;
  bool liveliness_500ms;
  bool dynamic_memory;  // unbounded types must not preallocate their maximum size
};

TEST(ProfilesTest, EveryTopicHasItsWriterAndReaderProfileWithTheTopicsQos) {
  using namespace eprosima::fastrtps;
  ASSERT_NO_THROW(LoadProfiles(ProfilesFile()));
  const ExpectedQos expected[] = {
      {kRegionTopic, TRANSIENT_LOCAL_DURABILITY_QOS, 256, false, true},
      {kStateTopic, VOLATILE_DURABILITY_QOS, 1, true, false},
      {kAssignmentTopic, TRANSIENT_LOCAL_DURABILITY_QOS, 1, false, true},
      {kMapTopic, TRANSIENT_LOCAL_DURABILITY_QOS, 1, false, true},
      {kStatusTopic, TRANSIENT_LOCAL_DURABILITY_QOS, 1, false, true},
  };
  ASSERT_EQ(std::size(expected), kAllTopics.size());
  for (const auto& e : expected) {
    SCOPED_TRACE(std::string(e.topic.name));
    PublisherAttributes w;
    SubscriberAttributes r;
    ASSERT_EQ(xml::XMLProfileManager::fillPublisherAttributes(std::string(e.topic.writer_profile),
                                                              w, false),
              xml::XMLP_ret::XML_OK);
    ASSERT_EQ(xml::XMLProfileManager::fillSubscriberAttributes(std::string(e.topic.reader_profile),
                                                               r, false),
              xml::XMLP_ret::XML_OK);
    EXPECT_EQ(w.qos.m_reliability.kind, RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(r.qos.m_reliability.kind, RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(w.qos.m_durability.kind, e.durability);
    EXPECT_EQ(r.qos.m_durability.kind, e.durability);
    EXPECT_EQ(w.topic.historyQos.kind, KEEP_LAST_HISTORY_QOS);
    EXPECT_EQ(w.topic.historyQos.depth, e.depth);
    EXPECT_EQ(r.topic.historyQos.depth, e.depth);
    if (e.topic.keyed) {
      EXPECT_GE(w.topic.resourceLimitsQos.max_instances, 64);
    }
    if (e.liveliness_500ms) {
      EXPECT_EQ(w.qos.m_liveliness.kind, AUTOMATIC_LIVELINESS_QOS);
      EXPECT_EQ(w.qos.m_liveliness.lease_duration.to_ns(), 500'000'000);
      EXPECT_EQ(r.qos.m_liveliness.lease_duration.to_ns(), 500'000'000);
    }
    const auto dynamic = rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
    EXPECT_EQ(w.historyMemoryPolicy == dynamic, e.dynamic_memory);
    EXPECT_EQ(r.historyMemoryPolicy == dynamic, e.dynamic_memory);
  }
}

TEST(ProfilesTest, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadProfiles(std::string(FLEETMAP_SOURCE_DIR) + "/config/dds/no_such.xml"),
               InputError);
}

TEST(ProfilesTest, MalformedFileIsAnInputErrorNamingTheFile) {
  const std::filesystem::path dir(FLEETMAP_TEST_OUTPUT_DIR);
  std::filesystem::create_directories(dir);
  const auto path = (dir / "dds_bad_profiles.xml").string();
  std::ofstream(path) << "<dds><profiles><participant profile_name=\"x\"><rtps>";  // cut short
  try {
    LoadProfiles(path);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), path);
  }
}

TEST(ProfilesTest, UnknownElementIsAnInputError) {
  // Fast DDS' parser rejects element names it does not know, so loading the real file is a check
  // of its element names against Fast DDS 2.9.
  const std::filesystem::path dir(FLEETMAP_TEST_OUTPUT_DIR);
  std::filesystem::create_directories(dir);
  const auto path = (dir / "dds_unknown_element.xml").string();
  std::ofstream(path) << "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\">"
                         "<profiles><data_writer profile_name=\"fleetmap_test_unknown\"><qos>"
                         "<reliabilty><kind>RELIABLE</kind></reliabilty>"
                         "</qos></data_writer></profiles></dds>";
  EXPECT_THROW(LoadProfiles(path), InputError);
}

TEST(ProfilesTest, ParticipantWithUnknownProfileThrows) {
  ParticipantOptions options;
  options.domain_id = 0;
  options.profiles_file = ProfilesFile();
  options.profile_name = "no_such_profile";
  EXPECT_THROW(Participant participant(options), DdsError);
}

}  // namespace
}  // namespace fleetmap::dds
