// RosService<RequestPubSub, ResponsePubSub>: the server side of one ROS 2 service over plain Fast DDS,
// with rmw_fastrtps_cpp's conventions: request topic rq/<name>Request, reply topic rr/<name>Reply,
// the ROS 2 service QoS (RELIABLE, VOLATILE, KEEP_LAST 10), and the request identity out of band:
// a reply's related sample identity is its request's sample identity, the writer GUID replaced by
// the client's reply reader GUID when the client put that in the request's related sample identity
// (as rmw_fastrtps clients do). Requests arrive on the DDS thread: `on_request` must be short
// (queue the work); reply() may be called from any thread, at any time later.
#pragma once

#include <fastdds/rtps/common/SampleIdentity.h>
#include <fastdds/rtps/common/WriteParams.h>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <memory>
#include <string>

#include "asymov/core/status.h"
#include "asymov/transport/participant.h"
#include "internal/ros2_qos.h"

namespace asymov::ros2::internal {

template <typename RequestPubSub, typename ResponsePubSub>
class RosService : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Request = typename RequestPubSub::type;
  using Response = typename ResponsePubSub::type;
  using Identity = eprosima::fastrtps::rtps::SampleIdentity;
  using OnRequest = std::function<void(Request&& request, const Identity& reply_to)>;

  // `service` is the full ROS 2 name without the leading slash ("asymov/validate_plan").
  static StatusOr<std::unique_ptr<RosService>> create(std::shared_ptr<transport::Participant> participant,
                                                      const std::string& service, OnRequest on_request) {
    namespace fdds = eprosima::fastdds::dds;
    std::unique_ptr<RosService> self(new RosService(participant, std::move(on_request)));
    const std::string rq = "rq/" + service + "Request";
    const std::string rr = "rr/" + service + "Reply";
    auto reply_topic = participant->topic<ResponsePubSub>(rr);
    if (!reply_topic.isOk()) return reply_topic.status();
    self->writer_ =
        participant->publisher()->create_datawriter(*reply_topic, rosWriterQos(Latching::kVolatile));
    if (self->writer_ == nullptr) return participant->endpointRefused(true, rr, "ros2: ");
    auto request_topic = participant->topic<RequestPubSub>(rq);
    if (!request_topic.isOk()) return request_topic.status();
    self->reader_ = participant->subscriber()->create_datareader(
        *request_topic, rosReaderQos(Latching::kVolatile), self.get(), fdds::StatusMask::data_available());
    if (self->reader_ == nullptr) return participant->endpointRefused(false, rq, "ros2: ");
    return self;
  }

  ~RosService() override {
    if (reader_ != nullptr) {
      reader_->set_listener(nullptr);
      participant_->subscriber()->delete_datareader(reader_);
    }
    if (writer_ != nullptr) participant_->publisher()->delete_datawriter(writer_);
  }
  RosService(const RosService&) = delete;
  RosService& operator=(const RosService&) = delete;

  bool reply(const Identity& reply_to, Response& response) {
    eprosima::fastrtps::rtps::WriteParams params;
    params.related_sample_identity(reply_to);
    return writer_->write(&response, params);
  }

  eprosima::fastdds::dds::DataReader* reader() const { return reader_; }
  eprosima::fastdds::dds::DataWriter* writer() const { return writer_; }

  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    Request sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (r->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      Identity reply_to = info.sample_identity;
      if (info.related_sample_identity.writer_guid() != eprosima::fastrtps::rtps::GUID_t::unknown())
        reply_to.writer_guid() = info.related_sample_identity.writer_guid();
      on_request_(std::move(sample), reply_to);
      sample = Request();
    }
  }

 private:
  RosService(std::shared_ptr<transport::Participant> participant, OnRequest on_request)
      : participant_(std::move(participant)), on_request_(std::move(on_request)) {}

  std::shared_ptr<transport::Participant> participant_;
  OnRequest on_request_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace asymov::ros2::internal
