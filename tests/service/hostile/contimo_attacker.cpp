// contimo_attacker: a hostile remote participant for the hardening tests (tests/service/test_hostile.cpp).
// It writes hand-made CDR on contimo's request topic through a raw type of the Request's name
// (raw_request_type.hpp, cdr_builder.hpp), subscribes where it should not, announces a type contimo does not know
// with its type objects, opens idle reply routes, floods plans. Every participant uses the loopback profile
// (contimo::wire::load_profile("")); every wait is bounded.
//
// Output: one line per subcommand on stdout, "attacker <cmd>: key=value ..." (the tests parse it), and
// "case NAME status S" lines for seq-overflow. Exit 0 when the attack was delivered (matched and, where the attack
// allows it, acknowledged), 2 when the daemon was not found, 1 on any other failure.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/WriteParams.h>

#include "cdr_builder.hpp"
#include "contimo.h"  // the replies it reads off its own reply topics
#include "contimo_client/client.hpp"
#include "contimo_idl/guarded_types.hpp"
#include "contimo_wire/profile.hpp"
#include "contimo_wire/qos.hpp"
#include "raw_request_type.hpp"
#include "strangerPubSubTypes.h"
#include "strangerTypeObject.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
using namespace contimo;
using namespace contimo::hostile;
using Clock = std::chrono::steady_clock;
using Ms = std::chrono::milliseconds;
using eprosima::fastrtps::types::ReturnCode_t;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

//! Sleeps in 10 ms steps until `end` or SIGTERM/SIGINT.
void linger_until(Clock::time_point end) {
  while (!g_stop.load() && Clock::now() < end) std::this_thread::sleep_for(Ms(10));
}

void touch(const std::string& path) {
  if (path.empty()) return;
  std::ofstream(path) << getpid() << "\n";
}

std::string own_client_id(const std::string& tag) {
  return "attacker-" + tag + "-" + std::to_string(getpid());
}

fdds::DomainParticipant* make_participant(int domain, fdds::DomainParticipantListener* listener = nullptr) {
  const wire::AppliedProfile profile = wire::load_profile("");  // loopback only
  auto* p = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(domain), profile.qos, listener,
      listener ? fdds::StatusMask::none() : fdds::StatusMask::all());
  if (!p) throw std::runtime_error("cannot create the attacker's participant");
  return p;
}

void delete_participant(fdds::DomainParticipant* p) {
  if (!p) return;
  p->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(p);
}

//! A raw request writer on contimo_request and a reply reader on the attacker's own reply topic.
class RawSender final : public fdds::DataReaderListener {
 public:
  RawSender(int domain, std::string client_id, uint32_t max_bytes) : client_id_(std::move(client_id)) {
    participant_ = make_participant(domain);
    fdds::TypeSupport raw(new RawRequestType(max_bytes));
    raw.register_type(participant_);
    fdds::TypeSupport reply = idl::reply_type();
    reply.register_type(participant_);
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    request_topic_ = participant_->create_topic(wire::request_topic, raw.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    reply_topic_ = participant_->create_topic(wire::reply_topic_for(client_id_), reply.get_type_name(),
                                              fdds::TOPIC_QOS_DEFAULT);
    if (!publisher_ || !subscriber_ || !request_topic_ || !reply_topic_)
      throw std::runtime_error("cannot create the attacker's entities");
    reader_ = subscriber_->create_datareader(reply_topic_, wire::reply_reader_qos(), this);
    writer_ = publisher_->create_datawriter(request_topic_, wire::request_writer_qos());
    if (!reader_ || !writer_) throw std::runtime_error("cannot create the attacker's reader or writer");
  }
  ~RawSender() override {
    if (reader_) reader_->set_listener(nullptr);
    delete_participant(participant_);
  }

  const std::string& client_id() const { return client_id_; }

  //! Matched both ways, and a well-formed ping answered (so the daemon's route to this reader exists).
  bool handshake(Ms timeout) {
    const auto end = Clock::now() + timeout;
    fdds::PublicationMatchedStatus pm;
    fdds::SubscriptionMatchedStatus sm;
    for (;;) {
      writer_->get_publication_matched_status(pm);
      reader_->get_subscription_matched_status(sm);
      if (pm.current_count > 0 && sm.current_count > 0) break;
      if (Clock::now() > end) {
        std::fprintf(stderr, "attacker: request writer matched %d, reply reader matched %d\n", pm.current_count,
                     sm.current_count);
        return false;
      }
      std::this_thread::sleep_for(Ms(5));
    }
    Ms wait(50);
    for (uint64_t id = handshake_base; Clock::now() < end; ++id) {
      if (!send(encode(ping_request(client_id_, id)))) return false;
      if (wait_reply(id, wait) >= 0) return true;  // its status (ok is 0); -1: none yet
      wait = std::min(wait * 2, Ms(400));
    }
    return false;
  }

  bool send(const std::vector<uint8_t>& payload) {
    std::vector<uint8_t> copy = payload;
    return writer_->write(&copy);
  }

  bool acknowledged(Ms timeout) {
    return writer_->wait_for_acknowledgments(
               eprosima::fastrtps::Duration_t(std::chrono::duration<double>(timeout).count())) ==
           ReturnCode_t::RETCODE_OK;
  }

  //! Waits (bounded) for the reply to request `id`; its status, or -1.
  int wait_reply(uint64_t id, Ms timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return status_by_id_.count(id) > 0; });
    auto it = status_by_id_.find(id);
    return it == status_by_id_.end() ? -1 : it->second;
  }
  //! Waits (bounded) until `n` replies other than the handshake's came; their count.
  int wait_replies(int n, Ms timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return replies_ >= n; });
    return replies_;
  }
  std::string statuses() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string s;
    for (const auto& [code, n] : by_status_) s += (s.empty() ? "" : ",") + std::to_string(code) + ":" + std::to_string(n);
    return s.empty() ? "none" : s;
  }
  int replies() {
    std::lock_guard<std::mutex> lock(mutex_);
    return replies_;
  }

  void on_data_available(fdds::DataReader* r) override {
    contimo_msgs::Reply reply;
    fdds::SampleInfo info;
    while (r->take_next_sample(&reply, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      status_by_id_[reply.request_id()] = reply.status();
      if (reply.request_id() < handshake_base) {
        ++replies_;
        ++by_status_[reply.status()];
      }
      cv_.notify_all();
    }
  }

  static constexpr uint64_t handshake_base = uint64_t{1} << 40;

 private:
  std::string client_id_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  fdds::Topic* request_topic_ = nullptr;
  fdds::Topic* reply_topic_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<uint64_t, int32_t> status_by_id_;
  std::map<int32_t, int> by_status_;
  int replies_ = 0;
};

struct Common {
  int domain = 0;
  int wait_ms = 3000;
  std::string tag = "x";
  std::string ready_file;
};

std::unique_ptr<RawSender> connect(const Common& c, uint32_t max_bytes = 256 * 1024, std::string id = {}) {
  auto s = std::make_unique<RawSender>(c.domain, id.empty() ? own_client_id(c.tag) : std::move(id), max_bytes);
  if (!s->handshake(Ms(15000))) {
    std::fprintf(stderr, "attacker: no contimod on domain %d\n", c.domain);
    return nullptr;
  }
  return s;
}

//! Sends `payloads`, waits for their acknowledgement and for `expect_replies` replies; prints the summary.
int deliver(const Common& c, RawSender& s, const std::string& name, const std::vector<std::vector<uint8_t>>& payloads,
            int expect_replies, bool need_ack = true) {
  int sent = 0;
  for (const auto& p : payloads) sent += s.send(p);
  const bool acked = s.acknowledged(Ms(c.wait_ms));
  const int replies = expect_replies > 0 ? s.wait_replies(expect_replies, Ms(c.wait_ms)) : [&] {
    std::this_thread::sleep_for(Ms(std::min(c.wait_ms, 500)));  // anything that would come has come
    return s.replies();
  }();
  std::printf("attacker %s: sent=%d acknowledged=%d replies=%d statuses=%s\n", name.c_str(), sent, acked ? 1 : 0,
              replies, s.statuses().c_str());
  std::fflush(stdout);
  return sent == static_cast<int>(payloads.size()) && (acked || !need_ack) ? 0 : 1;
}

WireRequest ik_cdr(const std::string& id, uint64_t rid) {
  WireRequest r = ping_request(id, rid);
  r.op = 1;  // OP_IK
  r.robot = "cdr";
  r.input = {0.075, 0.0, -0.175};
  return r;
}

// --- the attacks ----------------------------------------------------------------------------------------------

int bad_bool(const Common& c, int count, const std::string& where) {
  auto s = connect(c);
  if (!s) return 2;
  std::vector<std::vector<uint8_t>> out;
  for (int i = 0; i < count; ++i) {
    WireRequest r = ik_cdr(s->client_id(), 1 + static_cast<uint64_t>(i));
    if (where == "warm_start") {
      r.warm_start = static_cast<uint8_t>(2 + i % 254);
    } else if (where == "gravity_off") {
      r.model = 1;  // MODEL_KINETOSTATIC
      r.load.resize(1);
      r.load[0].gravity_off = 0x02;
    } else if (where == "interference_off") {
      r.constrained.resize(1);
      r.constrained[0].policy = 1;
      r.constrained[0].interference_off = 0xff;
    } else if (where == "job") {
      r.op = 5;  // OP_JOB_START
      r.input.clear();
      r.job.resize(1);
      r.job[0].interference_off = 0x02;
    } else {
      throw std::runtime_error("bad-bool: unknown --where " + where);
    }
    out.push_back(encode(r));
  }
  return deliver(c, *s, "bad-bool", out, 0);
}

int bad_enum(const Common& c, int count) {
  auto s = connect(c);
  if (!s) return 2;
  std::vector<std::vector<uint8_t>> out;
  for (int i = 0; i < count; ++i) {
    WireRequest r = ik_cdr(s->client_id(), 1 + static_cast<uint64_t>(i));
    switch (i % 4) {
      case 0: r.op = 99; break;
      case 1: r.op = 8; break;  // OP_JOB_FEEDBACK: never a request
      case 2: r.model = 7; break;
      default: r.op = 0xffffffffu; break;
    }
    out.push_back(encode(r));
  }
  return deliver(c, *s, "bad-enum", out, count);
}

//! Each case exceeds one IDL bound (or a fixed size) by one element; every one must be refused invalid_request.
int seq_overflow(const Common& c) {
  auto s = connect(c);
  if (!s) return 2;
  std::vector<std::pair<std::string, WireRequest>> cases;
  uint64_t id = 1;
  auto add = [&](const std::string& name, WireRequest r) {
    r.request_id = id++;
    cases.emplace_back(name, std::move(r));
  };
  WireRequest base = ik_cdr(s->client_id(), 0);
  {
    WireRequest r = base;
    r.input.assign(17, 0.01);
    add("input=17", r);
  }
  {
    WireRequest r = base;
    r.seed.assign(17, 0.3);
    add("seed=17", r);
  }
  {
    WireRequest r = ping_request(s->client_id(), 0);  // a ping ignores input, but not its bound
    r.input.assign(17, 0.0);
    add("ping-input=17", r);
  }
  {
    WireRequest r = base;
    r.model = 1;
    r.load.resize(2);
    add("load=2", r);
  }
  {
    WireRequest r = base;
    r.model = 1;
    r.load.resize(1);
    r.load[0].gravity_direction = {0, 0, -1, 0};
    add("gravity_direction=4", r);
  }
  {
    WireRequest r = base;
    r.constrained.resize(2);  // policy 0 (newton): no worker process needed to answer
    add("constrained=2", r);
  }
  {
    WireRequest r = base;
    r.op = 5;  // OP_JOB_START, coarse so that an accepted one would end at once
    r.input.clear();
    r.job.resize(2);
    r.job[0].resolution = r.job[1].resolution = 0.05;
    add("job=2", r);
  }
  std::vector<std::vector<uint8_t>> out;
  for (const auto& [name, r] : cases) out.push_back(encode(r));
  int sent = 0;
  for (const auto& p : out) sent += s->send(p);
  const bool acked = s->acknowledged(Ms(c.wait_ms));
  int refused = 0;
  for (const auto& [name, r] : cases) {
    const int st = s->wait_reply(r.request_id, Ms(c.wait_ms));
    refused += st == 4;
    std::printf("case %s status %d\n", name.c_str(), st);
  }
  std::printf("attacker seq-overflow: sent=%d acknowledged=%d cases=%zu refused=%d statuses=%s\n", sent, acked ? 1 : 0,
              cases.size(), refused, s->statuses().c_str());
  std::fflush(stdout);
  return sent == static_cast<int>(out.size()) && acked ? 0 : 1;
}

//! Length fields that lie about what follows, and payloads cut short: every one fails to decode.
int lies(const Common& c) {
  auto s = connect(c);
  if (!s) return 2;
  std::vector<std::vector<uint8_t>> out;
  WireRequest a = ik_cdr(s->client_id(), 1);
  a.input_length_claim = 90000;  // a few bytes follow
  out.push_back(encode(a));
  WireRequest b = ik_cdr(s->client_id(), 2);
  b.model = 1;
  b.load_length_claim = 0x7fffffff;
  out.push_back(encode(b));
  WireRequest t = ik_cdr(s->client_id(), 3);
  t.client_id = std::string(100, 'a');
  t.truncate_to = 40;  // inside the client id
  out.push_back(encode(t));
  CdrBuilder huge;  // a string that claims 4 GB
  huge.u32(0xfffffff0u);
  huge.raw({'x', 'y', 'z', 0});
  out.push_back(huge.payload());
  out.push_back({0x00, 0x01, 0x00, 0x00});  // an empty body
  return deliver(c, *s, "lies", out, 0);
}

//! A plan request whose payload is `bytes` long (the motion spec padded with spaces).
int oversize(const Common& c, std::size_t bytes, int count) {
  auto s = connect(c, static_cast<uint32_t>(std::max<std::size_t>(bytes + 1024, 256 * 1024)));
  if (!s) return 2;
  std::vector<std::vector<uint8_t>> out;
  for (int i = 0; i < count; ++i) {
    WireRequest r = ping_request(s->client_id(), 1 + static_cast<uint64_t>(i));
    r.op = 4;  // OP_PLAN
    r.robot = "cdr";
    const std::size_t base = encode(r).size();
    r.motion_spec.assign(bytes > base ? bytes - base : 0, ' ');
    out.push_back(encode(r));
  }
  // A request over the daemon's slot is never acknowledged (Fast DDS drops it); a smaller one is answered.
  return deliver(c, *s, "oversize", out, bytes < idl::max_request_bytes ? count : 0, false);
}

//! fk with a seed and warm_start under another client's id: the reply goes nowhere, the victim's warm start stays.
int spoof(const Common& c, const std::string& victim, const std::string& robot, const std::vector<double>& input,
          const std::vector<double>& seed, int count) {
  auto s = connect(c);  // handshake under its own id
  if (!s) return 2;
  std::vector<std::vector<uint8_t>> out;
  for (int i = 0; i < count; ++i) {
    WireRequest r = ping_request(victim, 1000000 + static_cast<uint64_t>(i));
    r.op = 2;  // OP_FK
    r.robot = robot;
    r.input = input;
    r.seed = seed;
    r.warm_start = 1;
    out.push_back(encode(r));
  }
  return deliver(c, *s, "spoof", out, 0);
}

int cancel(const Common& c, uint64_t job) {
  auto s = connect(c);
  if (!s) return 2;
  WireRequest r = ping_request(s->client_id(), 1);
  r.op = 7;  // OP_JOB_CANCEL
  r.job_id = job;
  const int rc = deliver(c, *s, "cancel", {encode(r)}, 1);
  return rc;
}

//! A reader on the victim's reply topic for `seconds`: counts what DDS delivers to it.
int eavesdrop(const Common& c, const std::string& victim, double seconds) {
  fdds::DomainParticipant* p = make_participant(c.domain);
  fdds::TypeSupport reply = idl::reply_type();
  reply.register_type(p);
  auto* topic = p->create_topic(wire::reply_topic_for(victim), reply.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  auto* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  auto* reader = sub->create_datareader(topic, wire::reply_reader_qos());
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  fdds::SubscriptionMatchedStatus sm;
  bool matched = false;
  int samples = 0;
  while (!g_stop.load() && Clock::now() < end) {
    reader->get_subscription_matched_status(sm);
    if (!matched && sm.current_count > 0) {
      matched = true;
      touch(c.ready_file);
    }
    contimo_msgs::Reply r;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&r, &info) == ReturnCode_t::RETCODE_OK) samples += info.valid_data;
    std::this_thread::sleep_for(Ms(10));
  }
  std::printf("attacker eavesdrop: matched=%d samples=%d\n", matched ? 1 : 0, samples);
  std::fflush(stdout);
  delete_participant(p);
  return matched ? 0 : 1;
}

//! `n` reply readers spread over `participants` participants (at most 4 routes each are granted).
int idle_readers(const Common& c, int n, int participants, double seconds) {
  std::vector<fdds::DomainParticipant*> ps;
  int made = 0;
  for (int p = 0; p < participants; ++p) {
    fdds::DomainParticipant* part = make_participant(c.domain);
    ps.push_back(part);
    fdds::TypeSupport reply = idl::reply_type();
    reply.register_type(part);
    auto* sub = part->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    for (int i = p; i < n; i += participants) {
      const std::string id = "idle-" + std::to_string(getpid()) + "-" + c.tag + "-" + std::to_string(i);
      auto* topic = part->create_topic(wire::reply_topic_for(id), reply.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
      made += topic && sub->create_datareader(topic, wire::reply_reader_qos()) != nullptr;
    }
  }
  touch(c.ready_file);
  std::printf("attacker idle-readers: readers=%d participants=%d\n", made, participants);
  std::fflush(stdout);
  linger_until(Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
  for (auto* p : ps) delete_participant(p);
  return made == n ? 0 : 1;
}

//! Announces contimo_stranger::Stranger with its TypeObject and TypeInformation: on its own topic, on contimo's
//! request topic, on a reply topic and on the status topic; writes samples on each and lingers.
int stranger_type(const Common& c, double seconds) {
  registerstrangerTypes();  // type objects in this process only
  fdds::DomainParticipant* p = make_participant(c.domain);
  fdds::TypeSupport type(new contimo_stranger::StrangerPubSubType());
  type->auto_fill_type_object(true);
  type->auto_fill_type_information(true);
  if (type.register_type(p) != ReturnCode_t::RETCODE_OK) throw std::runtime_error("cannot register Stranger");
  auto* pub = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  auto* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  const std::vector<std::string> topics = {"stranger_topic", wire::request_topic, wire::status_topic,
                                           wire::reply_topic_for(own_client_id(c.tag))};
  std::vector<fdds::DataWriter*> writers;
  for (const auto& name : topics) {
    auto* t = p->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (!t) throw std::runtime_error("cannot create topic " + name);
    writers.push_back(pub->create_datawriter(t, fdds::DATAWRITER_QOS_DEFAULT));
    sub->create_datareader(t, fdds::DATAREADER_QOS_DEFAULT);
  }
  touch(c.ready_file);
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  int written = 0;
  for (int i = 0; !g_stop.load() && Clock::now() < end && i < 100000; ++i) {
    contimo_stranger::Stranger s;
    s.id(i);
    s.name("stranger");
    for (auto* w : writers) written += w && w->write(&s);
    std::this_thread::sleep_for(Ms(50));
  }
  std::printf("attacker stranger-type: topics=%zu written=%d\n", topics.size(), written);
  std::fflush(stdout);
  delete_participant(p);
  return 0;
}

//! A participant without any type: discovers the daemon, counts its endpoints and whether they carry type objects.
class PlainListener final : public fdds::DomainParticipantListener {
 public:
  std::atomic<int> participants{0}, contimod{0}, writers{0}, readers{0}, with_type_info{0};
  void on_participant_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& i) override {
    if (i.status != eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    ++participants;
    if (i.info.m_participantName.to_string().rfind("contimod", 0) == 0) ++contimod;
  }
  void on_publisher_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& i) override {
    ++writers;
    if (i.info.has_type_information() || i.info.has_type()) ++with_type_info;
  }
  void on_subscriber_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& i) override {
    ++readers;
    if (i.info.has_type_information() || i.info.has_type()) ++with_type_info;
  }
};

int plain(const Common& c, double seconds) {
  PlainListener listener;
  fdds::DomainParticipant* p = make_participant(c.domain, &listener);
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  bool ready = false;
  while (!g_stop.load() && Clock::now() < end) {
    if (!ready && listener.contimod.load() > 0 && listener.writers.load() > 0) {
      ready = true;
      touch(c.ready_file);
    }
    std::this_thread::sleep_for(Ms(10));
  }
  std::printf("attacker plain: participants=%d contimod=%d writers=%d readers=%d with_type_info=%d\n",
              listener.participants.load(), listener.contimod.load(), listener.writers.load(),
              listener.readers.load(), listener.with_type_info.load());
  std::fflush(stdout);
  p->set_listener(nullptr);
  delete_participant(p);
  return listener.contimod.load() > 0 ? 0 : 1;
}

//! `n` asynchronous plans from one ordinary client, as fast as it can send them: loaded (kinetostatic, one solve per
//! sample) or, with `big`, 5000-sample dwells (0.7 MB replies). Reports after every call ended or after `for_s`
//! seconds (then the unfinished ones are "pending"), whichever comes first.
int flood_plans(const Common& c, int n, double length, bool big, double for_s, double timeout_s) {
  client::Client cl(client::ClientOptions{c.domain, "", ""});
  if (!cl.wait_for_service(Ms(15000))) return 2;
  std::ostringstream spec;
  spec.precision(17);
  if (big) {
    spec << R"({"v_max": 0.1, "a_max": 1, "cycle_time": 0.02, "segments": [{"line": {"from": [0, 0, -0.2], )"
         << R"("to": [0, 0, -0.2]}, "dwell": 99.97}]})";
  } else {
    // A slow line: about length / 1 mm/s / 20 ms samples, each one kinetostatic IK under a 1 N load.
    spec << R"({"v_max": 0.001, "a_max": 0.01, "cycle_time": 0.02, "model": "kinetostatic",)"
         << R"( "load": {"force": [0, 0, -1]}, "segments": [{"line": {"from": [0, 0, -0.2], "to": [)" << length
         << R"(, 0, -0.2]}}]})";
  }
  client::CallOptions o;
  o.timeout = Ms(static_cast<int64_t>(timeout_s * 1000));
  const auto t0 = Clock::now();
  std::vector<std::future<client::Result>> calls;
  for (int i = 0; i < n && !g_stop.load(); ++i) calls.push_back(cl.plan_async("cdr", spec.str(), o));
  touch(c.ready_file);
  const auto end = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(for_s));
  std::map<std::string, int> by;
  std::vector<bool> done(calls.size(), false);
  std::size_t left = calls.size();
  while (left > 0 && !g_stop.load() && Clock::now() < end) {
    for (std::size_t i = 0; i < calls.size(); ++i) {
      if (done[i] || calls[i].wait_for(Ms(0)) != std::future_status::ready) continue;
      done[i] = true;
      --left;
      ++by[wire::to_string(calls[i].get().code)];
    }
    std::this_thread::sleep_for(Ms(20));
  }
  if (left > 0) by["pending"] = static_cast<int>(left);
  std::string s;
  for (const auto& [k, v] : by) s += (s.empty() ? "" : ",") + k + ":" + std::to_string(v);
  std::printf("attacker flood-plans: sent=%zu statuses=%s\n", calls.size(), s.c_str());
  std::fflush(stdout);
  // Unfinished calls are abandoned: the client's destructor fails them.
  return 0;
}

std::vector<double> parse_csv(const std::string& s) {
  std::vector<double> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) v.push_back(std::stod(item));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  CLI::App app{"contimo_attacker: a hostile participant for the contimod hardening tests (loopback profile only)"};
  app.require_subcommand(1);
  Common c;
  app.add_option("--domain", c.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--wait-ms", c.wait_ms, "Bound of each wait (acknowledgements, replies)")->capture_default_str();
  app.add_option("--tag", c.tag, "Part of this attacker's client ids");
  app.add_option("--ready-file", c.ready_file, "Created once the attack is in place (for the tests)");

  int count = 1;
  std::string where = "warm_start";
  auto* bb = app.add_subcommand("bad-bool", "Requests with a boolean byte that is neither 0 nor 1");
  bb->add_option("--count", count)->capture_default_str();
  bb->add_option("--where", where, "warm_start, gravity_off, interference_off or job")->capture_default_str();
  auto* be = app.add_subcommand("bad-enum", "Requests with operation/model values past the last enumerator");
  be->add_option("--count", count)->capture_default_str();
  auto* so = app.add_subcommand("seq-overflow", "Sequences one past their IDL bound (input, seed, load, ...)");
  auto* li = app.add_subcommand("lies", "Length fields that lie, truncated and empty payloads");
  std::size_t bytes = 0;
  auto* ov = app.add_subcommand("oversize", "A plan request of BYTES bytes on the wire");
  ov->add_option("BYTES", bytes)->required();
  ov->add_option("--count", count)->capture_default_str();
  std::string victim, robot = "planar", input, seed;
  auto* sp = app.add_subcommand("spoof", "fk with a seed and warm start under another client's id");
  sp->add_option("--victim", victim)->required();
  sp->add_option("--robot", robot)->capture_default_str();
  sp->add_option("--input", input, "a,b,c actuation")->required();
  sp->add_option("--seed", seed, "x,y,z pose seed")->required();
  sp->add_option("--count", count)->capture_default_str();
  double seconds = 3.0;
  auto* ea = app.add_subcommand("eavesdrop", "A reader on another client's reply topic");
  ea->add_option("--victim", victim)->required();
  ea->add_option("--seconds", seconds)->capture_default_str();
  uint64_t job = 0;
  auto* ca = app.add_subcommand("cancel", "job_cancel of a job this participant did not start");
  ca->add_option("--job", job)->required();
  int n = 0, participants = 10;
  auto* ir = app.add_subcommand("idle-readers", "N reply readers that never ask for anything");
  ir->add_option("N", n)->required();
  ir->add_option("--participants", participants)->capture_default_str();
  ir->add_option("--seconds", seconds)->capture_default_str();
  auto* st = app.add_subcommand("stranger-type", "Announce a type with its TypeObject on contimo's topics");
  st->add_option("--seconds", seconds)->capture_default_str();
  auto* pl = app.add_subcommand("plain", "A participant without types that only discovers");
  pl->add_option("--seconds", seconds)->capture_default_str();
  double length = 0.04, timeout_s = 60, for_s = 60;
  bool big = false;
  auto* fp = app.add_subcommand("flood-plans", "N asynchronous loaded plans from one client");
  fp->add_option("N", n)->required();
  fp->add_option("--length", length, "Line length [m] (at 1 mm/s, 20 ms samples)")->capture_default_str();
  fp->add_option("--timeout-s", timeout_s, "Timeout of each plan call")->capture_default_str();
  fp->add_option("--for-s", for_s, "Report and leave after this long at the latest")->capture_default_str();
  fp->add_flag("--big", big, "5000-sample dwell plans (0.7 MB replies) instead of loaded lines");
  CLI11_PARSE(app, argc, argv);

  try {
    if (*bb) return bad_bool(c, count, where);
    if (*be) return bad_enum(c, count);
    if (*so) return seq_overflow(c);
    if (*li) return lies(c);
    if (*ov) return oversize(c, bytes, count);
    if (*sp) return spoof(c, victim, robot, parse_csv(input), parse_csv(seed), count);
    if (*ea) return eavesdrop(c, victim, seconds);
    if (*ca) return cancel(c, job);
    if (*ir) return idle_readers(c, n, participants, seconds);
    if (*st) return stranger_type(c, seconds);
    if (*pl) return plain(c, seconds);
    if (*fp) return flood_plans(c, n, length, big, for_s, timeout_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "attacker: %s\n", e.what());
    return 1;
  }
  return 1;
}
