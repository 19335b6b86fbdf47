#pragma once
//! contimod --ros2: the service's status topic and its ik under the names and types a ROS 2 program uses
//! (rt/contimo/status, the service rq/contimo/ikRequest + rr/contimo/ikReply; idl/ros2/README.md), beside the
//! daemon's own topics, which stay as they are. An ik request from ROS 2 becomes a contimo_msgs::Request and goes
//! through the same engine (validation, admission, solver) as any other; its reply goes back on the one reply
//! topic every ROS 2 caller reads, correlated as rmw_fastrtps does it: the reply's related sample identity is the
//! request's sample identity.

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <set>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "contimo_service/engine.hpp"

namespace contimo::service {

class Ros2Bridge final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  //! Registers the ROS 2 types and creates the topics and both writers. Throws std::runtime_error (under DDS
  //! Security: a topic the permissions do not grant).
  Ros2Bridge(eprosima::fastdds::dds::DomainParticipant& participant, eprosima::fastdds::dds::Publisher& publisher,
             eprosima::fastdds::dds::Subscriber& subscriber, Engine& engine);
  ~Ros2Bridge() override;
  Ros2Bridge(const Ros2Bridge&) = delete;
  Ros2Bridge& operator=(const Ros2Bridge&) = delete;

  //! Creates the request reader: ROS 2 requests are served from here on.
  void start();
  //! Whether `route` is a ROS 2 request this bridge submitted and not yet answered; if so, answers it with
  //! `reply` (ReplySink::send calls this first). Thread-safe.
  bool answer(const Route& route, const contimo_msgs::Reply& reply);
  //! The status sample, on rt/contimo/status.
  void publish_status(const contimo_msgs::ServiceStatus& status);
  //! Waits (at most `timeout`) for the replies to be acknowledged, then deletes every entity. Idempotent; call
  //! before deleting the publisher and subscriber.
  void stop(std::chrono::milliseconds timeout);

  //! ROS 2 requests not yet answered at most; beyond, a request is answered overloaded at once (the engine
  //! answers every request it takes, so this bounds only a burst, never grows with time).
  static constexpr std::size_t max_pending = 4096;

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void write(const Route& route, const contimo_msgs::Reply& reply);

  eprosima::fastdds::dds::DomainParticipant& participant_;
  eprosima::fastdds::dds::Publisher& publisher_;
  eprosima::fastdds::dds::Subscriber& subscriber_;
  Engine& engine_;
  eprosima::fastdds::dds::Topic* request_topic_ = nullptr;
  eprosima::fastdds::dds::Topic* reply_topic_ = nullptr;
  eprosima::fastdds::dds::Topic* status_topic_ = nullptr;
  eprosima::fastdds::dds::DataReader* request_reader_ = nullptr;
  eprosima::fastdds::dds::DataWriter* reply_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* status_writer_ = nullptr;
  std::mutex mutex_;
  std::set<Route> pending_;  // requests submitted, not yet answered
  bool stopped_ = false;
};

}  // namespace contimo::service
