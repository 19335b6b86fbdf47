#pragma once
//! Topic names and QoS shared by the daemon and the clients (the transport lives in the XML profile).

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace contimo::wire {

inline constexpr const char* request_topic = "contimo_request";
inline constexpr const char* reply_topic = "contimo_reply";
inline constexpr const char* status_topic = "contimo_status";
//! The reply type's field the clients' content filter selects on.
inline constexpr const char* reply_filter_expression = "client_id = %0";

//! Requests and replies: reliable, volatile, deep enough for bursts of asynchronous calls.
eprosima::fastdds::dds::DataWriterQos request_writer_qos();
eprosima::fastdds::dds::DataReaderQos request_reader_qos();
eprosima::fastdds::dds::DataWriterQos reply_writer_qos();
eprosima::fastdds::dds::DataReaderQos reply_reader_qos();
//! Status: reliable, TRANSIENT_LOCAL, last value per daemon instance (late joiners get it at once).
eprosima::fastdds::dds::DataWriterQos status_writer_qos();
eprosima::fastdds::dds::DataReaderQos status_reader_qos();

}  // namespace contimo::wire
