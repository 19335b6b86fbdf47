#include "dds_service.hpp"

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
#include <spdlog/spdlog.h>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <unistd.h>

#include "contimo_idl/guarded_types.hpp"
#include "contimo_wire/instance.hpp"
#include "contimo_wire/participant.hpp"
#include "contimo_wire/qos.hpp"
#include "contimo_wire/wire.hpp"
#include "announcer.hpp"
#include "reply_router.hpp"
#include "ros2_bridge.hpp"

namespace contimo::service {
namespace {

namespace fdds = eprosima::fastdds::dds;

using wire::check_created;

}  // namespace

//! Passes the discovery of client reply readers to the router (called on Fast DDS's discovery thread).
class DiscoveryListener final : public fdds::DomainParticipantListener {
 public:
  std::atomic<ReplyRouter*> router{nullptr};

  std::atomic<Engine*> engine{nullptr};

  std::atomic<Announcer*> announcer{nullptr};

  //! The pause before answering a new participant (see on_participant_discovery). It holds only this discovery
  //! thread: requests arrive on another.
  static constexpr std::chrono::milliseconds answer_delay{3};
  //! Every byte of a participant announcement may come from a hostile peer: a flood of made-up participants must
  //! not put this thread to sleep for good. At most this many delayed answers per second; beyond, newcomers are
  //! answered at once (and the announcer still repeats the answer for them).
  static constexpr int max_delayed_per_second = 30;
  std::mutex delay_mutex;
  std::chrono::steady_clock::time_point delay_window{};
  int delayed_in_window = 0;

  bool may_delay_answer() {
    std::lock_guard<std::mutex> lock(delay_mutex);
    const auto now = std::chrono::steady_clock::now();
    if (now - delay_window >= std::chrono::seconds(1)) {
      delay_window = now;
      delayed_in_window = 0;
    }
    return delayed_in_window++ < max_delayed_per_second;
  }

  void on_participant_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (info.status == Info::DISCOVERED_PARTICIPANT) {
      // Fast DDS calls this before it answers the newcomer (PDPListener: the listener, then assignRemoteEndpoints,
      // which sends our announcement and discovery data to it). A newcomer sends its first announcement before
      // it listens (Fast DDS 2.9.1, RTPSParticipantImpl::enable), so an answer within microseconds is dropped
      // and the newcomer waits for our periodic announcement (up to 1 s) and then 70 ms more for the discovery
      // data it lost (its readers' initial acknack). Answering a few milliseconds later, when it listens, took
      // that from 9 of 20 one-shot `contimo ping` runs to none (announcer.hpp: the fallback for a slower one).
      if (may_delay_answer()) std::this_thread::sleep_for(answer_delay);
      if (Announcer* a = announcer.load()) a->participant_discovered();
      return;
    }
    if (info.status != Info::REMOVED_PARTICIPANT && info.status != Info::DROPPED_PARTICIPANT) return;
    // Left, or its lease expired (killed, frozen, unplugged): its routes and running jobs go with it.
    const auto prefix = info.info.m_guid.guidPrefix;
    if (ReplyRouter* r = router.load()) r->participant_removed(prefix);
    if (Engine* e = engine.load()) e->participant_gone(prefix);
  }

  //! Whether this daemon reads unaddressed requests (then another daemon doing so too is worth a warning).
  bool unaddressed = false;
  std::atomic<bool> warned_unaddressed{false};

  //! Another daemon reading requests in the default partition: a client that names no instance gets two answers.
  void check_unaddressed(const fdds::DomainParticipant* self, const eprosima::fastrtps::rtps::ReaderProxyData& reader) {
    if (!unaddressed || reader.topicName().to_string() != wire::request_topic) return;
    if (self && reader.guid().guidPrefix == self->guid().guidPrefix) return;  // a discovery server relays our own
    bool default_partition = reader.m_qos.m_partition.empty();
    for (const auto& name : reader.m_qos.m_partition.names()) default_partition |= name.empty();
    if (default_partition && !warned_unaddressed.exchange(true)) {
      std::ostringstream who;
      who << reader.guid().guidPrefix;
      spdlog::warn("another request reader takes unaddressed requests on this domain (participant {}): clients "
                   "that name no instance get an answer from each; start all daemons but one with "
                   "--unaddressed no",
                   who.str());
    }
  }

  void on_subscriber_discovery(fdds::DomainParticipant* self,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
    if (info.status == Info::DISCOVERED_READER) check_unaddressed(self, info.info);
    ReplyRouter* r = router.load();
    if (!r) return;
    if (info.status == Info::DISCOVERED_READER || info.status == Info::CHANGED_QOS_READER)
      r->reader_discovered(info.info.topicName().to_string(), info.info.typeName().to_string(), info.info.guid());
    else if (info.status == Info::REMOVED_READER)
      r->reader_removed(info.info.guid());
  }
};

struct DdsService::Impl final : public ReplySink, public fdds::DataReaderListener {
  DaemonConfig& config;
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::Subscriber* request_subscriber = nullptr;  // in this instance's partition (and the default one)
  fdds::Topic* request_topic = nullptr;
  fdds::Topic* status_topic = nullptr;
  fdds::DataReader* request_reader = nullptr;
  DiscoveryListener discovery;
  std::unique_ptr<ReplyRouter> router;
  std::unique_ptr<Announcer> announcer;
  std::unique_ptr<Ros2Bridge> ros2;  // --ros2 only
  fdds::DataWriter* status_writer = nullptr;
  std::unique_ptr<Engine> engine;
  std::string profile;
  Clock::time_point started = Clock::now();

  std::thread status_thread;
  std::mutex status_mutex;
  std::condition_variable status_cv;
  bool status_quit = false;
  std::atomic<uint64_t> unroutable{0};
  bool stopped = false;

  explicit Impl(DaemonConfig& c) : config(c) {
    engine = std::make_unique<Engine>(config.engine, *this);
    // Discovery callbacks only: every entity's own statuses stay with its own listener.
    wire::ParticipantOptions options{config.profile, config.domain, "contimod " + config.instance_id, &discovery,
                                     fdds::StatusMask::none()};
    options.require_security = config.require_security;
    discovery.unaddressed = config.unaddressed;
    const wire::ParticipantEntities dds = wire::create_participant(options);
    profile = dds.profile;
    participant = dds.participant;
    publisher = dds.publisher;
    subscriber = dds.subscriber;
    request_topic = dds.request_topic;
    status_topic = dds.status_topic;
    router = std::make_unique<ReplyRouter>(*participant, *publisher, dds.reply_type, config.max_clients,
                                           config.routes_per_participant);
    discovery.router.store(router.get());
    announcer = std::make_unique<Announcer>(*participant);
    discovery.announcer.store(announcer.get());
    discovery.engine.store(engine.get());
    status_writer =
        check_created(publisher->create_datawriter(status_topic, wire::status_writer_qos()), "status writer");
    // Requests addressed to this instance come through its partition; with `unaddressed`, also those of clients
    // that name none (the default partition, "" in a list). A writer matches the reader when one name matches.
    fdds::SubscriberQos sq = fdds::SUBSCRIBER_QOS_DEFAULT;
    sq.partition().push_back(wire::instance_partition(config.instance_id).c_str());
    if (config.unaddressed) sq.partition().push_back("");
    request_subscriber = check_created(participant->create_subscriber(sq), "request subscriber");
    if (config.ros2) ros2 = std::make_unique<Ros2Bridge>(*participant, *publisher, *subscriber, *engine);
  }

  void start() {
    engine->start();
    // The reader comes last: requests arrive only once the workers and the reply writer exist.
    request_reader = check_created(request_subscriber->create_datareader(request_topic, wire::request_reader_qos(), this),
                                   "request reader");
    if (ros2) ros2->start();
    status_thread = std::thread([this] { status_loop(); });
  }

  void stop() {
    if (stopped) return;
    stopped = true;
    // The request reader stays until the end: every request that arrives from here on is answered
    // shutting_down by the engine, none is dropped unread.
    publish_status(true);  // clients (and a load balancer) see it at once, not at the next period
    discovery.engine.store(nullptr);
    if (engine) engine->stop();  // queued requests are finished or answered, running jobs cancelled
    // Replies are delivered before their writers go: a reliable writer deleted with unacknowledged samples
    // drops them. Bounded: a client that never acknowledges costs at most the budget.
    if (router) router->wait_acknowledged(config.ack_budget);
    {
      std::lock_guard<std::mutex> lock(status_mutex);
      status_quit = true;
    }
    status_cv.notify_all();
    if (status_thread.joinable()) status_thread.join();
    if (participant) {
      if (request_reader) {
        request_reader->set_listener(nullptr);
        request_subscriber->delete_datareader(request_reader);
      }
      if (status_writer) publisher->delete_datawriter(status_writer);
      if (ros2) ros2->stop(config.ack_budget);
      discovery.router.store(nullptr);
      if (router) router->stop();
      discovery.announcer.store(nullptr);
      if (announcer) announcer->stop();
      participant->delete_subscriber(request_subscriber);
      participant->delete_subscriber(subscriber);
      participant->delete_publisher(publisher);
      participant->delete_topic(status_topic);
      participant->delete_topic(request_topic);
      participant->set_listener(nullptr);
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
      participant = nullptr;
    }
  }

  // ReplySink: called from the intake (listener) and worker threads concurrently, on the client's own writer.
  void send(const Route& route, contimo_msgs::Reply& reply) override {
    if (ros2 && ros2->answer(route, reply)) return;  // a ROS 2 request: its own reply topic
    eprosima::fastrtps::rtps::WriteParams params;
    params.related_sample_identity(route);
    if (!router->write(reply.client_id(), route.writer_guid().guidPrefix, reply, params))
      unroutable.fetch_add(1, std::memory_order_relaxed);
  }

  void on_data_available(fdds::DataReader* reader) override {
    contimo_msgs::Request request;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&request, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      engine->submit(std::move(request), info.sample_identity, Clock::now());
      request = contimo_msgs::Request();
    }
  }

  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    spdlog::debug("request writers matched: {} ({:+d})", s.current_count, s.current_count_change);
  }

  contimo_msgs::ServiceStatus snapshot() const {
    contimo_msgs::ServiceStatus st;
    st.instance_id(config.instance_id);
    st.version(CONTIMO_VERSION);
    st.uptime_s(std::chrono::duration<double>(Clock::now() - started).count());
    st.robots(engine->robots());
    st.workers(engine->workers());
    st.queue_capacity(static_cast<int32_t>(engine->queue_capacity()));
    st.queue_depth(static_cast<int32_t>(engine->queue_depth()));
    st.in_flight(engine->in_flight());
    st.received(engine->metrics().received_count());
    st.shutting_down(engine->stopping());
    st.ipopt_workers(engine->ipopt_workers());
    st.ipopt_restarts(engine->ipopt_restarts());
    st.jobs_running(engine->jobs_running());
    st.jobs_kept(engine->jobs_kept());
    const RouterCounters rc = router->counters();
    st.warm_cache(engine->warm_cache().size());
    st.clients(static_cast<int32_t>(rc.clients));
    st.unroutable(unroutable.load());
    st.refused_clients(rc.refused);
    st.evicted_clients(rc.evicted);
    st.spoofed(rc.spoofed);
    st.withheld(rc.withheld);
    st.malformed(idl::decode_stats().malformed.load());
    st.oversized(idl::decode_stats().oversized.load());
    st.jobs_orphaned(engine->jobs_orphaned());
    for (int op = 0; op < wire::operation_count; ++op) {
      const auto o = static_cast<contimo_msgs::Operation>(op);
      for (int c = 0; c < wire::code_count; ++c) {
        const uint64_t n = engine->metrics().count(op, c);
        if (n == 0) continue;
        contimo_msgs::OpCount oc;
        oc.op(wire::to_string(o));
        oc.status(static_cast<int32_t>(wire::all_codes[c]));
        oc.count(n);
        st.counts().push_back(oc);
      }
      const LatencySummary l = engine->metrics().latency(op);
      if (l.samples == 0) continue;
      contimo_msgs::OpLatency ol;
      ol.op(wire::to_string(o));
      ol.samples(l.samples);
      ol.p50_us(l.p50_us);
      ol.p90_us(l.p90_us);
      ol.p99_us(l.p99_us);
      ol.max_us(l.max_us);
      st.latency().push_back(ol);
    }
    return st;
  }

  void log_stats(const contimo_msgs::ServiceStatus& st) const {
    uint64_t replies = 0, errors = 0;
    for (const auto& c : st.counts()) {
      replies += c.count();
      if (c.status() >= 100) errors += c.count();
    }
    std::string lat;
    for (const auto& l : st.latency())
      lat += fmt::format(" {}_p50={:.0f}us {}_p99={:.0f}us", l.op(), l.p50_us(), l.op(), l.p99_us());
    spdlog::info("stats: received={} replied={} service_errors={} queue={}/{} in_flight={} warm_cache={} "
                 "clients={} unroutable={} refused_clients={} evicted_clients={} spoofed={} withheld={} "
                 "malformed={} oversized={} ipopt_workers={} ipopt_restarts={} jobs_running={} jobs_kept={} "
                 "jobs_orphaned={}{}",
                 st.received(), replies, errors, st.queue_depth(), st.queue_capacity(), st.in_flight(),
                 st.warm_cache(), st.clients(), st.unroutable(), st.refused_clients(), st.evicted_clients(),
                 st.spoofed(), st.withheld(), st.malformed(), st.oversized(), st.ipopt_workers(),
                 st.ipopt_restarts(), st.jobs_running(), st.jobs_kept(), st.jobs_orphaned(), lat);
  }

  //! Writes a status sample now (the status thread, and stop() at once). The writer is thread-safe.
  contimo_msgs::ServiceStatus publish_status(bool shutting_down) {
    contimo_msgs::ServiceStatus st = snapshot();
    if (shutting_down) st.shutting_down(true);
    if (!status_writer->write(&st)) spdlog::error("cannot publish the status sample");
    if (ros2) ros2->publish_status(st);
    return st;
  }

  void status_loop() {
    auto next_log = Clock::now() + config.stats_log_period;
    std::unique_lock<std::mutex> lock(status_mutex);
    for (;;) {
      lock.unlock();
      contimo_msgs::ServiceStatus st = publish_status(false);
      engine->expire_caches();  // warm starts and job results
      if (config.stats_log_period.count() > 0 && Clock::now() >= next_log) {
        log_stats(st);
        next_log += config.stats_log_period;
      }
      lock.lock();
      if (status_cv.wait_for(lock, config.status_period, [this] { return status_quit; })) break;
    }
    lock.unlock();
    log_stats(publish_status(true));  // the last value says the daemon is going away
  }
};

DdsService::DdsService(DaemonConfig config) : config_(std::move(config)) {
  if (config_.instance_id.empty()) {
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    config_.instance_id = std::string(host) + "-" + std::to_string(getpid());
  }
  if (!wire::valid_client_id(config_.instance_id))
    throw std::runtime_error("--instance-id must be 1.." + std::to_string(wire::max_id_length) +
                             " letters, digits, '.', '_' or '-' (it names a DDS partition): '" +
                             config_.instance_id + "'");
  impl_ = std::make_unique<Impl>(config_);
}

DdsService::~DdsService() { stop(); }

void DdsService::start() { impl_->start(); }

void DdsService::stop() {
  if (impl_) impl_->stop();
}

Engine& DdsService::engine() { return *impl_->engine; }

const std::string& DdsService::profile() const { return impl_->profile; }

}  // namespace contimo::service
