// Publisher<PubSubT>: an RAII typed DataWriter over a fastddsgen PubSubType, with QoS from an XML
// profile, a matched-reader count, waitForMatch() and an optional match callback.
#pragma once

#include <chrono>
#include <condition_variable>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/transport/participant.h"

namespace asymov::transport {

template <typename PubSubT>
class Publisher {
 public:
  using Data = typename PubSubT::type;

  // Called on a DDS thread after the matched readers changed (keep it short; never write from it).
  using OnMatched = std::function<void(const fdds::PublicationMatchedStatus&)>;

  // Creates a writer on `topic_name` with the data_writer profile `profile`.
  static StatusOr<std::unique_ptr<Publisher>> create(std::shared_ptr<Participant> participant,
                                                     const std::string& topic_name,
                                                     const std::string& profile, OnMatched on_matched = {}) {
    auto topic = participant->topic<PubSubT>(topic_name);
    if (!topic.isOk()) return topic.status();
    fdds::DataWriterQos qos;
    if (participant->publisher()->get_datawriter_qos_from_profile(profile, qos) != ReturnCode::RETCODE_OK) {
      return failedPrecondition("data_writer profile '" + profile + "' not found in the loaded XML profiles");
    }
    std::unique_ptr<Publisher> self(new Publisher(std::move(participant)));
    self->listener_.on_matched = std::move(on_matched);
    self->writer_ = self->participant_->publisher()->create_datawriter(
        *topic, qos, &self->listener_, fdds::StatusMask::publication_matched());
    if (self->writer_ == nullptr) {
      return self->participant_->endpointRefused(true, topic_name);
    }
    return self;
  }

  ~Publisher() {
    if (writer_ != nullptr) {
      writer_->set_listener(nullptr);
      participant_->publisher()->delete_datawriter(writer_);
    }
  }
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  // Writes one sample (blocks up to the profile's max_blocking_time when the history is full).
  Status write(const Data& sample) {
    if (!writer_->write(const_cast<Data*>(&sample)))
      return unavailable("DDS write failed (history full or closed)");
    return Status::ok();
  }
  // Unregisters and disposes the instance of a keyed sample (readers see NOT_ALIVE_DISPOSED).
  void dispose(const Data& sample) {
    auto handle = writer_->lookup_instance(const_cast<Data*>(&sample));
    writer_->dispose(const_cast<Data*>(&sample), handle);
  }

  int matchedCount() const {
    std::lock_guard lock(listener_.mutex);
    return listener_.matched;
  }
  // Waits until at least `count` readers are matched, or the deadline.
  bool waitForMatch(int count, const Deadline& deadline) const {
    std::unique_lock lock(listener_.mutex);
    while (listener_.matched < count) {
      if (deadline.expired()) return false;
      listener_.changed.wait_for(lock, std::chrono::milliseconds(10));
    }
    return true;
  }
  fdds::DataWriter* writer() const { return writer_; }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  struct Listener : fdds::DataWriterListener {
    void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& info) override {
      {
        std::lock_guard lock(mutex);
        matched = info.current_count;
      }
      changed.notify_all();
      if (on_matched) on_matched(info);
    }
    mutable std::mutex mutex;
    mutable std::condition_variable changed;
    int matched = 0;
    OnMatched on_matched;
  };

  explicit Publisher(std::shared_ptr<Participant> participant) : participant_(std::move(participant)) {}

  std::shared_ptr<Participant> participant_;
  Listener listener_;
  fdds::DataWriter* writer_ = nullptr;
};

}  // namespace asymov::transport
