// Participant and ParticipantFactory: an RAII DomainParticipant created from the asymov XML profiles in
// deploy/profiles (loaded explicitly; a DEFAULT_FASTRTPS_PROFILES.xml in the working directory is never
// picked up, FASTRTPS_DEFAULT_PROFILES_FILE and ROS_DISCOVERY_SERVER are still honoured).
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/transport/guarded_type.h"
#include "asymov/transport/shm_participant_id.h"
#include "asymov/transport/transport_options.h"

namespace asymov::transport {

namespace fdds = eprosima::fastdds::dds;  // not `dds`: the Fast DDS headers declare a global ::dds

// Endpoint QoS profile names defined in deploy/profiles/endpoints.xml.
inline constexpr const char* kRpcWriterProfile = "asymov_rpc_writer";
inline constexpr const char* kRpcReaderProfile = "asymov_rpc_reader";
inline constexpr const char* kPresenceWriterProfile = "asymov_presence_writer";
inline constexpr const char* kPresenceReaderProfile = "asymov_presence_reader";

// One DDS participant with one publisher and one subscriber; owns the topics created through it.
// Thread safe. Keep it alive (shared_ptr) as long as any endpoint created on it.
class Participant {
 public:
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  fdds::DomainParticipant* get() const { return participant_; }
  fdds::Publisher* publisher() const { return publisher_; }
  fdds::Subscriber* subscriber() const { return subscriber_; }
  const TransportOptions& options() const { return options_; }
  const std::string& name() const { return name_; }
  // Other participants discovered so far (in discovery-client mode the server is the first one).
  std::size_t discoveredParticipants() const;
  // Waits until at least one other participant is discovered, or the deadline.
  bool waitForDiscovery(const Deadline& deadline) const;

  // The topic `name` of type PubSubT (registering the type if needed); created once, reused after.
  // Received samples that do not decode are refused, never thrown (guarded_type.h).
  template <typename PubSubT>
  StatusOr<fdds::Topic*> topic(const std::string& name) {
    return topicFor(name, fdds::TypeSupport(new GuardedType<PubSubT>()));
  }
  StatusOr<fdds::Topic*> topicFor(const std::string& name, fdds::TypeSupport type);
  // Why a writer (`writer` true) or reader on `topic_name` could not be created: under DDS Security
  // PERMISSION_DENIED naming the enclave and what Fast DDS said, otherwise INTERNAL. `what` prefixes
  // the message (e.g. "ros2: ").
  Status endpointRefused(bool writer, const std::string& topic_name, const std::string& what = {}) const;
  // A content-filtered view of `topic` (DDS-SQL, e.g. "client_id = %0"); created once per name.
  StatusOr<fdds::ContentFilteredTopic*> filteredTopic(const std::string& name, fdds::Topic* topic,
                                                      const std::string& expression,
                                                      const std::vector<std::string>& parameters);

 private:
  friend class ParticipantFactory;
  struct DiscoveryListener;
  Participant(fdds::DomainParticipant* participant, TransportOptions options, std::string name);

  std::unique_ptr<DiscoveryListener> listener_;  // outlives participant_ (deleted in the destructor)
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  TransportOptions options_;
  std::string name_;
  std::mutex mutex_;
  std::map<std::string, fdds::Topic*> topics_;
  std::map<std::string, fdds::ContentFilteredTopic*> filtered_topics_;
  std::optional<ShmParticipantId> shm_id_;  // released after participant_ is deleted
};

class ParticipantFactory {
 public:
  // Loads the profiles for options.mode (endpoints.xml + the mode's participant file) and creates a
  // participant named `name` on options.domain_id.
  static StatusOr<std::shared_ptr<Participant>> create(const TransportOptions& options,
                                                       const std::string& name);
  // Loads endpoints.xml and the participant file of `mode` from `profiles_dir` (idempotent).
  static Status loadProfiles(const std::string& profiles_dir, TransportMode mode);
  // Participant profile name and file for a mode ("asymov_participant_default", "default.xml").
  static std::string participantProfileName(TransportMode mode);
  static std::string participantProfileFile(TransportMode mode);
};

}  // namespace asymov::transport
