// Received samples that do not decode never reach a callback and never stop the process. The
// generated PubSubTypes of Fast DDS 2.9 catch only fastcdr's NotEnoughMemoryException; a sample with
// a bad encapsulation or an impossible value (BadParamException), or a sequence length that cannot be
// allocated (std::bad_alloc), escaped into Fast DDS's receive thread and terminated the process.
// Participant::topic registers every type through GuardedType: such a sample is refused (the reader
// skips it), counted and logged.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <exception>

namespace asymov::transport {

// Samples refused since the process started, on every topic.
std::uint64_t malformedSamples();
// Counts a refused sample and logs it (the first of each type, then every 1000th).
void noteMalformedSample(const char* type_name, const char* what);

template <typename PubSubT>
class GuardedType : public PubSubT {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      if (PubSubT::deserialize(payload, data)) return true;
      noteMalformedSample(this->getName(), "truncated sample");
    } catch (const std::exception& e) {
      noteMalformedSample(this->getName(), e.what());
    } catch (...) {
      noteMalformedSample(this->getName(), "unknown exception");
    }
    return false;
  }
};

}  // namespace asymov::transport
