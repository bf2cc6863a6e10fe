// PresenceAnnouncer and PresenceMonitor over the keyed "asymov/presence" topic.
#include "asymov/transport/presence.h"

#include <asymov/idl/presencePubSubTypes.h>
#include <spdlog/spdlog.h>

#include <map>

#include "asymov/transport/publisher.h"
#include "asymov/transport/rpc_types.h"
#include "asymov/transport/subscriber.h"

namespace asymov::transport {
namespace {

std::string handleKey(const eprosima::fastrtps::rtps::InstanceHandle_t& handle) {
  const eprosima::fastrtps::rtps::octet* bytes = handle.value;
  return std::string(reinterpret_cast<const char*>(bytes), 16);
}

presence::WorkerAnnouncement toWire(const WorkerInfo& info) {
  presence::WorkerAnnouncement a;
  a.protocol_version(info.protocol_version);
  a.worker_id(info.worker_id);
  a.role(info.role);
  a.capacity(info.capacity);
  a.host(info.host);
  a.pid(info.pid);
  return a;
}

WorkerInfo fromWire(const presence::WorkerAnnouncement& a) {
  return WorkerInfo{a.worker_id(), a.role(), a.capacity(), a.protocol_version(), a.host(), a.pid()};
}

}  // namespace

struct PresenceAnnouncer::Impl {
  WorkerInfo info;
  std::unique_ptr<Publisher<presence::WorkerAnnouncementPubSubType>> writer;
};

PresenceAnnouncer::PresenceAnnouncer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

StatusOr<std::unique_ptr<PresenceAnnouncer>> PresenceAnnouncer::create(
    std::shared_ptr<Participant> participant, WorkerInfo info) {
  if (info.worker_id.empty()) return invalidArgument("presence: worker id must not be empty");
  if (info.protocol_version == 0) info.protocol_version = protocolVersion();
  auto impl = std::make_unique<Impl>();
  impl->info = info;
  auto writer = Publisher<presence::WorkerAnnouncementPubSubType>::create(participant, kPresenceTopic,
                                                                          kPresenceWriterProfile);
  if (!writer.isOk()) return writer.status();
  impl->writer = std::move(*writer);
  if (Status s = impl->writer->write(toWire(info)); !s.isOk()) return s;
  return std::unique_ptr<PresenceAnnouncer>(new PresenceAnnouncer(std::move(impl)));
}

PresenceAnnouncer::~PresenceAnnouncer() { impl_->writer->dispose(toWire(impl_->info)); }

const WorkerInfo& PresenceAnnouncer::info() const { return impl_->info; }

struct PresenceMonitor::Impl {
  struct Entry {
    WorkerInfo info;
    std::string publication;  // handle key of the writer that announced it
    bool live = true;         // false while its writer's liveliness is lost
  };

  Callback on_change;
  std::unique_ptr<Subscriber<presence::WorkerAnnouncementPubSubType>> reader;
  mutable std::mutex mutex;
  mutable std::condition_variable changed;
  std::map<std::string, Entry> workers;            // by worker id
  std::map<std::string, std::string> by_instance;  // instance handle key -> worker id
  std::map<std::string, WorkerInfo> refused;

  using Events = std::vector<std::pair<PresenceEvent, WorkerInfo>>;

  void emit(const Events& events) {
    changed.notify_all();
    if (!on_change) return;
    for (const auto& [event, info] : events) on_change(event, info);
  }

  void onSample(presence::WorkerAnnouncement&& a, const fdds::SampleInfo& sample) {
    WorkerInfo info = fromWire(a);
    Events events;
    {
      std::lock_guard lock(mutex);
      if (info.protocol_version != protocolVersion()) {
        if (refused.count(info.worker_id) == 0) {
          spdlog::error(
              "presence: refusing worker '{}' (role '{}', host '{}', pid {}): protocol version {}, this "
              "process speaks {}",
              info.worker_id, info.role, info.host, info.pid, info.protocol_version, protocolVersion());
          events.emplace_back(PresenceEvent::kRefused, info);
        }
        refused[info.worker_id] = info;
        workers.erase(info.worker_id);
      } else {
        auto it = workers.find(info.worker_id);
        bool joined = it == workers.end() || !it->second.live;
        workers[info.worker_id] = Entry{info, handleKey(sample.publication_handle), true};
        by_instance[handleKey(sample.instance_handle)] = info.worker_id;
        if (joined) events.emplace_back(PresenceEvent::kJoined, info);
      }
    }
    emit(events);
  }

  void onInstanceGone(const fdds::SampleInfo& sample) {
    Events events;
    {
      std::lock_guard lock(mutex);
      auto it = by_instance.find(handleKey(sample.instance_handle));
      if (it == by_instance.end()) return;
      if (auto w = workers.find(it->second); w != workers.end()) {
        if (w->second.live) events.emplace_back(PresenceEvent::kLost, w->second.info);
        workers.erase(w);
      }
      by_instance.erase(it);
    }
    emit(events);
  }

  // Marks the workers announced by `publication` live or lost.
  void setLive(const std::string& publication, bool live, bool forget) {
    Events events;
    {
      std::lock_guard lock(mutex);
      for (auto it = workers.begin(); it != workers.end();) {
        if (it->second.publication != publication) {
          ++it;
          continue;
        }
        if (it->second.live != live) {
          events.emplace_back(live ? PresenceEvent::kJoined : PresenceEvent::kLost, it->second.info);
          it->second.live = live;
        }
        it = forget ? workers.erase(it) : std::next(it);
      }
    }
    for (const auto& [event, info] : events) {
      if (event == PresenceEvent::kLost) spdlog::warn("presence: worker '{}' lost", info.worker_id);
    }
    emit(events);
  }

  bool waitFor(const std::function<bool()>& predicate, const Deadline& deadline) const {
    std::unique_lock lock(mutex);
    while (!predicate()) {
      if (deadline.expired()) return false;
      changed.wait_for(lock, std::chrono::milliseconds(10));
    }
    return true;
  }
  bool isLiveLocked(const std::string& id) const {
    auto it = workers.find(id);
    return it != workers.end() && it->second.live;
  }
};

PresenceMonitor::PresenceMonitor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

StatusOr<std::unique_ptr<PresenceMonitor>> PresenceMonitor::create(std::shared_ptr<Participant> participant,
                                                                   Callback on_change) {
  auto impl = std::make_unique<Impl>();
  Impl* raw = impl.get();
  impl->on_change = std::move(on_change);
  Subscriber<presence::WorkerAnnouncementPubSubType>::Callbacks callbacks;
  callbacks.on_sample = [raw](presence::WorkerAnnouncement&& a, const fdds::SampleInfo& info) {
    raw->onSample(std::move(a), info);
  };
  callbacks.on_instance_gone = [raw](const fdds::SampleInfo& info) { raw->onInstanceGone(info); };
  callbacks.on_liveliness = [raw](const fdds::LivelinessChangedStatus& s) {
    if (s.not_alive_count_change > 0) raw->setLive(handleKey(s.last_publication_handle), false, false);
    if (s.alive_count_change > 0) raw->setLive(handleKey(s.last_publication_handle), true, false);
  };
  // An unmatched announcer (its participant's lease expired: dead or paused) is kept as not live, so
  // that when the same writer is matched again (the process resumed) its workers are live again:
  // the writer does not send its announcement a second time.
  callbacks.on_matched = [raw](const fdds::SubscriptionMatchedStatus& s) {
    if (s.current_count_change < 0) raw->setLive(handleKey(s.last_publication_handle), false, false);
    if (s.current_count_change > 0) raw->setLive(handleKey(s.last_publication_handle), true, false);
  };
  auto reader = Subscriber<presence::WorkerAnnouncementPubSubType>::create(
      participant, kPresenceTopic, kPresenceReaderProfile, std::move(callbacks));
  if (!reader.isOk()) return reader.status();
  impl->reader = std::move(*reader);
  return std::unique_ptr<PresenceMonitor>(new PresenceMonitor(std::move(impl)));
}

PresenceMonitor::~PresenceMonitor() { impl_->reader.reset(); }

std::vector<WorkerInfo> PresenceMonitor::liveWorkers() const {
  std::lock_guard lock(impl_->mutex);
  std::vector<WorkerInfo> out;
  for (const auto& [id, entry] : impl_->workers) {
    if (entry.live) out.push_back(entry.info);
  }
  return out;
}

std::optional<WorkerInfo> PresenceMonitor::worker(const std::string& worker_id) const {
  std::lock_guard lock(impl_->mutex);
  if (!impl_->isLiveLocked(worker_id)) return std::nullopt;
  return impl_->workers.at(worker_id).info;
}

std::vector<WorkerInfo> PresenceMonitor::refusedWorkers() const {
  std::lock_guard lock(impl_->mutex);
  std::vector<WorkerInfo> out;
  for (const auto& [id, info] : impl_->refused) out.push_back(info);
  return out;
}

bool PresenceMonitor::waitForWorker(const std::string& worker_id, const Deadline& deadline) const {
  return impl_->waitFor([&] { return impl_->isLiveLocked(worker_id); }, deadline);
}

bool PresenceMonitor::waitForLoss(const std::string& worker_id, const Deadline& deadline) const {
  return impl_->waitFor([&] { return !impl_->isLiveLocked(worker_id); }, deadline);
}

bool PresenceMonitor::waitForRefused(const std::string& worker_id, const Deadline& deadline) const {
  return impl_->waitFor([&] { return impl_->refused.count(worker_id) != 0; }, deadline);
}

}  // namespace asymov::transport
