#pragma once
//! contimo-gateway: one DDS client of contimod (the client library) behind an HTTP server (cpp-httplib). The
//! HTTP API answers with the JSON `contimo --json` prints (contimo_cli/json_output.hpp); /metrics is Prometheus
//! text; /v1/events streams the live status to the page (www/) as server-sent events.

#include <chrono>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "contimo/robot_description.hpp"
#include "contimo_client/client.hpp"
#include "job_table.hpp"
#include "metrics.hpp"
#include "status_watch.hpp"

namespace httplib {
class Server;
struct Request;
struct Response;
}  // namespace httplib

namespace contimo::gateway {

struct GatewayOptions {
  int domain = 0;
  std::string profile;               //!< Fast DDS XML profile; empty: the loopback profile
  std::string token;                 //!< non-empty: /v1 and /metrics need "Authorization: Bearer <token>"
  std::size_t max_body = 256 * 1024;  //!< request bodies over this are answered 413
  double timeout_s = 5.0;            //!< per call to the daemon (jobs' results may be large)
  std::string www_dir;               //!< the page's files; empty: no page
  int threads = 64;                  //!< HTTP worker threads (each open event stream holds one)
};

//! An HTTP answer: status code and JSON body.
struct Answer {
  int status = 200;
  nlohmann::json body;
};

class Gateway {
 public:
  explicit Gateway(GatewayOptions options);  //!< joins the DDS domain; throws std::runtime_error
  ~Gateway();
  Gateway(const Gateway&) = delete;
  Gateway& operator=(const Gateway&) = delete;

  //! Binds `host:port` (port 0: any free port); returns the port bound. Throws std::runtime_error.
  int bind(const std::string& host, int port);
  //! Serves until stop(); returns false if the server failed.
  bool serve();
  //! From any thread (the signal thread): ends serve() and the event streams.
  void stop();

 private:
  using Handler = Answer (Gateway::*)(const httplib::Request&);
  void routes();
  void add(const char* method, const char* pattern, const char* operation, Handler h);
  bool authorised(const httplib::Request& req) const;
  //! The metrics operation and the message of a status the HTTP library set itself (no handler ran).
  std::pair<const char*, std::string> library_error(const httplib::Request& req, int status) const;

  // api_solve.cpp
  Answer robots(const httplib::Request&);
  Answer robot(const httplib::Request&);
  Answer ik(const httplib::Request&);
  Answer fk(const httplib::Request&);
  Answer plan(const httplib::Request&);
  // api_jobs.cpp
  Answer job_start(const httplib::Request&);
  Answer job_list(const httplib::Request&);
  Answer job_get(const httplib::Request&);
  Answer job_cancel(const httplib::Request&);
  // api_live.cpp
  Answer status(const httplib::Request&);
  Answer healthz(const httplib::Request&);
  Answer readyz(const httplib::Request&);
  void metrics(const httplib::Request&, httplib::Response&);
  void events(const httplib::Request&, httplib::Response&);
  nlohmann::json live_json() const;

  //! 503 when no daemon publishes its status (the daemon is down or not yet discovered), else nullopt.
  std::optional<Answer> unavailable() const;
  //! The HTTP answer of a service status (overloaded, timeout, ...) or an unknown robot; nullopt otherwise.
  std::optional<Answer> failure(const client::Result& r, const char* op) const;
  //! The robot's description (cached for a few seconds: ik and fk answers need its motors for the backlash
  //! estimate, as `contimo --json` adds it); an error answer when unknown or the daemon fails.
  std::shared_ptr<const RobotDescription> description(const std::string& robot, Answer& error);
  Answer solution_answer(const std::string& robot, const char* command, const client::Result& r);
  //! `call()` (one call of client_), timed into the daemon-call histogram of `operation`.
  template <class Call>
  client::Result daemon(const char* operation, Call&& call) {
    const auto t0 = std::chrono::steady_clock::now();
    client::Result r = call();
    metrics_.record_daemon_call(operation, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return r;
  }

  GatewayOptions options_;
  client::Client client_;
  client::CallOptions call_;
  StatusWatch watch_;
  Metrics metrics_;
  JobTable jobs_;
  std::unique_ptr<httplib::Server> server_;
  std::mutex describe_mutex_;
  struct Cached {
    std::shared_ptr<const RobotDescription> description;  // shared, not copied, on every ik and fk
    std::chrono::steady_clock::time_point at;
  };
  std::map<std::string, Cached> descriptions_;
};

}  // namespace contimo::gateway
