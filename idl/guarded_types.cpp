#include "contimo_idl/guarded_types.hpp"

#include "contimoPubSubTypes.h"
#include "contimo_ros2PubSubTypes.h"
#include "contimo_idl/cdr_prescan.hpp"

namespace contimo::idl {
namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;
using Prescan = std::optional<std::size_t> (*)(const std::uint8_t*, std::size_t);

template <class Generated>
class Guarded final : public Generated {
 public:
  Guarded(std::uint32_t max_bytes, Prescan prescan) : max_bytes_(max_bytes), prescan_(prescan) {
    this->m_typeSize = max_bytes;
  }

  bool deserialize(SerializedPayload_t* payload, void* data) override {
    if (payload == nullptr || payload->length > max_bytes_) {
      decode_stats().oversized.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    // Before Fast CDR sees it: a sequence claiming more elements than the rest of the payload could hold would be
    // resized (allocated and zeroed) to that count before its first element fails (cdr_prescan.hpp).
    if (!prescan_(payload->data, payload->length)) {
      decode_stats().malformed.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    try {
      if (Generated::deserialize(payload, data)) return true;
    } catch (...) {  // BadParamException, std::bad_alloc, std::length_error: all bytes we did not write
    }
    decode_stats().malformed.fetch_add(1, std::memory_order_relaxed);
    return false;
  }

 private:
  const std::uint32_t max_bytes_;
  const Prescan prescan_;
};

}  // namespace

DecodeStats& decode_stats() {
  static DecodeStats stats;
  return stats;
}

eprosima::fastdds::dds::TypeSupport request_type() {
  return eprosima::fastdds::dds::TypeSupport(new Guarded<contimo_msgs::RequestPubSubType>(max_request_bytes, prescan::request));
}
eprosima::fastdds::dds::TypeSupport reply_type() {
  return eprosima::fastdds::dds::TypeSupport(new Guarded<contimo_msgs::ReplyPubSubType>(max_reply_bytes, prescan::reply));
}
eprosima::fastdds::dds::TypeSupport status_type() {
  return eprosima::fastdds::dds::TypeSupport(new Guarded<contimo_msgs::ServiceStatusPubSubType>(max_status_bytes, prescan::status));
}

eprosima::fastdds::dds::TypeSupport ros2_ik_request_type() {
  return eprosima::fastdds::dds::TypeSupport(
      new Guarded<contimo::srv::dds_::Ik_Request_PubSubType>(max_ros2_request_bytes, prescan::ros2_ik_request));
}

}  // namespace contimo::idl
