#include "shared/dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/qos/TopicQos.hpp>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "shared/common/errors.hpp"
#include "shared/dds/return_code.hpp"

namespace fleetmap::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

fdds::DomainParticipantFactory& Factory() {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory == nullptr) throw DdsError("DomainParticipantFactory::get_instance returned null");
  return *factory;
}

fdds::DomainParticipant* CreateRawParticipant(const ParticipantOptions& options) {
  auto& factory = Factory();
  const auto domain = static_cast<fdds::DomainId_t>(options.domain_id);
  if (!options.profile_name.empty()) {
    auto* participant = factory.create_participant_with_profile(domain, options.profile_name);
    if (participant == nullptr) {
      throw DdsError("create_participant_with_profile(domain " + std::to_string(domain) +
                     ", profile '" + options.profile_name +
                     "') failed: profile not loaded or domain id invalid");
    }
    return participant;
  }
  auto* participant = factory.create_participant(domain, factory.get_default_participant_qos());
  if (participant == nullptr) {
    throw DdsError("create_participant(domain " + std::to_string(domain) + ") failed");
  }
  return participant;
}

}  // namespace

void LoadProfiles(const std::string& file) {
  auto& factory = Factory();
  ThrowIfFailed(factory.load_profiles(), "DomainParticipantFactory::load_profiles");
  if (file.empty()) return;
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file, "Fast DDS XML profile file not found");
  }
  if (factory.load_XML_profiles_file(file) != ReturnCode::RETCODE_OK) {
    throw InputError(file, "Fast DDS rejected the XML profiles (its log names the element)");
  }
}

Participant::Participant(const ParticipantOptions& options) : domain_id_(options.domain_id) {
  LoadProfiles(options.profiles_file);
  participant_ = CreateRawParticipant(options);
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    Factory().delete_participant(participant_);
    throw DdsError("could not create the Publisher or Subscriber");
  }
}

Participant::~Participant() {
  // Errors cannot be reported from a destructor; Fast DDS logs them itself.
  (void)participant_->delete_contained_entities();
  if (auto* factory = fdds::DomainParticipantFactory::get_instance(); factory != nullptr) {
    (void)factory->delete_participant(participant_);
  }
}

fdds::Topic* Participant::FindOrCreateTopic(const TopicInfo& topic, fdds::TypeSupport type) {
  const std::string name(topic.name);
  const std::string type_name(topic.type_name);
  if (type.get_type_name() != type_name) {
    throw std::invalid_argument("topic '" + name + "' carries " + type_name + ", not " +
                                type.get_type_name());
  }
  if (participant_->find_type(type_name).empty()) {
    ThrowIfFailed(type.register_type(participant_), "register_type(" + type_name + ")");
  }
  if (auto* existing = participant_->lookup_topicdescription(name); existing != nullptr) {
    if (auto* as_topic = dynamic_cast<fdds::Topic*>(existing)) return as_topic;
    throw DdsError("'" + name + "' names a topic description that is not a Topic");
  }
  auto* created = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) throw DdsError("create_topic(" + name + ") failed");
  return created;
}

fdds::DataWriter* Participant::CreateWriter(const TopicInfo& topic, fdds::TypeSupport type) {
  auto* dds_topic = FindOrCreateTopic(topic, type);
  const std::string profile(topic.writer_profile);
  auto* writer = publisher_->create_datawriter_with_profile(dds_topic, profile);
  if (writer == nullptr) {
    throw DdsError("create_datawriter_with_profile(" + std::string(topic.name) + ", '" + profile +
                   "') failed: profile not loaded or QoS inconsistent");
  }
  return writer;
}

fdds::DataReader* Participant::CreateReader(const TopicInfo& topic, fdds::TypeSupport type) {
  auto* dds_topic = FindOrCreateTopic(topic, type);
  const std::string profile(topic.reader_profile);
  auto* reader = subscriber_->create_datareader_with_profile(dds_topic, profile);
  if (reader == nullptr) {
    throw DdsError("create_datareader_with_profile(" + std::string(topic.name) + ", '" + profile +
                   "') failed: profile not loaded or QoS inconsistent");
  }
  return reader;
}

void Participant::DeleteWriter(fdds::DataWriter* writer) noexcept {
  if (writer != nullptr) (void)publisher_->delete_datawriter(writer);
}

void Participant::DeleteReader(fdds::DataReader* reader) noexcept {
  if (reader != nullptr) (void)subscriber_->delete_datareader(reader);
}

}  // namespace fleetmap::dds
