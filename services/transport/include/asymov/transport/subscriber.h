// Subscriber<PubSubT>: an RAII typed DataReader over a fastddsgen PubSubType. Samples are handed to
// a callback on the DDS listener thread; exceptions thrown by callbacks are caught and logged, never
// propagated into Fast DDS. Optional content filter (DDS-SQL) and match/liveliness callbacks.
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/transport/participant.h"

namespace asymov::transport {

struct TopicFilter {
  std::string expression;               // e.g. "client_id = %0"
  std::vector<std::string> parameters;  // e.g. {"'client-7'"}
};

template <typename PubSubT>
class Subscriber {
 public:
  using Data = typename PubSubT::type;
  struct Callbacks {
    // A valid sample (moved out of the reader).
    std::function<void(Data&&, const fdds::SampleInfo&)> on_sample;
    // An instance became NOT_ALIVE (disposed or no writers); the handle identifies the instance.
    std::function<void(const fdds::SampleInfo&)> on_instance_gone;
    std::function<void(const fdds::SubscriptionMatchedStatus&)> on_matched;
    std::function<void(const fdds::LivelinessChangedStatus&)> on_liveliness;
  };

  static StatusOr<std::unique_ptr<Subscriber>> create(
      std::shared_ptr<Participant> participant, const std::string& topic_name, const std::string& profile,
      Callbacks callbacks, const std::optional<TopicFilter>& filter = std::nullopt) {
    auto topic = participant->topic<PubSubT>(topic_name);
    if (!topic.isOk()) return topic.status();
    fdds::TopicDescription* description = *topic;
    if (filter) {
      auto filtered =
          participant->filteredTopic(topic_name + "#" + filter->expression + "#" +
                                         (filter->parameters.empty() ? "" : filter->parameters[0]),
                                     *topic, filter->expression, filter->parameters);
      if (!filtered.isOk()) return filtered.status();
      description = *filtered;
    }
    fdds::DataReaderQos qos;
    if (participant->subscriber()->get_datareader_qos_from_profile(profile, qos) != ReturnCode::RETCODE_OK) {
      return failedPrecondition("data_reader profile '" + profile + "' not found in the loaded XML profiles");
    }
    std::unique_ptr<Subscriber> self(new Subscriber(std::move(participant), std::move(callbacks)));
    auto mask = fdds::StatusMask::data_available()
                << fdds::StatusMask::subscription_matched() << fdds::StatusMask::liveliness_changed();
    self->reader_ =
        self->participant_->subscriber()->create_datareader(description, qos, &self->listener_, mask);
    if (self->reader_ == nullptr) {
      return self->participant_->endpointRefused(false, topic_name);
    }
    return self;
  }

  ~Subscriber() {
    if (reader_ != nullptr) {
      reader_->set_listener(nullptr);
      participant_->subscriber()->delete_datareader(reader_);
    }
  }
  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;

  int matchedCount() const {
    std::lock_guard lock(listener_.mutex);
    return listener_.matched;
  }
  bool waitForMatch(int count, const Deadline& deadline) const {
    std::unique_lock lock(listener_.mutex);
    while (listener_.matched < count) {
      if (deadline.expired()) return false;
      listener_.changed.wait_for(lock, std::chrono::milliseconds(10));
    }
    return true;
  }
  fdds::DataReader* reader() const { return reader_; }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  struct Listener : fdds::DataReaderListener {
    explicit Listener(Callbacks cbs) : callbacks(std::move(cbs)) {}
    void on_data_available(fdds::DataReader* reader) override {
      fdds::SampleInfo info;
      Data sample;
      // Take everything available; a throwing callback loses only its own sample.
      while (reader->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
        guarded([&] {
          if (info.valid_data) {
            if (callbacks.on_sample) callbacks.on_sample(std::move(sample), info);
          } else if (info.instance_state != fdds::ALIVE_INSTANCE_STATE && callbacks.on_instance_gone) {
            callbacks.on_instance_gone(info);
          }
        });
        sample = Data();
      }
    }
    void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& info) override {
      {
        std::lock_guard lock(mutex);
        matched = info.current_count;
      }
      changed.notify_all();
      guarded([&] {
        if (callbacks.on_matched) callbacks.on_matched(info);
      });
    }
    void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& status) override {
      guarded([&] {
        if (callbacks.on_liveliness) callbacks.on_liveliness(status);
      });
    }
    template <typename F>
    void guarded(F&& f) {
      try {
        f();
      } catch (const std::exception& e) {
        spdlog::error("transport: exception in a reader callback: {}", e.what());
      } catch (...) {
        spdlog::error("transport: unknown exception in a reader callback");
      }
    }
    Callbacks callbacks;
    mutable std::mutex mutex;
    mutable std::condition_variable changed;
    int matched = 0;
  };

  Subscriber(std::shared_ptr<Participant> participant, Callbacks callbacks)
      : participant_(std::move(participant)), listener_(std::move(callbacks)) {}

  std::shared_ptr<Participant> participant_;
  Listener listener_;
  fdds::DataReader* reader_ = nullptr;
};

}  // namespace asymov::transport
