// contimod --ros2's interface files and types: the shipped .msg/.srv files (idl/ros2/contimo/msg, srv) and
// idl/ros2/contimo_ros2.idl describe the same members with the same types in the same order, so neither can drift
// from the other; the generated types carry ROS 2's DDS type names; the Ik_Request_ guard refuses what it must;
// and the IDL-to-IDL mapping (contimo_wire/ros2_wire.hpp) carries every member.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "contimo_idl/cdr_prescan.hpp"
#include "contimo_idl/guarded_types.hpp"
#include "contimo_ros2PubSubTypes.h"
#include "contimo_wire/ros2_wire.hpp"

namespace {

namespace fs = std::filesystem;
using Members = std::vector<std::string>;  // "float64[3] target", in order

std::string read(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in) << "cannot read " << p;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

//! A .msg (or one half of a .srv): "type name" lines, '#' comments; types exactly as written.
Members msg_members(const std::string& text) {
  Members m;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    std::istringstream words(line);
    std::string type, name, rest;
    words >> type >> name;
    EXPECT_FALSE(words >> rest) << "a constant or default value, which the IDL does not carry: " << line;
    m.push_back(type + " " + name);
  }
  return m;
}

//! An IDL member in the .msg spelling: double -> float64, boolean -> bool, T x[N] -> T[N] x, sequence<T, N> ->
//! T[<=N], sequence<T> -> T[], contimo::msg::dds_::X_ -> X.
std::string ros_type(std::string idl) {
  idl = trim(idl);
  static const std::regex nested("^contimo::msg::dds_::(\\w+)_$");
  std::smatch m;
  if (std::regex_match(idl, m, nested)) return m[1];
  if (idl == "double") return "float64";
  if (idl == "boolean") return "bool";
  return idl;
}

//! Every struct of the IDL, by its scoped name, with its members in the .msg spelling.
std::map<std::string, Members> idl_structs(const std::string& text) {
  std::string plain;  // without // comments
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) plain += line.substr(0, line.find("//")) + "\n";
  std::map<std::string, Members> out;
  static const std::regex module("module\\s+(\\w+)\\s*\\{"), strct("struct\\s+(\\w+)\\s*\\{([^}]*)\\}");
  static const std::regex seq("^sequence<\\s*([\\w:]+)\\s*(?:,\\s*(\\d+))?\\s*>\\s+(\\w+)$"),
      arr("^([\\w:]+)\\s+(\\w+)\\s*\\[(\\d+)\\]$"), one("^([\\w:]+)\\s+(\\w+)$");
  // The modules are nested contimo { msg { dds_ } } and contimo { srv { dds_ } }: a struct's scope is the last
  // "msg" or "srv" module opened before it.
  for (auto it = std::sregex_iterator(plain.begin(), plain.end(), strct); it != std::sregex_iterator(); ++it) {
    const std::string before = plain.substr(0, static_cast<std::size_t>(it->position()));
    const auto msg = before.rfind("module msg"), srv = before.rfind("module srv");
    const std::string scope = (srv != std::string::npos && (msg == std::string::npos || srv > msg)) ? "srv" : "msg";
    Members m;
    std::istringstream body((*it)[2].str());
    for (std::string decl; std::getline(body, decl, ';');) {
      decl = trim(std::regex_replace(decl, std::regex("\\s+"), " "));
      if (decl.empty()) continue;
      std::smatch d;
      if (std::regex_match(decl, d, seq))
        m.push_back(ros_type(d[1]) + (d[2].matched ? "[<=" + d[2].str() + "]" : "[]") + " " + d[3].str());
      else if (std::regex_match(decl, d, arr))
        m.push_back(ros_type(d[1]) + "[" + d[3].str() + "] " + d[2].str());
      else if (std::regex_match(decl, d, one))
        m.push_back(ros_type(d[1]) + " " + d[2].str());
      else
        ADD_FAILURE() << "an IDL member this test cannot read: " << decl;
    }
    out["contimo::" + scope + "::dds_::" + (*it)[1].str()] = m;
  }
  return out;
}

TEST(Ros2Interfaces, TheMsgAndSrvFilesAndTheIdlAgree) {
  const fs::path dir = CONTIMO_ROS2_IDL_DIR;
  std::map<std::string, Members> idl = idl_structs(read(dir / "contimo_ros2.idl"));
  ASSERT_FALSE(idl.empty());
  std::map<std::string, Members> files;
  for (const auto& e : fs::directory_iterator(dir / "contimo" / "msg"))
    files["contimo::msg::dds_::" + e.path().stem().string() + "_"] = msg_members(read(e.path()));
  for (const auto& e : fs::directory_iterator(dir / "contimo" / "srv")) {
    const std::string text = read(e.path());
    const auto split = text.find("\n---");
    ASSERT_NE(split, std::string::npos) << e.path() << " has no '---' line";
    const std::string name = "contimo::srv::dds_::" + e.path().stem().string();
    files[name + "_Request_"] = msg_members(text.substr(0, split));
    files[name + "_Response_"] = msg_members(text.substr(text.find('\n', split + 1) + 1));
  }
  for (const auto& [type, members] : files) {
    SCOPED_TRACE(type);
    ASSERT_TRUE(idl.count(type)) << "an interface file without its IDL struct";
    EXPECT_EQ(members, idl[type]);
  }
  for (const auto& [type, members] : idl) EXPECT_TRUE(files.count(type)) << type << ": an IDL struct without its file";
  // The conversion above is not vacuous: a member of every kind was read.
  const Members& req = idl["contimo::srv::dds_::Ik_Request_"];
  EXPECT_EQ(req, (Members{"string robot", "float64[3] target", "float64[<=3] seed", "bool warm_start",
                          "uint64 deadline_ns"}));
}

TEST(Ros2Interfaces, TypeNamesAreRos2sDdsNames) {
  EXPECT_STREQ(contimo::msg::dds_::ServiceStatus_PubSubType().getName(), "contimo::msg::dds_::ServiceStatus_");
  EXPECT_STREQ(contimo::srv::dds_::Ik_Request_PubSubType().getName(), "contimo::srv::dds_::Ik_Request_");
  EXPECT_STREQ(contimo::srv::dds_::Ik_Response_PubSubType().getName(), "contimo::srv::dds_::Ik_Response_");
  EXPECT_STREQ(contimo::idl::ros2_ik_request_type().get_type_name().c_str(), "contimo::srv::dds_::Ik_Request_");
}

std::vector<std::uint8_t> serialized(const contimo::srv::dds_::Ik_Request_& r) {
  contimo::srv::dds_::Ik_Request_PubSubType ts;
  eprosima::fastrtps::rtps::SerializedPayload_t p(ts.getSerializedSizeProvider(const_cast<contimo::srv::dds_::Ik_Request_*>(&r))());
  EXPECT_TRUE(ts.serialize(const_cast<contimo::srv::dds_::Ik_Request_*>(&r), &p));
  return std::vector<std::uint8_t>(p.data, p.data + p.length);
}

bool guarded_decode(const std::vector<std::uint8_t>& bytes, contimo::srv::dds_::Ik_Request_& out) {
  auto ts = contimo::idl::ros2_ik_request_type();
  eprosima::fastrtps::rtps::SerializedPayload_t p(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(p.data, bytes.data(), bytes.size());
  p.length = static_cast<std::uint32_t>(bytes.size());
  return ts.deserialize(&p, &out);
}

TEST(Ros2Interfaces, TheGuardedIkRequestDecodesValidSamplesAndRefusesForgedLengths) {
  contimo::srv::dds_::Ik_Request_ r;
  r.robot("cdr");
  r.target({0.075, 0, -0.175});
  r.seed({0.3, 0.3, 0.3});
  r.warm_start(true);
  r.deadline_ns(5000000);
  const auto bytes = serialized(r);
  contimo::srv::dds_::Ik_Request_ back;
  ASSERT_TRUE(guarded_decode(bytes, back));
  EXPECT_EQ(back, r);
  // The scan ends where the serializer ended.
  EXPECT_EQ(contimo::idl::prescan::ros2_ik_request(bytes.data(), bytes.size()), bytes.size() - 4);
  // The seed's length claims 2^28 doubles: refused before anything is allocated.
  auto forged = bytes;
  // Encapsulation (4), the robot's length (4) and "cdr\0" (4), target[3] (24, at an 8-aligned offset already).
  const std::size_t seed_length_at = 4 + 4 + 4 + 24;
  const std::uint32_t huge = 1u << 28;
  std::memcpy(forged.data() + seed_length_at, &huge, 4);
  EXPECT_FALSE(contimo::idl::prescan::ros2_ik_request(forged.data(), forged.size()).has_value());
  EXPECT_FALSE(guarded_decode(forged, back));
  // Cut short: refused.
  EXPECT_FALSE(guarded_decode(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 20), back));
  // Over the byte limit: dropped undecoded.
  contimo::srv::dds_::Ik_Request_ big;
  big.robot(std::string(contimo::idl::max_ros2_request_bytes, 'x'));
  EXPECT_FALSE(guarded_decode(serialized(big), back));
}

TEST(Ros2Interfaces, TheMappingCarriesEveryMember) {
  contimo::srv::dds_::Ik_Request_ in;
  in.robot("planar");
  in.target({0.05, 0.01, 0.17});
  in.seed({0.01, 0.0, -0.01});
  in.warm_start(true);
  in.deadline_ns(7000000);
  const contimo_msgs::Request r = contimo::wire::ros2::to_request(in, 42);
  EXPECT_EQ(r.op(), contimo_msgs::OP_IK);
  EXPECT_EQ(r.client_id(), contimo::wire::ros2::client_id);
  EXPECT_EQ(r.request_id(), 42u);
  EXPECT_EQ(r.robot(), "planar");
  EXPECT_EQ(r.model(), contimo_msgs::MODEL_CONSTANT_CURVATURE);
  EXPECT_EQ(r.input(), (std::vector<double>{0.05, 0.01, 0.17}));
  EXPECT_EQ(r.seed(), in.seed());
  EXPECT_TRUE(r.warm_start());
  EXPECT_EQ(r.deadline_ns(), 7000000u);

  contimo_msgs::Reply reply;
  reply.status(1);
  reply.message("unreachable");
  reply.robot_type(1);
  reply.pose({1, 2, 3});
  reply.actuation({4, 5, 6});
  reply.bending_angle({7, 8, 9});
  reply.bending_plane({10, 11, 12});
  reply.curvature({13, 14, 15});
  reply.passive_angles({16, 17, 18, 19, 20, 21});
  reply.jacobian({22, 23, 24, 25, 26, 27, 28, 29, 30});
  reply.iterations(31);
  reply.residual(32);
  reply.seed_source(2);
  reply.solve_time_us(33);
  const auto out = contimo::wire::ros2::to_response(reply);
  EXPECT_EQ(out.status(), 1);
  EXPECT_EQ(out.message(), "unreachable");
  EXPECT_EQ(out.robot_type(), 1);
  EXPECT_EQ(out.pose(), reply.pose());
  EXPECT_EQ(out.actuation(), reply.actuation());
  EXPECT_EQ(out.bending_angle(), reply.bending_angle());
  EXPECT_EQ(out.bending_plane(), reply.bending_plane());
  EXPECT_EQ(out.curvature(), reply.curvature());
  EXPECT_EQ(out.passive_angles(), reply.passive_angles());
  EXPECT_EQ(out.jacobian(), reply.jacobian());
  EXPECT_EQ(out.iterations(), 31);
  EXPECT_EQ(out.residual(), 32);
  EXPECT_EQ(out.seed_source(), 2);
  EXPECT_EQ(out.solve_time_us(), 33);

  contimo_msgs::ServiceStatus st;
  st.instance_id("host-1");
  st.version("0.2.0");
  st.uptime_s(3.5);
  st.robots({"cdr", "planar"});
  st.workers(2);
  st.queue_capacity(256);
  st.queue_depth(3);
  st.in_flight(1);
  st.received(99);
  contimo_msgs::OpCount c;
  c.op("ik");
  c.status(0);
  c.count(98);
  st.counts().push_back(c);
  contimo_msgs::OpLatency l;
  l.op("ik");
  l.samples(98);
  l.p50_us(10);
  l.p90_us(20);
  l.p99_us(30);
  l.max_us(40);
  st.latency().push_back(l);
  st.shutting_down(true);
  st.clients(4);
  st.malformed(5);
  st.oversized(6);
  const auto s = contimo::wire::ros2::to_status(st);
  EXPECT_EQ(s.instance_id(), "host-1");
  EXPECT_EQ(s.version(), "0.2.0");
  EXPECT_EQ(s.uptime_s(), 3.5);
  EXPECT_EQ(s.robots(), st.robots());
  EXPECT_EQ(s.workers(), 2);
  EXPECT_EQ(s.queue_capacity(), 256);
  EXPECT_EQ(s.queue_depth(), 3);
  EXPECT_EQ(s.in_flight(), 1);
  EXPECT_EQ(s.received(), 99u);
  ASSERT_EQ(s.counts().size(), 1u);
  EXPECT_EQ(s.counts()[0].op(), "ik");
  EXPECT_EQ(s.counts()[0].count(), 98u);
  ASSERT_EQ(s.latency().size(), 1u);
  EXPECT_EQ(s.latency()[0].samples(), 98u);
  EXPECT_EQ(s.latency()[0].p50_us(), 10);
  EXPECT_EQ(s.latency()[0].p90_us(), 20);
  EXPECT_EQ(s.latency()[0].p99_us(), 30);
  EXPECT_EQ(s.latency()[0].max_us(), 40);
  EXPECT_TRUE(s.shutting_down());
  EXPECT_EQ(s.clients(), 4);
  EXPECT_EQ(s.malformed(), 5u);
  EXPECT_EQ(s.oversized(), 6u);
}

}  // namespace
