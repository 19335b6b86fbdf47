// contimo-gateway end to end: a real contimod and a real gateway (child processes) on a feature domain, every
// endpoint and every error path over HTTP, answers compared with `contimo --local --json`, /metrics checked by
// promtool, the event stream read, and SIGTERM ending the gateway with 0.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "support/daemon.hpp"
// After the headers that include Eigen: httplib.h brings <resolv.h>, whose _res macro breaks Eigen.
#include "gateway_process.hpp"

namespace {

using contimo::test_support::CommandOutput;
using contimo::test_support::Daemon;
using contimo::test_support::Gateway;
using nlohmann::json;

json local(const std::string& args) {
  const CommandOutput out = contimo::test_support::run_command(std::string(CONTIMO_CLI_PATH) + " --local --json " + args);
  return json::parse(out.out);
}

//! Without the one key that is measured, not computed.
json timeless(json j) {
  j.erase("solve_time_us");
  return j;
}

json body_of(const httplib::Result& r) {
  if (!r) return json();
  return json::parse(r->body, nullptr, false);
}

class GatewayE2E : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    domain_ = contimo::test_support::feature_domain();
    daemon_ = std::make_unique<Daemon>(domain_);
    ASSERT_TRUE(daemon_->answers());
    gateway_ = std::make_unique<Gateway>(domain_, "main", std::vector<std::string>{"--max-body 16384"});
    ASSERT_GT(gateway_->port(), 0) << gateway_->output();
    ASSERT_TRUE(gateway_->ready());
  }
  static void TearDownTestSuite() {
    gateway_.reset();
    daemon_.reset();
  }
  void SetUp() override { http_ = gateway_->http(); }

  httplib::Result post(const std::string& path, const json& body) {
    return http_->Post(path.c_str(), body.dump(), "application/json");
  }
  //! GET /v1/jobs/ID until the job is neither queued nor running (bounded: 30 s), its last answer.
  json until_finished(const std::string& id) {
    json done;
    for (int i = 0; i < 300; ++i) {
      done = body_of(http_->Get(("/v1/jobs/" + id).c_str()));
      if (done.value("state", "") != "running" && done.value("state", "") != "queued") break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return done;
  }

  static int domain_;
  static std::unique_ptr<Daemon> daemon_;
  static std::unique_ptr<Gateway> gateway_;
  std::unique_ptr<httplib::Client> http_;
};
int GatewayE2E::domain_ = 0;
std::unique_ptr<Daemon> GatewayE2E::daemon_;
std::unique_ptr<Gateway> GatewayE2E::gateway_;

TEST_F(GatewayE2E, HealthAndReadiness) {
  auto h = http_->Get("/healthz");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->status, 200);
  auto r = http_->Get("/readyz");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(body_of(r)["daemons"], 1);
}

TEST_F(GatewayE2E, RobotsListAndDescribeAsTheCliPrintsThem) {
  auto r = http_->Get("/v1/robots");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const json names = body_of(r)["robots"];
  EXPECT_NE(std::find(names.begin(), names.end(), "cdr"), names.end()) << names;
  EXPECT_NE(std::find(names.begin(), names.end(), "planar"), names.end()) << names;
  auto d = http_->Get("/v1/robots/planar");
  ASSERT_TRUE(d);
  ASSERT_EQ(d->status, 200);
  const CommandOutput cli = contimo::test_support::run_command(std::string(CONTIMO_CLI_PATH) + " --domain " +
                                                               std::to_string(domain_) + " --json describe --robot planar");
  ASSERT_EQ(cli.status, 0);
  EXPECT_EQ(body_of(d), json::parse(cli.out));
  auto unknown = http_->Get("/v1/robots/nosuch");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_NE(body_of(unknown)["error"].get<std::string>().find("unknown robot 'nosuch'"), std::string::npos) << unknown->body;
}

TEST_F(GatewayE2E, IkAndFkAnswerWhatContimoLocalPrints) {
  struct Case {
    const char* path;
    json body;
    std::string cli;
  };
  const Case cases[] = {
      {"/v1/ik", {{"robot", "cdr"}, {"position", {0.075, 0, -0.175}}}, "ik --robot cdr --position 0.075,0,-0.175"},
      {"/v1/ik", {{"robot", "planar"}, {"pose", {0.05, 0, 0.1745}}}, "ik --robot planar --pose 0.05,0,0.1745"},
      {"/v1/fk", {{"robot", "cdr"}, {"actuation", {0.19, 0.49, 0.49}}}, "fk --robot cdr --actuation 0.19,0.49,0.49"},
      {"/v1/fk", {{"robot", "planar"}, {"curvature", {8.1, 3.4, 1.1}}}, "fk --robot planar --curvature 8.1,3.4,1.1"},
      {"/v1/ik", {{"robot", "cdr"}, {"position", {0.075, 0, -0.175}}, {"seed", {0.3, 0.3, 0.3}}},
       "ik --robot cdr --position 0.075,0,-0.175 --seed 0.3,0.3,0.3"},
      // A refusal is an answer too: 200 with the CLI's status and message.
      {"/v1/ik", {{"robot", "cdr"}, {"position", {1, 0, -0.175}}}, "ik --robot cdr --position 1,0,-0.175"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.cli);
    auto r = post(c.path, c.body);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200) << r->body;
    EXPECT_EQ(timeless(body_of(r)), timeless(local(c.cli)));
  }
  EXPECT_EQ(body_of(post("/v1/ik", cases[5].body))["status"], "unreachable");
}

TEST_F(GatewayE2E, PlanAnswersWhatContimoLocalPrints) {
  const json spec = {{"v_max", 0.05}, {"a_max", 0.25}, {"linking", "continuous"},
                     {"segments", {{{"circle", {{"centre", {0, 0}}, {"radius", 0.05}, {"third", 0}}}}}}};
  const std::string file = "/tmp/contimo-gateway-test-" + std::to_string(getpid()) + "-spec.json";
  std::ofstream(file) << spec.dump();
  auto r = post("/v1/plan", {{"robot", "planar"}, {"spec", spec}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  const json want = local("plan --robot planar --spec " + file);
  std::remove(file.c_str());
  EXPECT_EQ(body_of(r), want);
  EXPECT_GT(body_of(r)["samples"].size(), 100u);
  // The spec as JSON text works too; a refused plan says where and why.
  auto refused = post("/v1/plan", {{"robot", "planar"},
                                   {"spec", json{{"v_max", 0.05}, {"a_max", 0.25},
                                                 {"segments", {{{"line", {{"from", {0, 0, -0.5}}, {"to", {-0.09, 0, -0.5}}}}}}}}.dump()}});
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 200);
  EXPECT_EQ(body_of(refused)["status"], "singular") << refused->body;
  EXPECT_TRUE(body_of(refused).contains("failure"));
}

TEST_F(GatewayE2E, BadRequestsAreAnsweredWithAMessage) {
  struct Case {
    const char* path;
    std::string body;
    int status;
    const char* says;
  };
  const Case cases[] = {
      {"/v1/ik", "{not json", 400, "not JSON"},
      {"/v1/ik", "[1, 2, 3]", 400, "must be a JSON object"},
      {"/v1/ik", R"({"position": [0, 0, -0.2]})", 400, "robot:"},
      {"/v1/ik", R"({"robot": "cdr"})", 400, "exactly one of \"position\" and \"pose\""},
      {"/v1/ik", R"({"robot": "cdr", "position": [0, "x", -0.2]})", 400, "position[1]: not a number"},
      {"/v1/ik", R"({"robot": "cdr", "position": [0, 0]})", 400, "an array of 3 numbers"},
      {"/v1/ik", R"({"robot": "nosuch", "position": [0, 0, -0.2]})", 404, "unknown robot 'nosuch'"},
      {"/v1/fk", R"({"robot": "cdr", "curvature": [1, 2, 3]})", 400, "invalid_request"},
      {"/v1/plan", R"({"robot": "cdr"})", 400, "spec: missing"},
      {"/v1/plan", R"({"robot": "cdr", "spec": {"v_max": 0.1}})", 400, "spec:"},
      {"/v1/jobs", R"({"robot": "cdr", "kind": "dance"})", 400, "kind:"},
      {"/v1/jobs", R"({"robot": "cdr", "resolution": "fine"})", 400, "resolution: not a number"},
      {"/v1/jobs", R"({"robot": "planar", "kind": "backlash", "goal": {"resolution": -1}})", 400, "resolution"},
      {"/v1/jobs", R"({"robot": "planar", "kind": "design", "goal": {"sweeps": []}})", 400, "sweeps"},
      {"/v1/jobs", R"({"robot": "planar", "kind": "design", "goal": {"sweeps": [{"name": "beta", "from": 1, "to": 2, "step": 1}]}})", 400, "unknown design parameter 'beta'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.path) + " " + c.body);
    auto r = http_->Post(c.path, c.body, "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, c.status) << r->body;
    const json b = body_of(r);
    ASSERT_TRUE(b.is_object()) << r->body;
    const std::string text = b.contains("error") ? b["error"].get<std::string>() : b.dump();
    EXPECT_NE(text.find(c.says), std::string::npos) << r->body;
  }
  // Over --max-body (16384 here): 413 before the body is read, with a message.
  auto big = http_->Post("/v1/ik", std::string(20000, ' '), "application/json");
  ASSERT_TRUE(big);
  EXPECT_EQ(big->status, 413);
  EXPECT_NE(body_of(big)["error"].get<std::string>().find("over the limit of 16384 bytes"), std::string::npos) << big->body;
  // A form-encoded body over 8 KiB (curl -d's default type) is refused by the HTTP library itself, even within
  // --max-body: the message says how to send JSON instead. 
  auto form = http_->Post("/v1/ik", std::string(2048, 'x') + "=" + std::string(8192, 'y'), "application/x-www-form-urlencoded");
  ASSERT_TRUE(form);
  EXPECT_EQ(form->status, 413);
  EXPECT_NE(body_of(form)["error"].get<std::string>().find("Content-Type: application/json"), std::string::npos) << form->body;
  auto none = http_->Get("/v1/nothing");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 404);
  EXPECT_TRUE(body_of(none).contains("error"));
  auto job = http_->Get("/v1/jobs/987654321");
  ASSERT_TRUE(job);
  EXPECT_EQ(job->status, 404) << job->body;
  EXPECT_NE(job->body.find("unknown or expired job id"), std::string::npos);
  // The daemon is still there and well.
  EXPECT_TRUE(daemon_->running());
  EXPECT_EQ(post("/v1/ik", {{"robot", "cdr"}, {"position", {0.075, 0, -0.175}}})->status, 200);
}

// A design study over HTTP: one daemon job, its designs and optimum as `contimo --local design --json` has them.
TEST_F(GatewayE2E, DesignJobCompletesWithTheLocalStudy) {
  auto start = post("/v1/jobs", {{"robot", "planar"}, {"kind", "design"},
                                 {"goal", {{"sweeps", {{{"name", "r_base"}, {"from", 0.25}, {"to", 0.30}, {"step", 0.025}}}}}}});
  ASSERT_TRUE(start);
  ASSERT_EQ(start->status, 202) << start->body;
  EXPECT_EQ(body_of(start)["kind"], "design");
  const std::string id = body_of(start)["job_id"];
  const json done = until_finished(id);
  ASSERT_EQ(done["state"], "completed") << done;
  const json want = local("design --robot planar --sweep r_base=0.25:0.30:0.025");
  ASSERT_TRUE(done.contains("result")) << done;
  EXPECT_EQ(done["result"]["designs"], want["designs"]);
  EXPECT_EQ(done["result"]["optimum"], want["optimum"]);
  EXPECT_EQ(done["result"]["designs"].size(), 3u);
}

TEST_F(GatewayE2E, WorkspaceJobCompletesAndAnotherIsCancelled) {
  auto start = post("/v1/jobs", {{"robot", "planar"}, {"resolution", 0.004}});
  ASSERT_TRUE(start);
  ASSERT_EQ(start->status, 202) << start->body;
  const std::string id = body_of(start)["job_id"];  // a decimal string (64-bit ids)
  const json done = until_finished(id);
  ASSERT_EQ(done["state"], "completed") << done;
  EXPECT_DOUBLE_EQ(done["progress"].get<double>(), 1.0);
  json want = local("workspace --robot planar --resolution 0.004");
  json got = done["result"];
  for (json* j : {&want, &got}) j->erase("elapsed_s");
  EXPECT_EQ(got, want);
  auto svg = http_->Get(("/v1/jobs/" + id + "?svg=1").c_str());
  ASSERT_TRUE(svg);
  EXPECT_NE(body_of(svg).value("svg", "").find("<svg"), std::string::npos);

  // A fine CDR grid (near the daemon's cell limit) takes many seconds: cancelled at once.
  auto slow = post("/v1/jobs", {{"robot", "cdr"}, {"resolution", 0.0045}});
  ASSERT_TRUE(slow);
  ASSERT_EQ(slow->status, 202) << slow->body;
  const std::string path = "/v1/jobs/" + body_of(slow)["job_id"].get<std::string>();
  auto cancel = http_->Delete(path.c_str());
  ASSERT_TRUE(cancel);
  EXPECT_EQ(cancel->status, 200) << cancel->body;
  EXPECT_EQ(body_of(cancel)["cancel_requested"], true);
  json state;
  for (int i = 0; i < 100; ++i) {
    state = body_of(http_->Get(path.c_str()));
    if (state.value("state", "") == "cancelled") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(state["state"], "cancelled") << state;
  const json list = body_of(http_->Get("/v1/jobs"))["jobs"];
  ASSERT_GE(list.size(), 2u);
  EXPECT_EQ(list[0]["state"], "cancelled");  // newest first
  EXPECT_EQ(list[1]["state"], "completed");
}

TEST_F(GatewayE2E, StatusCarriesTheLogLineFields) {
  json d;
  for (int i = 0; i < 30; ++i) {  // the gateway's reply route is in a status of the next second
    auto r = http_->Get("/v1/status");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200);
    d = body_of(r)["daemons"];
    ASSERT_EQ(d.size(), 1u) << r->body;
    if (d[0].value("clients", 0) >= 1) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (const char* key : {"instance_id", "workers", "queue_depth", "in_flight", "warm_cache", "clients", "unroutable",
                          "ipopt_workers", "counts", "latency_us"})
    EXPECT_TRUE(d[0].contains(key)) << key;
  EXPECT_GE(d[0]["clients"].get<int>(), 1);  // the gateway itself
}

TEST_F(GatewayE2E, MetricsPassPromtoolAndCount) {
  ASSERT_EQ(post("/v1/ik", {{"robot", "cdr"}, {"position", {0.075, 0, -0.175}}})->status, 200);
  http_->Post("/v1/ik", "{", "application/json");
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));  // a status after the ik
  auto r = http_->Get("/metrics");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const std::string& m = r->body;
  EXPECT_NE(m.find("contimo_gateway_http_requests_total{operation=\"ik\",code=\"200\"}"), std::string::npos);
  EXPECT_NE(m.find("contimo_gateway_http_requests_total{operation=\"ik\",code=\"400\"}"), std::string::npos);
  EXPECT_NE(m.find("contimo_gateway_http_request_duration_seconds_bucket{operation=\"ik\",le=\"+Inf\"}"), std::string::npos);
  EXPECT_NE(m.find("contimo_daemon_replies_total{instance="), std::string::npos);
  EXPECT_NE(m.find("contimo_daemon_warm_cache_entries{instance="), std::string::npos);
  EXPECT_NE(m.find("contimo_daemon_up{instance="), std::string::npos);
  const char* promtool = "/usr/bin/promtool";
  if (access(promtool, X_OK) != 0) GTEST_SKIP() << "promtool (Debian's prometheus package) is not installed";
  const std::string file = "/tmp/contimo-gateway-test-" + std::to_string(getpid()) + ".prom";
  std::ofstream(file) << m;
  const CommandOutput check = contimo::test_support::run_command(std::string(promtool) + " check metrics < " + file + " 2>&1");
  std::remove(file.c_str());
  EXPECT_EQ(check.status, 0) << check.out;
}

TEST_F(GatewayE2E, EventStreamPushesTheLiveStatusEverySecond) {
  httplib::Client c("127.0.0.1", gateway_->port());
  std::vector<json> events;
  std::string buffer;
  const auto t0 = std::chrono::steady_clock::now();
  c.set_read_timeout(5, 0);
  c.Get("/v1/events", [&](const char* data, size_t n) {
    buffer.append(data, n);
    for (auto end = buffer.find("\n\n"); end != std::string::npos; end = buffer.find("\n\n")) {
      const std::string event = buffer.substr(0, end);
      buffer.erase(0, end + 2);
      if (event.rfind("data: ", 0) == 0) events.push_back(json::parse(event.substr(6)));
    }
    return events.size() < 3;  // false ends the stream
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(events.size(), 3u) << buffer;
  EXPECT_LT(seconds, 3.5);  // the first at once, then one a second
  EXPECT_EQ(events.back()["ready"], true);
  EXPECT_EQ(events.back()["daemons"].size(), 1u);
  EXPECT_TRUE(events.back()["daemons"][0].contains("queue_depth"));
  EXPECT_TRUE(events.back().contains("jobs"));
}

TEST_F(GatewayE2E, TokenIsRequiredWhenGiven) {
  Gateway guarded(domain_, "token", {}, "CONTIMO_GATEWAY_TOKEN=s3cret");
  ASSERT_GT(guarded.port(), 0) << guarded.output();
  ASSERT_TRUE(guarded.ready());  // /readyz needs no token
  auto c = guarded.http();
  auto none = c->Get("/v1/robots");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 401);
  EXPECT_NE(body_of(none)["error"].get<std::string>().find("Bearer"), std::string::npos);
  auto wrong = c->Get("/metrics", {{"Authorization", "Bearer nope"}});
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 401);
  auto right = c->Get("/v1/robots", {{"Authorization", "Bearer s3cret"}});
  ASSERT_TRUE(right);
  EXPECT_EQ(right->status, 200);
  EXPECT_EQ(c->Get("/healthz")->status, 200);
  // The page's event stream (a browser's EventSource sends no headers) takes the token as a query parameter.
  EXPECT_EQ(c->Get("/v1/events")->status, 401);
  EXPECT_EQ(c->Get("/v1/events?access_token=nope")->status, 401);
  std::string first;
  httplib::Client stream("127.0.0.1", guarded.port());
  stream.Get("/v1/events?access_token=s3cret", [&](const char* data, size_t n) {
    first.append(data, n);
    return first.find("\n\n") == std::string::npos;  // one event, then close
  });
  EXPECT_EQ(first.rfind("data: {", 0), 0u) << first;
  // SIGTERM: the gateway stops serving, leaves DDS and exits 0.
  guarded.process().signal(SIGTERM);
  EXPECT_EQ(guarded.process().wait(std::chrono::milliseconds(5000)), 0);
}

TEST(GatewayWithoutDaemon, AnswersServiceUnavailableWithAMessage) {
  // A domain no test starts a daemon on (support/daemon.hpp).
  const int empty = contimo::test_support::empty_domain();
  Gateway g(empty, "down", {"--timeout 0.5"});
  ASSERT_GT(g.port(), 0) << g.output();
  auto c = g.http();
  EXPECT_EQ(c->Get("/healthz")->status, 200);  // the process is alive...
  auto ready = c->Get("/readyz");
  ASSERT_TRUE(ready);
  EXPECT_EQ(ready->status, 503);  // ...but not ready
  auto ik = c->Post("/v1/ik", R"({"robot": "cdr", "position": [0.075, 0, -0.175]})", "application/json");
  ASSERT_TRUE(ik);
  EXPECT_EQ(ik->status, 503);
  EXPECT_NE(body_of(ik)["error"].get<std::string>().find("contimod is not available on DDS domain " + std::to_string(empty)),
            std::string::npos) << ik->body;
  EXPECT_EQ(c->Get("/v1/status")->status, 503);
  auto metrics = c->Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_EQ(metrics->status, 200);  // metrics still answer: the gateway's own counters
  g.process().signal(SIGTERM);
  EXPECT_EQ(g.process().wait(std::chrono::milliseconds(5000)), 0);
}

TEST(GatewayWithoutDaemon, ADaemonThatStopsIsSeenAsDown) {
  const int domain = contimo::test_support::feature_domain();
  auto daemon = std::make_unique<Daemon>(domain);
  ASSERT_TRUE(daemon->answers());
  Gateway g(domain, "stops", {"--timeout 1"});
  ASSERT_GT(g.port(), 0) << g.output();
  ASSERT_TRUE(g.ready());
  ASSERT_EQ(daemon->stop().status, 0);
  auto c = g.http();
  int status = 0;
  for (int i = 0; i < 60 && status != 503; ++i) {
    status = c->Post("/v1/ik", R"({"robot": "cdr", "position": [0.075, 0, -0.175]})", "application/json")->status;
    if (status != 503) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(status, 503);
  EXPECT_EQ(c->Get("/readyz")->status, 503);
}

}  // namespace
