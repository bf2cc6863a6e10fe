// Samples that do not decode (a peer's bug, a version of the types that disagrees, an attacker on the
// network) never stop a process: a raw writer puts bytes on a topic under the type name of a real
// reader, and the reader refuses them, counts them and goes on with the next valid sample. Without the
// guard, a visualization_msgs/Marker whose `frame_locked` byte is 2 made fastcdr throw
// BadParamException out of the generated deserialize, in Fast DDS's receive thread: std::terminate.
#include <gtest/gtest.h>
#include <unistd.h>
#include <visualization_msgs/msg/MarkerPubSubTypes.h>

#include <condition_variable>
#include <cstring>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <mutex>
#include <thread>
#include <vector>

#include "asymov/transport/guarded_type.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/rpc_types.h"
#include "asymov/transport/subscriber.h"

namespace asymov::transport {
namespace {

using namespace std::chrono_literals;
namespace rtps = eprosima::fastrtps::rtps;

// A type that writes whatever bytes it is given, under another type's name.
class RawBytesType : public fdds::TopicDataType {
 public:
  explicit RawBytesType(const std::string& name) {
    setName(name.c_str());
    m_typeSize = 4096;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto* bytes = static_cast<const std::vector<std::uint8_t>*>(data);
    if (bytes->size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes->data(), bytes->size());
    payload->length = static_cast<std::uint32_t>(bytes->size());
    return true;
  }
  bool deserialize(rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto n = static_cast<std::uint32_t>(static_cast<const std::vector<std::uint8_t>*>(data)->size());
    return [n] { return n; };
  }
  void* createData() override { return new std::vector<std::uint8_t>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<std::uint8_t>*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

TransportOptions testOptions() {
  TransportOptions options;
  options.domain_id = 1 + static_cast<std::uint32_t>(::getpid() % 90);
  options.mode = TransportMode::kShmOnly;
  return options;
}

// A Marker in the CDR the generated types write (with the encapsulation header).
Bytes markerBytes(const visualization_msgs::msg::Marker& marker) {
  visualization_msgs::msg::MarkerPubSubType type;
  auto copy = marker;
  rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&copy)());
  EXPECT_TRUE(type.serialize(&copy, &payload));
  return Bytes(payload.data, payload.data + payload.length);
}

TEST(MalformedSamples, AreRefusedAndTheReaderGoesOn) {
  auto receiving = ParticipantFactory::create(testOptions(), "malformed-reader");
  ASSERT_TRUE(receiving.isOk()) << receiving.status().toString();
  auto sending = ParticipantFactory::create(testOptions(), "malformed-writer");
  ASSERT_TRUE(sending.isOk()) << sending.status().toString();
  const std::string topic_name = "rt/asymov_test/malformed_" + std::to_string(::getpid());
  using MarkerType = visualization_msgs::msg::MarkerPubSubType;

  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::string> received;
  Subscriber<MarkerType>::Callbacks callbacks;
  callbacks.on_sample = [&](visualization_msgs::msg::Marker&& marker, const fdds::SampleInfo&) {
    {
      std::lock_guard lock(mutex);
      received.push_back(marker.ns());
    }
    changed.notify_all();
  };
  auto reader = Subscriber<MarkerType>::create(*receiving, topic_name, kRpcReaderProfile, callbacks);
  ASSERT_TRUE(reader.isOk()) << reader.status().toString();

  // The raw writer, under the reader's type name.
  fdds::TypeSupport raw(new RawBytesType(MarkerType().getName()));
  auto raw_topic = (*sending)->topicFor(topic_name, raw);
  ASSERT_TRUE(raw_topic.isOk()) << raw_topic.status().toString();
  fdds::DataWriter* raw_writer =
      (*sending)->publisher()->create_datawriter_with_profile(*raw_topic, kRpcWriterProfile);
  ASSERT_NE(raw_writer, nullptr);
  ASSERT_TRUE((*reader)->waitForMatch(1, Deadline::in(20s)));
  // And the writer the reader (discovery is not symmetric: a sample written before is lost).
  const auto give_up = std::chrono::steady_clock::now() + 20s;
  fdds::PublicationMatchedStatus matched;
  while (raw_writer->get_publication_matched_status(matched) ==
             eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK &&
         matched.current_count < 1 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(10ms);
  ASSERT_GE(matched.current_count, 1);

  const std::uint64_t before = malformedSamples();
  visualization_msgs::msg::Marker marker;
  marker.ns("bad");
  const Bytes unlocked = markerBytes(marker);
  marker.frame_locked(true);
  Bytes bad_bool = markerBytes(marker);
  ASSERT_EQ(bad_bool.size(), unlocked.size());
  std::size_t at = 0;
  while (at < bad_bool.size() && bad_bool[at] == unlocked[at]) ++at;
  ASSERT_LT(at, bad_bool.size());
  bad_bool[at] = 2;  // a boolean is 0 or 1
  Bytes truncated(unlocked.begin(), unlocked.begin() + 40);
  ASSERT_TRUE(raw_writer->write(&bad_bool));
  ASSERT_TRUE(raw_writer->write(&truncated));
  marker.ns("valid");
  auto valid = markerBytes(marker);
  ASSERT_TRUE(raw_writer->write(&valid));

  std::unique_lock lock(mutex);
  ASSERT_TRUE(changed.wait_for(lock, 20s, [&] { return !received.empty(); }));
  EXPECT_EQ(received, (std::vector<std::string>{"valid"}));
  EXPECT_GE(malformedSamples() - before, 2u);
  lock.unlock();
  (*sending)->publisher()->delete_datawriter(raw_writer);
}

}  // namespace
}  // namespace asymov::transport
