#include "protocol.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <nlohmann/json.hpp>

namespace contimo::pool::protocol {
namespace {

using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
Vec3 vec(const json& j) { return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()); }
json mat(const Mat3& m) {
  json a = json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a.push_back(m(r, c));
  return a;
}
Mat3 mat(const json& j) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = j.at(static_cast<std::size_t>(3 * r + c)).get<double>();
  return m;
}
json warm(const WarmStart& w) { return {{"x", w.x}, {"zl", w.z_lower}, {"zu", w.z_upper}, {"lambda", w.lambda}}; }
WarmStart warm(const json& j) {
  WarmStart w;
  if (j.is_null()) return w;
  j.at("x").get_to(w.x);
  j.at("zl").get_to(w.z_lower);
  j.at("zu").get_to(w.z_upper);
  j.at("lambda").get_to(w.lambda);
  return w;
}

}  // namespace

std::string encode_request(const std::string& robot, const ConstrainedIkRequest& r, const std::string& fault) {
  const ConstrainedOptions& o = r.options;
  json j = {{"robot", robot},
            {"target", vec(r.target)},
            {"seed", r.seed ? vec(*r.seed) : json()},
            {"policy", r.policy == ConstrainedPolicy::always ? "always" : "fallback"},
            {"options",
             {{"tolerance", o.tolerance}, {"seed_weight", o.seed_weight}, {"interference", o.interference},
              {"min_singularity", o.min_singularity}, {"max_iterations", o.max_iterations}}},
            {"warm", r.warm_start.empty() ? json() : warm(r.warm_start)}};
  if (!fault.empty()) j["fault"] = fault;
  return j.dump();
}

ConstrainedIkRequest decode_request(const std::string& body, std::string& robot, std::string& fault) {
  const json j = json::parse(body);
  ConstrainedIkRequest r;
  robot = j.at("robot").get<std::string>();
  fault = j.value("fault", "");
  r.target = vec(j.at("target"));
  if (!j.at("seed").is_null()) r.seed = vec(j.at("seed"));
  r.policy = j.at("policy").get<std::string>() == "always" ? ConstrainedPolicy::always : ConstrainedPolicy::fallback;
  const json& o = j.at("options");
  r.options.tolerance = o.at("tolerance").get<double>();
  r.options.seed_weight = o.at("seed_weight").get<double>();
  r.options.interference = o.at("interference").get<bool>();
  r.options.min_singularity = o.at("min_singularity").get<double>();
  r.options.max_iterations = o.at("max_iterations").get<int>();
  r.warm_start = warm(j.at("warm"));
  return r;
}

std::string encode_result(const ConstrainedIkResult& r, double solve_time_us) {
  const Solution& s = r.solution;
  json active = json::array();
  for (const ActiveConstraint& a : r.active) active.push_back({{"name", a.name}, {"value", a.value}, {"bound", a.bound}});
  json j = {{"status", static_cast<int>(s.status)},
            {"message", s.message},
            {"robot", static_cast<int>(s.robot)},
            {"pose", vec(s.pose)},
            {"actuation", vec(s.actuation)},
            {"bending_angle", vec(s.bending_angle)},
            {"bending_plane", vec(s.bending_plane)},
            {"curvature", vec(s.curvature)},
            {"passive_angles", s.passive_angles},
            {"jacobian", mat(s.jacobian)},
            {"a", mat(s.a)},
            {"b", mat(s.b)},
            {"singularity",
             {s.singularity.inverse_condition_a, s.singularity.min_b, s.singularity.det_a_sign, s.singularity.det_b_sign,
              s.singularity.near_singular}},
            {"roots_per_chain", s.roots_per_chain},
            {"iterations", s.iterations},
            {"residual", s.residual},
            {"seed_source", static_cast<int>(s.seed_source)},
            {"distance", r.distance},
            {"max_violation", r.max_violation},
            {"active", active},
            {"ipopt", r.ipopt ? json{{"status", r.ipopt->status}, {"status_name", r.ipopt->status_name},
                                     {"iterations", r.ipopt->iterations}, {"warm_started", r.ipopt->warm_started}}
                              : json()},
            {"warm", r.warm_start.empty() ? json() : warm(r.warm_start)},
            {"solve_time_us", solve_time_us}};
  return j.dump();
}

ConstrainedIkResult decode_result(const std::string& body, double& solve_time_us) {
  const json j = json::parse(body);
  ConstrainedIkResult r;
  Solution& s = r.solution;
  s.status = static_cast<Status>(j.at("status").get<int>());
  s.message = j.at("message").get<std::string>();
  s.robot = static_cast<RobotType>(j.at("robot").get<int>());
  s.pose = vec(j.at("pose"));
  s.actuation = vec(j.at("actuation"));
  s.bending_angle = vec(j.at("bending_angle"));
  s.bending_plane = vec(j.at("bending_plane"));
  s.curvature = vec(j.at("curvature"));
  j.at("passive_angles").get_to(s.passive_angles);
  s.jacobian = mat(j.at("jacobian"));
  s.a = mat(j.at("a"));
  s.b = mat(j.at("b"));
  const json& g = j.at("singularity");
  s.singularity = {g.at(0).get<double>(), g.at(1).get<double>(), g.at(2).get<int>(), g.at(3).get<int>(), g.at(4).get<bool>()};
  j.at("roots_per_chain").get_to(s.roots_per_chain);
  s.iterations = j.at("iterations").get<int>();
  s.residual = j.at("residual").get<double>();
  s.seed_source = static_cast<SeedSource>(j.at("seed_source").get<int>());
  r.distance = j.at("distance").get<double>();
  r.max_violation = j.at("max_violation").get<double>();
  for (const json& a : j.at("active"))
    r.active.push_back({a.at("name").get<std::string>(), a.at("value").get<double>(), a.at("bound").get<double>()});
  if (const json& ip = j.at("ipopt"); !ip.is_null())
    r.ipopt = IpoptDetails{ip.at("status").get<int>(), ip.at("status_name").get<std::string>(),
                           ip.at("iterations").get<int>(), ip.value("warm_started", false)};
  r.warm_start = warm(j.at("warm"));
  solve_time_us = j.at("solve_time_us").get<double>();
  return r;
}

std::string encode_ready() { return R"({"ready":true})"; }
bool is_ready(const std::string& body) { return body == encode_ready(); }

bool write_frame(int fd, const std::string& body) {
  std::string frame(4, '\0');
  const auto n = static_cast<std::uint32_t>(body.size());
  for (int k = 0; k < 4; ++k) frame[static_cast<std::size_t>(k)] = static_cast<char>((n >> (8 * k)) & 0xff);
  frame += body;
  std::size_t sent = 0;
  while (sent < frame.size()) {
    // send() with MSG_NOSIGNAL on sockets: a dead peer must not kill the daemon with SIGPIPE; write() otherwise.
    ssize_t k = ::send(fd, frame.data() + sent, frame.size() - sent, MSG_NOSIGNAL);
    if (k < 0 && errno == ENOTSOCK) k = ::write(fd, frame.data() + sent, frame.size() - sent);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    sent += static_cast<std::size_t>(k);
  }
  return true;
}

namespace {

// Reads exactly n bytes (never oversized).
Read read_exact(int fd, char* buf, std::size_t n, std::optional<std::chrono::steady_clock::time_point> deadline) {
  std::size_t got = 0;
  while (got < n) {
    int timeout = -1;
    if (deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return Read::timed_out;
      timeout = static_cast<int>(std::min<long long>(left.count() + 1, 1 << 30));
    }
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, timeout);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return Read::closed;
    if (r == 0) continue;  // re-check the deadline
    const ssize_t k = ::read(fd, buf + got, n - got);
    if (k < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (k <= 0) return Read::closed;
    got += static_cast<std::size_t>(k);
  }
  return Read::frame;
}

}  // namespace

Read read_frame(int fd, std::string& body, std::optional<std::chrono::steady_clock::time_point> deadline) {
  unsigned char len[4];
  if (Read r = read_exact(fd, reinterpret_cast<char*>(len), 4, deadline); r != Read::frame) return r;
  const std::size_t n = len[0] | (len[1] << 8) | (len[2] << 16) | (static_cast<std::size_t>(len[3]) << 24);
  if (n > kMaxFrame) return Read::oversized;
  body.assign(n, '\0');
  return n ? read_exact(fd, body.data(), n, deadline) : Read::frame;
}

}  // namespace contimo::pool::protocol
