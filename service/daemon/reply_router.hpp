#pragma once
//! One reply writer per client, on the client's own topic "contimo_reply/<client_id>": a client's reader gets
//! (and deserialises) only its own replies. Writers are created when the daemon discovers a client's reply
//! reader and deleted when that reader goes away (or its writer loses every match), at most `capacity` at once.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/WriteParams.h>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "contimo.h"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Publisher;
class Topic;
class DataWriter;
}  // namespace eprosima::fastdds::dds

namespace contimo::service {

class ReplyRouter final : public eprosima::fastdds::dds::DataWriterListener {
 public:
  ReplyRouter(eprosima::fastdds::dds::DomainParticipant& participant, eprosima::fastdds::dds::Publisher& publisher,
              std::string reply_type_name, std::size_t capacity);
  ~ReplyRouter() override;

  //! From the discovery thread: a remote reader appeared (or left). Never blocks on entity creation.
  void reader_discovered(const std::string& topic, const std::string& type_name,
                         const eprosima::fastrtps::rtps::GUID_t& reader);
  void reader_removed(const eprosima::fastrtps::rtps::GUID_t& reader);

  //! Writes on the client's writer; false when the client has none (not discovered yet, or gone).
  bool write(const std::string& client_id, contimo_msgs::Reply& reply, eprosima::fastrtps::rtps::WriteParams& params);

  //! Deletes every writer and stops the router thread. Idempotent; call before deleting the publisher.
  void stop();

  std::size_t clients() const;
  uint64_t refused() const { return refused_.load(std::memory_order_relaxed); }

 private:
  struct Route {
    eprosima::fastdds::dds::Topic* topic = nullptr;
    eprosima::fastdds::dds::DataWriter* writer = nullptr;
    std::vector<eprosima::fastrtps::rtps::GUID_t> readers;  // normally one: the client's
  };
  struct Command {
    enum Kind { add, remove_reader, check_unmatched } kind;
    std::string client_id;
    eprosima::fastrtps::rtps::GUID_t reader;
  };

  void on_publication_matched(eprosima::fastdds::dds::DataWriter* writer,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& status) override;
  void push(Command c);
  void loop();
  void apply(const Command& c);
  void destroy(const Route& r);

  eprosima::fastdds::dds::DomainParticipant& participant_;
  eprosima::fastdds::dds::Publisher& publisher_;
  const std::string type_name_;
  const std::size_t capacity_;

  // Writes hold it shared (concurrently, from intake and workers); only the router thread changes the map.
  mutable std::shared_mutex routes_mutex_;
  std::unordered_map<std::string, Route> routes_;
  std::atomic<uint64_t> refused_{0};

  std::mutex commands_mutex_;
  std::condition_variable commands_cv_;
  std::deque<Command> commands_;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace contimo::service
