// sd_notify datagrams and the DDS-fed watchdog (see systemd_notify.h).
#include "systemd_notify.h"

#include <asymov/idl/presencePubSubTypes.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

#include "asymov/transport/publisher.h"
#include "asymov/transport/subscriber.h"
#include "asymov/transport/transport_options.h"

namespace asymov::transport {

bool sdNotify(std::string_view state) {
  const char* path = std::getenv("NOTIFY_SOCKET");
  if (path == nullptr || path[0] == '\0') return false;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::size_t length = std::strlen(path);
  if (length >= sizeof(address.sun_path)) return false;
  std::memcpy(address.sun_path, path, length);
  if (path[0] == '@') address.sun_path[0] = '\0';  // abstract namespace
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  const auto size = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + length);
  const bool sent =
      ::sendto(fd, state.data(), state.size(), MSG_NOSIGNAL, reinterpret_cast<sockaddr*>(&address), size) ==
      static_cast<ssize_t>(state.size());
  ::close(fd);
  return sent;
}

struct ServiceWatchdog::Impl {
  std::chrono::microseconds period{0};
  std::unique_ptr<Publisher<presence::WorkerAnnouncementPubSubType>> writer;
  std::unique_ptr<Subscriber<presence::WorkerAnnouncementPubSubType>> reader;
  std::mutex mutex;
  std::condition_variable changed;
  std::int64_t written = 0, returned = 0;
  bool stopping = false;
  std::thread thread;

  void run() {
    std::unique_lock lock(mutex);
    bool warned = false;
    while (!stopping) {
      const bool alive = returned == written;  // the previous loopback sample came back
      if (alive) {
        lock.unlock();
        sdNotify("WATCHDOG=1");
        lock.lock();
        warned = false;
      } else if (!warned) {
        std::fprintf(stderr,
                     "watchdog: the DDS loopback sample %lld has not come back; not feeding systemd\n",
                     static_cast<long long>(written));
        warned = true;
      }
      // The next loopback sample, or the same one again (a lost sample is not a hung participant).
      presence::WorkerAnnouncement sample;
      sample.pid(alive ? ++written : written);
      lock.unlock();
      (void)writer->write(sample);
      lock.lock();
      changed.wait_for(lock, period, [&] { return stopping; });
    }
  }
};

std::unique_ptr<ServiceWatchdog> ServiceWatchdog::start(std::shared_ptr<Participant> participant,
                                                        const std::string& id) {
  const char* usec = std::getenv("WATCHDOG_USEC");
  if (usec == nullptr) return nullptr;
  if (const char* pid = std::getenv("WATCHDOG_PID"); pid != nullptr && std::atoll(pid) != ::getpid())
    return nullptr;
  const long long interval = std::atoll(usec);
  if (interval <= 0) return nullptr;
  auto impl = std::make_unique<Impl>();
  impl->period = std::chrono::microseconds(interval / 2);
  const std::string topic = "asymov/watchdog/" + id + "-" + std::to_string(::getpid());
  Impl* raw = impl.get();
  Subscriber<presence::WorkerAnnouncementPubSubType>::Callbacks callbacks;
  callbacks.on_sample = [raw](presence::WorkerAnnouncement&& sample, const fdds::SampleInfo&) {
    std::lock_guard lock(raw->mutex);
    raw->returned = std::max(raw->returned, sample.pid());
  };
  auto reader = Subscriber<presence::WorkerAnnouncementPubSubType>::create(participant, topic,
                                                                           kRpcReaderProfile, callbacks);
  auto writer =
      Publisher<presence::WorkerAnnouncementPubSubType>::create(participant, topic, kRpcWriterProfile);
  if (!reader.isOk() || !writer.isOk()) {
    std::fprintf(stderr, "watchdog: cannot create the DDS loopback topic: %s\n",
                 (!reader.isOk() ? reader.status() : writer.status()).toString().c_str());
    return nullptr;
  }
  impl->reader = std::move(*reader);
  impl->writer = std::move(*writer);
  (void)impl->writer->waitForMatch(1, Deadline::in(std::chrono::seconds(5)));
  impl->thread = std::thread([raw] { raw->run(); });
  return std::unique_ptr<ServiceWatchdog>(new ServiceWatchdog(std::move(impl)));
}

ServiceWatchdog::ServiceWatchdog(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

ServiceWatchdog::~ServiceWatchdog() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->changed.notify_all();
  impl_->thread.join();
  impl_->writer.reset();
  impl_->reader.reset();
}

}  // namespace asymov::transport
