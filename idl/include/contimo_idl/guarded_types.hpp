#pragma once
//! Type supports that never let bytes from the network throw. fastddsgen's deserialize() catches only Fast CDR's
//! NotEnoughMemoryException; any other (an invalid boolean byte, a bad enum: BadParamException) escaped from
//! DataReader::take_next_sample and terminated the process. Here every exception is caught and counted, and a
//! payload over the type's byte limit is dropped before it is decoded. A payload whose sequence lengths claim
//! more elements than its remaining bytes could hold is refused (counted malformed) before Fast CDR resizes a
//! vector to the claimed count (cdr_prescan.hpp): no sample makes its reader allocate more than a small multiple
//! of its own size. When deserialize() returns false, Fast DDS 2.9 removes the sample from the reader's history
//! and goes on with the next one.

#include <atomic>
#include <cstdint>
#include <fastdds/dds/topic/TypeSupport.hpp>

namespace contimo::idl {

//! What a participant refused to decode, since it started. Shared by every guarded type of one process.
struct DecodeStats {
  std::atomic<std::uint64_t> malformed{0};  //!< deserialisation failed (any exception, a short buffer, a forged length)
  std::atomic<std::uint64_t> oversized{0};  //!< payload over the type's byte limit, not decoded
};
DecodeStats& decode_stats();

//! Byte limits of one sample (CDR payload, encapsulation included).
//! A request is small but for the plan's motion spec (64 KiB at most); 96 KiB leaves room for every other field.
inline constexpr std::uint32_t max_request_bytes = 96 * 1024;
//! A reply: 200,000 plan samples (contimod's --max-plan-samples ceiling) of ~190 bytes, with headroom.
inline constexpr std::uint32_t max_reply_bytes = 48u * 1024 * 1024;
//! A status sample: a few KiB (counts and latencies per operation and status).
inline constexpr std::uint32_t max_status_bytes = 256 * 1024;

//! The Request, Reply and ServiceStatus type supports, guarded. Register these, never the generated ones.
//! A Request's max serialized size is max_request_bytes: a reader in PREALLOCATED_MEMORY_MODE then drops a
//! larger sample (DATA or DATA_FRAG) before allocating it.
eprosima::fastdds::dds::TypeSupport request_type();
eprosima::fastdds::dds::TypeSupport reply_type();
eprosima::fastdds::dds::TypeSupport status_type();

//! contimod --ros2 reads one more type: contimo::srv::dds_::Ik_Request_ (a robot name and six numbers).
inline constexpr std::uint32_t max_ros2_request_bytes = 4 * 1024;
eprosima::fastdds::dds::TypeSupport ros2_ik_request_type();

}  // namespace contimo::idl
