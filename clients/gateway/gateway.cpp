#include "gateway.hpp"

#include <cstdlib>
#include <iostream>

#include "contimo_cli/dds_errors.hpp"
#include "requests.hpp"
// After every other header: <resolv.h>, which it includes, defines _res, a name Eigen uses.
#include <httplib.h>

namespace contimo::gateway {

using nlohmann::json;

namespace {

client::Millis millis(double s) { return client::Millis(static_cast<int64_t>(s * 1000.0)); }

Answer error(int status, const std::string& message) { return {status, json{{"error", message}}}; }

//! Equality in a time that does not depend on where the strings first differ (a token guessed byte by byte).
bool same_secret(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i % (b.empty() ? 1 : b.size())]);
  return diff == 0 && !b.empty();
}

}  // namespace

std::pair<const char*, std::string> Gateway::library_error(const httplib::Request& req, int status) const {
  if (status == 404) return {"not_found", "no such resource: " + req.method + " " + req.path};
  if (status == 413) {
    // cpp-httplib refuses a form-encoded body over 8 KiB itself, whatever --max-body says: `curl -d` sends that
    // content type unless told otherwise, so say how to send JSON.
    const bool within_max = std::strtoull(req.get_header_value("Content-Length").c_str(), nullptr, 10) <= options_.max_body;
    if (within_max && req.get_header_value("Content-Type") == "application/x-www-form-urlencoded")
      return {"oversized", "a body sent as application/x-www-form-urlencoded (curl -d's default) is limited to 8192 "
                           "bytes: send the JSON with \"Content-Type: application/json\" (limit " +
                               std::to_string(options_.max_body) + " bytes)"};
    return {"oversized", "the request body is over the limit of " + std::to_string(options_.max_body) + " bytes"};
  }
  // Requests the HTTP library refused before any handler (a malformed request line or header, a URI too long):
  // the reason phrase, not "no such resource".
  return {"malformed", "HTTP " + std::to_string(status) + ": the HTTP library refused this request (" +
                           (status == 414 ? std::string("URI too long") : status == 400 ? "malformed request" : "not served") + ")"};
}

Gateway::Gateway(GatewayOptions options)
    : options_(std::move(options)),
      client_(client::ClientOptions{options_.domain, options_.profile, ""}),
      watch_(client_),
      server_(std::make_unique<httplib::Server>()) {
  call_.timeout = millis(options_.timeout_s);
  call_.warm_start = false;  // answers as `contimo` (and --local) gives them: no daemon-side seed
  client_.on_feedback([this](const client::JobInfo& info) { jobs_.update(info); });
  routes();
}

Gateway::~Gateway() {
  stop();
  client_.on_feedback({});
}

int Gateway::bind(const std::string& host, int port) {
  const int bound = port == 0 ? server_->bind_to_any_port(host) : (server_->bind_to_port(host, port) ? port : -1);
  if (bound <= 0) throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port));
  return bound;
}

bool Gateway::serve() { return server_->listen_after_bind(); }

void Gateway::stop() {
  watch_.stop();  // first: the event streams end when they see it
  server_->stop();
}

bool Gateway::authorised(const httplib::Request& req) const {
  if (options_.token.empty()) return true;
  if (same_secret(req.get_header_value("Authorization"), "Bearer " + options_.token)) return true;
  // EventSource (the page's live stream) cannot send headers: the token may come as a query parameter there.
  return req.path == "/v1/events" && same_secret(req.get_param_value("access_token"), options_.token);
}

void Gateway::add(const char* method, const char* pattern, const char* operation, Handler h) {
  auto handler = [this, operation, h](const httplib::Request& req, httplib::Response& res) {
    const auto t0 = std::chrono::steady_clock::now();
    Answer a;
    try {
      a = (this->*h)(req);
    } catch (const BadRequest& e) {
      a = error(400, e.what());
    } catch (const json::exception& e) {  // a key of the wrong type, read by the parsers
      a = error(400, e.what());
    } catch (const std::exception& e) {
      a = error(500, e.what());
    }
    res.status = a.status;
    res.set_content(a.body.dump() + "\n", "application/json");
    metrics_.record(operation, a.status, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  };
  const std::string m = method;
  if (m == "GET") server_->Get(pattern, handler);
  else if (m == "POST") server_->Post(pattern, handler);
  else server_->Delete(pattern, handler);
}

void Gateway::routes() {
  httplib::Server& s = *server_;
  s.new_task_queue = [n = options_.threads] { return new httplib::ThreadPool(static_cast<std::size_t>(n)); };
  s.set_payload_max_length(options_.max_body);  // a longer body is answered 413 before it is read
  s.set_keep_alive_max_count(100000);
  // Headers and body go out in separate writes: with Nagle's algorithm the body waits for the client's delayed
  // ACK of the headers (40 ms on Linux), 300 times the round trip this server otherwise has.
  s.set_tcp_nodelay(true);
  // An idle keep-alive connection holds its worker this long, and SIGTERM waits for it: short.
  s.set_keep_alive_timeout(2);
  s.set_read_timeout(10, 0);
  s.set_write_timeout(10, 0);
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    const bool guarded = req.path.rfind("/v1/", 0) == 0 || req.path == "/metrics";
    if (!guarded || authorised(req)) return httplib::Server::HandlerResponse::Unhandled;
    res.status = 401;
    res.set_header("WWW-Authenticate", "Bearer");
    res.set_content(json{{"error", "this gateway needs \"Authorization: Bearer <token>\" (--token)"}}.dump() + "\n",
                    "application/json");
    metrics_.record("unauthorised", 401, 0.0);
    return httplib::Server::HandlerResponse::Handled;
  });
  s.set_error_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;  // a handler's own answer
    const auto [operation, message] = library_error(req, res.status);
    res.set_content(json{{"error", message}}.dump() + "\n", "application/json");
    metrics_.record(operation, res.status, 0.0);
  });

  add("GET", "/v1/robots", "robots", &Gateway::robots);
  add("GET", R"(/v1/robots/([A-Za-z0-9._-]+))", "describe", &Gateway::robot);
  add("POST", "/v1/ik", "ik", &Gateway::ik);
  add("POST", "/v1/fk", "fk", &Gateway::fk);
  add("POST", "/v1/plan", "plan", &Gateway::plan);
  add("POST", "/v1/jobs", "job_start", &Gateway::job_start);
  add("GET", "/v1/jobs", "job_list", &Gateway::job_list);
  add("GET", R"(/v1/jobs/(\d{1,19}))", "job_result", &Gateway::job_get);
  add("DELETE", R"(/v1/jobs/(\d{1,19}))", "job_cancel", &Gateway::job_cancel);
  add("GET", "/v1/status", "status", &Gateway::status);
  add("GET", "/healthz", "healthz", &Gateway::healthz);
  add("GET", "/readyz", "readyz", &Gateway::readyz);
  s.Get("/metrics", [this](const httplib::Request& req, httplib::Response& res) { metrics(req, res); });
  s.Get("/v1/events", [this](const httplib::Request& req, httplib::Response& res) { events(req, res); });
  if (!options_.www_dir.empty() && !s.set_mount_point("/", options_.www_dir))
    throw std::runtime_error("--www " + options_.www_dir + ": not a directory");
}

std::optional<Answer> Gateway::unavailable() const {
  if (watch_.ready()) return std::nullopt;
  const double age = watch_.last_status_age_s();
  std::string why = age < 0 ? "no status seen yet" : "its last status came " + std::to_string(static_cast<int>(age)) + " s ago";
  if (age >= 0 && age < StatusWatch::kFresh.count() / 1000.0) why = "it is shutting down";
  return error(503, "contimod is not available on DDS domain " + std::to_string(options_.domain) + " (" + why + ")");
}

std::optional<Answer> Gateway::failure(const client::Result& r, const char* op) const {
  using client::Code;
  const std::string detail = r.message.empty() ? "" : ": " + r.message;
  switch (r.code) {
    case Code::timeout:
      return error(503, "contimod did not answer within " + std::to_string(options_.timeout_s) + " s (DDS domain " +
                            std::to_string(options_.domain) + ")");
    case Code::overloaded: return error(429, "contimod is overloaded" + detail);
    case Code::deadline_exceeded: return error(504, "contimod: deadline exceeded" + detail);
    case Code::shutting_down: return error(503, "contimod is shutting down" + detail);
    case Code::internal: return error(502, "contimod: internal error" + detail);
    default: break;
  }
  if (r.code == Code::invalid_request && r.message.find(": unknown robot '") != std::string::npos)
    return error(404, cli::strip_op(r.message, op));
  return std::nullopt;
}

std::shared_ptr<const RobotDescription> Gateway::description(const std::string& robot, Answer& err) {
  const auto now = std::chrono::steady_clock::now();
  {
    std::lock_guard<std::mutex> lock(describe_mutex_);
    auto it = descriptions_.find(robot);
    // A few seconds: a robot directory reloaded by SIGHUP shows soon.
    if (it != descriptions_.end() && now - it->second.at < std::chrono::seconds(10)) return it->second.description;
  }
  const client::Result r = daemon("describe", [&] { return client_.describe(robot, call_); });
  if (auto f = failure(r, "describe")) {
    err = *f;
    return nullptr;
  }
  if (!r.ok()) {
    err = error(400, cli::strip_op(r.message, "describe"));
    return nullptr;
  }
  auto d = std::make_shared<const RobotDescription>(client::description_of(r));
  std::lock_guard<std::mutex> lock(describe_mutex_);
  if (descriptions_.size() > 64) descriptions_.clear();  // robot names come from requests: bounded
  descriptions_[robot] = Cached{d, now};
  return d;
}

}  // namespace contimo::gateway
