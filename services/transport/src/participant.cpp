// ParticipantFactory: explicit XML profile loading and RAII DomainParticipant creation.
#include "asymov/transport/participant.h"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/utils/IPLocator.h>
#include <spdlog/spdlog.h>

#include <condition_variable>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <filesystem>
#include <set>

#include "asymov/transport/security.h"

namespace asymov::transport {
namespace {

using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

std::mutex& factoryMutex() {
  static std::mutex mutex;
  return mutex;
}

// Fast DDS loads FASTRTPS_DEFAULT_PROFILES_FILE and then ./DEFAULT_FASTRTPS_PROFILES.xml lazily on
// first use. Skip the working-directory file (never wanted by accident) unless the user asked for
// it through SKIP_DEFAULT_XML_FILE; the environment-variable file is still honoured.
void loadDefaultProfilesOnce() {
  static bool done = false;
  if (done) return;
  done = true;
  setenv("SKIP_DEFAULT_XML_FILE", "1", /*overwrite=*/0);
  fdds::DomainParticipantFactory::get_instance()->load_profiles();
}

Status loadFile(const std::filesystem::path& file) {
  static std::set<std::string> loaded;
  std::string name = file.string();
  if (loaded.count(name) != 0) return Status::ok();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    return notFound(name +
                    ":1:1: QoS profile file not found (set --profiles or ASYMOV_PROFILES to the "
                    "deploy/profiles directory)");
  }
  auto rc = fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(name);
  if (rc != ReturnCode::RETCODE_OK) {
    // A profile redefined by FASTRTPS_DEFAULT_PROFILES_FILE makes the load report an error although the
    // rest loaded; whether what we need exists is checked when it is used.
    spdlog::warn("transport: Fast DDS reported errors loading {} (see its log above)", name);
  }
  loaded.insert(name);
  return Status::ok();
}

}  // namespace

Participant::Participant(fdds::DomainParticipant* participant, TransportOptions options, std::string name)
    : participant_(participant), options_(std::move(options)), name_(std::move(name)) {}

// Counts the participants discovered (and not yet removed) by this one.
struct Participant::DiscoveryListener : fdds::DomainParticipantListener {
  void on_participant_discovery(fdds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
    {
      std::lock_guard lock(mutex);
      if (info.status == Status::DISCOVERED_PARTICIPANT) ++count;
      if ((info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT) &&
          count > 0)
        --count;
    }
    changed.notify_all();
  }
  mutable std::mutex mutex;
  mutable std::condition_variable changed;
  std::size_t count = 0;
};

std::size_t Participant::discoveredParticipants() const {
  std::lock_guard lock(listener_->mutex);
  return listener_->count;
}

bool Participant::waitForDiscovery(const Deadline& deadline) const {
  std::unique_lock lock(listener_->mutex);
  while (listener_->count == 0) {
    if (deadline.expired()) return false;
    listener_->changed.wait_for(lock, std::chrono::milliseconds(20));
  }
  return true;
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

StatusOr<fdds::Topic*> Participant::topicFor(const std::string& name, fdds::TypeSupport type) {
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty()) {
    if (participant_->register_type(type) != ReturnCode::RETCODE_OK) {
      return internalError("cannot register DDS type '" + type_name + "'");
    }
  }
  fdds::Topic* topic = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr)
    return internalError("cannot create DDS topic '" + name + "' of type '" + type_name + "'");
  topics_[name] = topic;
  return topic;
}

Status Participant::endpointRefused(bool writer, const std::string& topic_name,
                                    const std::string& what) const {
  const std::string kind = writer ? "writer" : "reader";
  if (!options_.security_enclave.empty()) {
    return permissionDenied(what + "cannot create a " + kind + " on topic '" + topic_name +
                            "': the permissions of enclave " + options_.security_enclave + " do not grant " +
                            (writer ? "publishing" : "subscribing to") + " it" + securityLogSuffix());
  }
  return internalError(what + "cannot create a " + kind + " on topic '" + topic_name + "'");
}

StatusOr<fdds::ContentFilteredTopic*> Participant::filteredTopic(const std::string& name, fdds::Topic* topic,
                                                                 const std::string& expression,
                                                                 const std::vector<std::string>& parameters) {
  std::lock_guard lock(mutex_);
  if (auto it = filtered_topics_.find(name); it != filtered_topics_.end()) return it->second;
  auto* filtered = participant_->create_contentfilteredtopic(name, topic, expression, parameters);
  if (filtered == nullptr) {
    return invalidArgument("cannot create content filter '" + expression + "' on topic '" +
                           topic->get_name() + "'");
  }
  filtered_topics_[name] = filtered;
  return filtered;
}

std::string ParticipantFactory::participantProfileName(TransportMode mode) {
  switch (mode) {
    case TransportMode::kShmUdp:
      return "asymov_participant_default";
    case TransportMode::kUdpOnly:
      return "asymov_participant_udp_only";
    case TransportMode::kShmOnly:
      return "asymov_participant_shm_only";
    case TransportMode::kDiscoveryClient:
      return "asymov_participant_discovery_client";
    case TransportMode::kDiscoveryClientUdp:
      return "asymov_participant_discovery_client_udp";
    case TransportMode::kStaticPeers:
      return "asymov_participant_static_peers";
  }
  return {};
}

std::string ParticipantFactory::participantProfileFile(TransportMode mode) {
  switch (mode) {
    case TransportMode::kShmUdp:
      return "default.xml";
    case TransportMode::kUdpOnly:
      return "udp_only.xml";
    case TransportMode::kShmOnly:
      return "shm_only.xml";
    case TransportMode::kDiscoveryClient:
    case TransportMode::kDiscoveryClientUdp:
      return "discovery_client.xml";
    case TransportMode::kStaticPeers:
      return "static_peers.xml";
  }
  return {};
}

Status ParticipantFactory::loadProfiles(const std::string& profiles_dir, TransportMode mode) {
  std::lock_guard lock(factoryMutex());
  loadDefaultProfilesOnce();
  std::filesystem::path dir(profiles_dir);
  if (Status s = loadFile(dir / "endpoints.xml"); !s.isOk()) return s;
  return loadFile(dir / participantProfileFile(mode));
}

StatusOr<std::shared_ptr<Participant>> ParticipantFactory::create(const TransportOptions& options,
                                                                  const std::string& name) {
  if (options.domain_id > kMaxDomainId) {
    return invalidArgument("domain id " + std::to_string(options.domain_id) + " is out of range [0, " +
                           std::to_string(kMaxDomainId) + "]");
  }
  std::string dir = profilesDirectory(options);
  if (Status s = loadProfiles(dir, options.mode); !s.isOk()) return s;

  auto* factory = fdds::DomainParticipantFactory::get_instance();
  std::string profile = participantProfileName(options.mode);
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode::RETCODE_OK) {
    return failedPrecondition(dir + "/" + participantProfileFile(options.mode) +
                              ":1:1: participant profile '" + profile + "' not found (malformed XML?)");
  }
  qos.name(name);
  const bool client =
      options.mode == TransportMode::kDiscoveryClient || options.mode == TransportMode::kDiscoveryClientUdp;
  if (client && !options.discovery_server.empty()) {
    auto address = parseServerAddress(options.discovery_server);
    if (!address.isOk()) return address.status();
    eprosima::fastrtps::rtps::RemoteServerAttributes server;
    eprosima::fastrtps::rtps::get_server_client_default_guidPrefix(0, server.guidPrefix);
    eprosima::fastrtps::rtps::Locator_t locator;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, address->ip);
    locator.port = address->port;
    server.metatrafficUnicastLocatorList.push_back(locator);
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
    discovery.m_DiscoveryServers.clear();
    discovery.m_DiscoveryServers.push_back(server);
  }
  if (options.mode == TransportMode::kStaticPeers) {
    // Port 0: the UDP transport expands each address to the metatraffic unicast ports of the first
    // participant ids (maxInitialPeersRange in static_peers.xml).
    auto& peers = qos.wire_protocol().builtin.initialPeersList;
    peers.clear();
    for (const auto& ip : options.peers) {
      eprosima::fastrtps::rtps::Locator_t locator;
      eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, ip);
      locator.port = 0;
      peers.push_back(locator);
    }
  }
  const bool secure = !options.security_enclave.empty();
  if (secure) {
    if (Status s = checkEnclave(options.security_enclave); !s.isOk()) return s;
    captureSecurityLog();
    takeSecurityLog();  // what an earlier participant's plugins said is not about this one
    applySecurity(options.security_enclave, qos);
    // Participant announcements (SPDP) stay in the clear under DDS Security: do not name the process
    // in them (its id is in the encrypted presence topic for those allowed to read it).
    qos.name("asymov");
  }
  // Over shared memory, an id that no killed process left its ports under (shm_participant_id.h).
  std::optional<ShmParticipantId> shm_id;
  if (options.mode == TransportMode::kShmUdp || options.mode == TransportMode::kShmOnly ||
      options.mode == TransportMode::kDiscoveryClient) {
    shm_id = ShmParticipantId::reserve(static_cast<int>(options.domain_id));
    if (shm_id) qos.wire_protocol().participant_id = shm_id->id();
  }
  auto listener = std::make_unique<Participant::DiscoveryListener>();
  fdds::DomainParticipant* raw =
      factory->create_participant(options.domain_id, qos, listener.get(), fdds::StatusMask::none());
  if (raw == nullptr && shm_id) {  // the id refused (a port taken meanwhile): let Fast DDS choose
    shm_id.reset();
    qos.wire_protocol().participant_id = -1;
    raw = factory->create_participant(options.domain_id, qos, listener.get(), fdds::StatusMask::none());
  }
  if (raw == nullptr) {
    if (secure) {
      // The plugins refused the enclave (a bad signature, an expired certificate, a key that is not
      // the certificate's, a grant for another subject...): an input error, said as Fast DDS said it.
      const std::string why = explainEnclaveRefusal(options.security_enclave);
      return failedPrecondition("--security " + options.security_enclave +
                                ": DDS Security refused this enclave" + (why.empty() ? "" : ": " + why) +
                                securityLogSuffix());
    }
    return unavailable("cannot create a DDS participant on domain " + std::to_string(options.domain_id) +
                       " with transport " + std::string(transportModeName(options.mode)));
  }
  std::shared_ptr<Participant> participant(new Participant(raw, options, name));
  participant->listener_ = std::move(listener);
  participant->shm_id_ = std::move(shm_id);
  participant->publisher_ = raw->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  participant->subscriber_ = raw->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (participant->publisher_ == nullptr || participant->subscriber_ == nullptr) {
    return internalError("cannot create the DDS publisher/subscriber of participant '" + name + "'");
  }
  spdlog::debug("transport: participant '{}' on domain {} ({})", name, options.domain_id,
                transportModeName(options.mode));
  return participant;
}

}  // namespace asymov::transport

#if defined(__SANITIZE_ADDRESS__)
// Debian's libfastrtps 2.9 deletes its StatisticsReaderImpl through a base pointer of another size
// (a bug inside the library, reported by ASan as new-delete-type-mismatch on every DataReader
// deletion). Silence that one check for every process that links asymov::transport; ASAN_OPTIONS
// set in the environment still takes precedence.
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
#endif
