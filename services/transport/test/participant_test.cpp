// In-process tests of ParticipantFactory (profile loading rules) and the typed Publisher/Subscriber.
// Profile loading is once per process, so the cases that depend on it run in death-test children.
#include "asymov/transport/participant.h"

#include <asymov/idl/presencePubSubTypes.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "asymov/transport/publisher.h"
#include "asymov/transport/subscriber.h"

namespace asymov::transport {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

TransportOptions testOptions() {
  TransportOptions options;
  options.domain_id = 1 + static_cast<std::uint32_t>(::getpid() % 90);
  options.mode = TransportMode::kShmOnly;
  return options;
}

// A profiles file redefining our default participant profile with a 77 s lease.
fs::path writeOverride(const fs::path& dir) {
  fs::create_directories(dir);
  fs::path file = dir / "DEFAULT_FASTRTPS_PROFILES.xml";
  std::ofstream(file) << R"(<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <participant profile_name="asymov_participant_shm_only"><rtps><builtin><discovery_config>
    <leaseDuration><sec>77</sec></leaseDuration></discovery_config></builtin></rtps></participant>
</profiles></dds>)";
  return file;
}

int leaseSeconds(const Participant& p) {
  return p.get()->get_qos().wire_protocol().builtin.discovery_config.leaseDuration.seconds;
}

TEST(ParticipantDeathTest, WorkingDirectoryProfilesAreNotPickedUp) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  fs::path dir = fs::temp_directory_path() / ("asymov_cwd_" + std::to_string(::getpid()));
  writeOverride(dir);
  EXPECT_EXIT(
      {
        unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
        fs::current_path(dir);
        auto p = ParticipantFactory::create(testOptions(), "cwd-test");
        std::_Exit(p.isOk() && leaseSeconds(**p) == 2 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
  fs::remove_all(dir);
}

TEST(ParticipantDeathTest, FastrtpsDefaultProfilesFileIsHonoured) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  fs::path dir = fs::temp_directory_path() / ("asymov_env_" + std::to_string(::getpid()));
  fs::path file = writeOverride(dir);
  EXPECT_EXIT(
      {
        setenv("FASTRTPS_DEFAULT_PROFILES_FILE", file.c_str(), 1);
        auto p = ParticipantFactory::create(testOptions(), "env-test");
        std::_Exit(p.isOk() && leaseSeconds(**p) == 77 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
  fs::remove_all(dir);
}

TEST(Participant, ProfilesGiveTheShortParticipantLease) {
  auto p = ParticipantFactory::create(testOptions(), "lease-test");
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  EXPECT_EQ(leaseSeconds(**p), 2);
}

TEST(Participant, UnknownEndpointProfileIsAClearError) {
  auto p = ParticipantFactory::create(testOptions(), "profile-test");
  ASSERT_TRUE(p.isOk());
  auto writer = Publisher<presence::WorkerAnnouncementPubSubType>::create(*p, "t", "no_such_profile");
  ASSERT_FALSE(writer.isOk());
  EXPECT_NE(writer.status().message().find("no_such_profile"), std::string::npos);
}

TEST(PublisherSubscriber, DeliversTypedSamplesAndSurvivesThrowingCallbacks) {
  auto p = ParticipantFactory::create(testOptions(), "pubsub-test");
  ASSERT_TRUE(p.isOk()) << p.status().toString();
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::string> received;
  Subscriber<presence::WorkerAnnouncementPubSubType>::Callbacks callbacks;
  callbacks.on_sample = [&](presence::WorkerAnnouncement&& a, const fdds::SampleInfo&) {
    {
      std::lock_guard lock(mutex);
      received.push_back(a.worker_id());
    }
    changed.notify_all();
    if (a.worker_id() == "w1") throw std::runtime_error("callback failure must not escape");
  };
  const std::string topic = "asymov/test/pubsub/" + std::to_string(::getpid());
  auto reader =
      Subscriber<presence::WorkerAnnouncementPubSubType>::create(*p, topic, kRpcReaderProfile, callbacks);
  ASSERT_TRUE(reader.isOk()) << reader.status().toString();
  auto writer = Publisher<presence::WorkerAnnouncementPubSubType>::create(*p, topic, kRpcWriterProfile);
  ASSERT_TRUE(writer.isOk()) << writer.status().toString();
  ASSERT_TRUE((*writer)->waitForMatch(1, Deadline::in(20s)));
  ASSERT_TRUE((*reader)->waitForMatch(1, Deadline::in(20s)));
  for (const char* id : {"w1", "w2", "w3"}) {
    presence::WorkerAnnouncement a;
    a.worker_id(id);
    ASSERT_TRUE((*writer)->write(a).isOk());
  }
  std::unique_lock lock(mutex);
  ASSERT_TRUE(changed.wait_for(lock, 20s, [&] { return received.size() == 3; }));
  EXPECT_EQ(received, (std::vector<std::string>{"w1", "w2", "w3"}));
}

}  // namespace
}  // namespace asymov::transport
