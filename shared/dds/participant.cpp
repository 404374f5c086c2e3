#include "shared/dds/participant.hpp"

#include <spdlog/spdlog.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/qos/TopicQos.hpp>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "shared/common/errors.hpp"
#include "shared/dds/domain_ports.hpp"
#include "shared/dds/return_code.hpp"

namespace fleetmap::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

fdds::DomainParticipantFactory& Factory() {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory == nullptr) throw DdsError("DomainParticipantFactory::get_instance returned null");
  return *factory;
}

std::string GuidText(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream text;
  text << guid;
  return text.str();
}

// The QoS the participant will be created with (its profile's, else the factory default).
fdds::DomainParticipantQos QosToCreate(const ParticipantOptions& options) {
  auto& factory = Factory();
  fdds::DomainParticipantQos qos = factory.get_default_participant_qos();
  if (!options.profile_name.empty() &&
      factory.get_participant_qos_from_profile(options.profile_name, qos) !=
          ReturnCode::RETCODE_OK) {
    throw DdsError("participant profile '" + options.profile_name + "' not loaded");
  }
  return qos;
}

// Throws DdsError when a participant with multicast discovery on the default locators could not
// open its discovery receiver (domain_ports.hpp): Fast DDS would create it deaf without a word.
// Discovery Server clients (the profile's, or ROS_DISCOVERY_SERVER's) and explicit multicast
// locators are left to Fast DDS.
void ThrowIfDiscoveryPortHeld(const fdds::DomainParticipantQos& qos, std::uint32_t domain) {
  const auto& builtin = qos.wire_protocol().builtin;
  if (builtin.discovery_config.discoveryProtocol !=
          eprosima::fastrtps::rtps::DiscoveryProtocol_t::SIMPLE ||
      !builtin.metatrafficMulticastLocatorList.empty() || std::getenv("ROS_DISCOVERY_SERVER")) {
    return;
  }
  const auto& port = qos.wire_protocol().port;
  DomainPortMapping mapping;
  mapping.port_base = port.portBase;
  mapping.domain_gain = port.domainIDGain;
  mapping.participant_gain = port.participantIDGain;
  mapping.offset_multicast_discovery = port.offsetd0;
  mapping.offset_unicast_user = port.offsetd3;
  if (auto problem = DiscoveryPortProblem(domain, mapping, 1000)) throw DdsError(*problem);
}

fdds::DomainParticipant* CreateRawParticipant(const ParticipantOptions& options,
                                              fdds::DomainParticipantListener* listener) {
  auto& factory = Factory();
  const auto domain = static_cast<fdds::DomainId_t>(options.domain_id);
  fdds::DomainParticipantQos qos = QosToCreate(options);
  ThrowIfDiscoveryPortHeld(qos, options.domain_id);
  if (options.security.Enabled()) {
    // The profile's QoS plus the security properties (file:// URIs, security.hpp).
    for (const auto& [name, value] : SecurityProperties(options.security)) {
      qos.properties().properties().emplace_back(name, value);
    }
    // Discovery callbacks only (they are not masked); data stays with the readers' conditions.
    auto* participant = factory.create_participant(domain, qos, listener, fdds::StatusMask::none());
    if (participant == nullptr) {
      fdds::Log::Flush();
      throw DdsError("create_participant(domain " + std::to_string(domain) + ") with DDS-Security (" +
                     options.security.keystore + ", identity " + options.security.identity +
                     ") failed: the Fast DDS log above names the rejected certificate, key, "
                     "governance or permissions");
    }
    return participant;
  }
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
  // Fast DDS logs an error for every profile of a file loaded a second time (`fleetmap bench
  // --robots` starts one progress monitor per run), so each file is loaded once per process.
  static std::mutex mutex;
  static std::set<std::string> loaded;
  const std::lock_guard<std::mutex> lock(mutex);
  const std::string key = std::filesystem::weakly_canonical(file).string();
  if (loaded.contains(key)) return;
  if (factory.load_XML_profiles_file(file) != ReturnCode::RETCODE_OK) {
    throw InputError(file, "Fast DDS rejected the XML profiles (its log names the element)");
  }
  loaded.insert(key);
}

// Secure mode: records every remote writer's partitions as discovery announces them (access
// control has checked them against the writer's signed permissions before matching), and logs
// participants that fail authentication.
class Participant::DiscoveryListener : public fdds::DomainParticipantListener {
 public:
  void on_publisher_discovery(fdds::DomainParticipant* /*participant*/,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
    const fdds::InstanceHandle_t handle(info.info.guid());
    std::lock_guard<std::mutex> lock(mutex_);
    switch (info.status) {
      case Status::DISCOVERED_WRITER: {
        RemoteWriterPartitions& entry = writers_[WriterKeyOf(handle)];
        entry.partitions = info.info.m_qos.m_partition.names();
        entry.changed = false;
        break;
      }
      case Status::CHANGED_QOS_WRITER: {
        auto it = writers_.find(WriterKeyOf(handle));
        if (it == writers_.end()) break;
        if (it->second.partitions != info.info.m_qos.m_partition.names()) {
          it->second.changed = true;
          spdlog::warn("dds: remote writer {} on {} changed its partitions after discovery; its "
                       "samples are refused",
                       GuidText(info.info.guid()), info.info.topicName().to_string());
        }
        break;
      }
      case Status::REMOVED_WRITER:
        writers_.erase(WriterKeyOf(handle));
        break;
    }
  }

#if HAVE_SECURITY
  void onParticipantAuthentication(
      fdds::DomainParticipant* /*participant*/,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHENTICATION_STATUS;
    if (info.status == Status::UNAUTHORIZED_PARTICIPANT) {
      spdlog::warn("dds: participant {} failed DDS-Security authentication: ignored",
                   GuidText(info.guid));
    } else {
      spdlog::debug("dds: participant {} authenticated", GuidText(info.guid));
    }
  }
#endif

  std::optional<RemoteWriterPartitions> Find(const fdds::InstanceHandle_t& handle) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = writers_.find(WriterKeyOf(handle));
    if (it == writers_.end()) return std::nullopt;
    return it->second;
  }

 private:
  static std::string WriterKeyOf(const fdds::InstanceHandle_t& handle) {
    std::string key(16, '\0');
    for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<char>(handle.value[i]);
    return key;
  }
  mutable std::mutex mutex_;
  std::unordered_map<std::string, RemoteWriterPartitions> writers_;
};

Participant::Participant(const ParticipantOptions& options)
    : domain_id_(options.domain_id), secure_(options.security.Enabled()) {
  LoadProfiles(options.profiles_file);
  if (secure_) listener_ = std::make_unique<DiscoveryListener>();
  participant_ = CreateRawParticipant(options, listener_.get());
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
  // Fast DDS logs from a thread of its own; what is queued (security set-up errors among it)
  // is written before the process goes on to exit.
  fdds::Log::Flush();
}

std::optional<RemoteWriterPartitions> Participant::WriterPartitions(
    const fdds::InstanceHandle_t& publication_handle) const {
  if (listener_ == nullptr) return std::nullopt;
  return listener_->Find(publication_handle);
}

fdds::Publisher* Participant::PublisherFor(const std::string& partition) {
  if (partition.empty()) return publisher_;
  if (auto it = partition_publishers_.find(partition); it != partition_publishers_.end()) {
    return it->second;
  }
  fdds::PublisherQos qos = participant_->get_default_publisher_qos();
  qos.partition().push_back(partition.c_str());
  auto* created = participant_->create_publisher(qos);
  if (created == nullptr) throw DdsError("create_publisher(partition " + partition + ") failed");
  partition_publishers_.emplace(partition, created);
  return created;
}

fdds::Subscriber* Participant::SubscriberFor(const std::string& partition) {
  if (partition.empty()) return subscriber_;
  if (auto it = partition_subscribers_.find(partition); it != partition_subscribers_.end()) {
    return it->second;
  }
  fdds::SubscriberQos qos = participant_->get_default_subscriber_qos();
  qos.partition().push_back(partition.c_str());
  auto* created = participant_->create_subscriber(qos);
  if (created == nullptr) throw DdsError("create_subscriber(partition " + partition + ") failed");
  partition_subscribers_.emplace(partition, created);
  return created;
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

namespace {

std::string Refusal(const std::string& partition, bool secure) {
  std::string why = "profile not loaded or QoS inconsistent";
  if (secure) {
    why += ", or access control denied it" +
           (partition.empty() ? std::string() : " in partition '" + partition + "'") +
           " (the security log says which)";
  }
  return why;
}

}  // namespace

fdds::DataWriter* Participant::CreateWriter(const TopicInfo& topic, fdds::TypeSupport type,
                                            const std::string& partition) {
  auto* dds_topic = FindOrCreateTopic(topic, type);
  const std::string profile(topic.writer_profile);
  auto* writer = PublisherFor(partition)->create_datawriter_with_profile(dds_topic, profile);
  if (writer == nullptr) {
    fdds::Log::Flush();
    throw DdsError("create_datawriter_with_profile(" + std::string(topic.name) + ", '" + profile +
                   "') failed: " + Refusal(partition, secure_));
  }
  return writer;
}

fdds::DataReader* Participant::CreateReader(const TopicInfo& topic, fdds::TypeSupport type,
                                            const std::string& partition) {
  auto* dds_topic = FindOrCreateTopic(topic, type);
  const std::string profile(topic.reader_profile);
  auto* reader = SubscriberFor(partition)->create_datareader_with_profile(dds_topic, profile);
  if (reader == nullptr) {
    fdds::Log::Flush();
    throw DdsError("create_datareader_with_profile(" + std::string(topic.name) + ", '" + profile +
                   "') failed: " + Refusal(partition, secure_));
  }
  return reader;
}

void Participant::DeleteWriter(fdds::DataWriter* writer) noexcept {
  if (writer == nullptr) return;
  auto* publisher = const_cast<fdds::Publisher*>(writer->get_publisher());
  (void)publisher->delete_datawriter(writer);
}

void Participant::DeleteReader(fdds::DataReader* reader) noexcept {
  if (reader == nullptr) return;
  auto* subscriber = const_cast<fdds::Subscriber*>(reader->get_subscriber());
  (void)subscriber->delete_datareader(reader);
}

}  // namespace fleetmap::dds
