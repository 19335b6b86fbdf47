#pragma once
// What the Cyclone DDS interop tests share: contimo-cyclone and `contimo --local --json` command lines, and the
// comparison of their JSON answers. Needs CYCLONE_CLIENT_PATH, CONTIMO_CLI_PATH (tests/interop/CMakeLists.txt).
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/daemon.hpp"

namespace contimo::test_support::interop {

using nlohmann::json;

inline std::string cyclone(int domain, const std::string& args) {
  return std::string(CYCLONE_CLIENT_PATH) + " --domain " + std::to_string(domain) + " --timeout 10 " + args;
}
inline std::string local(const std::string& args) { return std::string(CONTIMO_CLI_PATH) + " --local --json " + args; }

inline json parse(const CommandOutput& o) {
  json j = json::parse(o.out, nullptr, /*allow_exceptions=*/false);
  EXPECT_FALSE(j.is_discarded()) << "not JSON: " << o.out;
  return j;
}

// Every member the Cyclone client printed equals the local answer's member of that name (numbers as doubles,
// exactly: both sides print enough digits to read back the same double). The solve time is measured, not answered.
inline void expect_same(const json& cyclone_answer, const json& local_answer, const std::string& where = "") {
  if (cyclone_answer.is_number()) {  // 0 printed by C is an integer where nlohmann prints 0.0: compare values
    ASSERT_TRUE(local_answer.is_number()) << where;
    EXPECT_EQ(cyclone_answer.get<double>(), local_answer.get<double>()) << where;
    return;
  }
  ASSERT_EQ(cyclone_answer.type(), local_answer.type()) << where;
  if (cyclone_answer.is_object()) {
    for (const auto& [key, value] : cyclone_answer.items()) {
      if (key == "solve_time_us") continue;
      ASSERT_TRUE(local_answer.contains(key)) << where << "/" << key;
      expect_same(value, local_answer.at(key), where + "/" + key);
    }
  } else if (cyclone_answer.is_array()) {
    ASSERT_EQ(cyclone_answer.size(), local_answer.size()) << where;
    for (std::size_t i = 0; i < cyclone_answer.size(); ++i)
      expect_same(cyclone_answer[i], local_answer[i], where + "/" + std::to_string(i));
  } else {
    EXPECT_EQ(cyclone_answer, local_answer) << where;
  }
}

// Runs one command both ways (`cyclone_flags` for contimo-cyclone only: --ros2); both exit with `status`, and the
// answers are the same.
inline void expect_equal_to_local(int domain, const std::string& args, int status, const std::string& cyclone_flags = "") {
  SCOPED_TRACE(cyclone_flags + " " + args);
  const CommandOutput c = run_command(cyclone(domain, cyclone_flags + args));
  const CommandOutput l = run_command(local(args));
  EXPECT_EQ(c.status, status) << c.out;
  EXPECT_EQ(l.status, status) << l.out;
  const json cj = parse(c);
  EXPECT_FALSE(cj.empty());
  expect_same(cj, parse(l));
}

// `contimo-cyclone [cyclone_flags] status` until the sample counts an ik (the daemon publishes once a second;
// bounded: 40 tries, 100 ms apart). The last sample read; a failure when none could be read.
inline json status_counting_ik(int domain, const std::string& cyclone_flags = "") {
  json s;
  for (int i = 0; i < 40; ++i) {
    const CommandOutput o = run_command(cyclone(domain, cyclone_flags + "status"));
    if (o.status != 0) {
      ADD_FAILURE() << "no status sample over Cyclone DDS (" << cyclone_flags << "status)";
      return s;
    }
    s = parse(o);
    if (s.contains("counts") && s["counts"].contains("ik")) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return s;
}

}  // namespace contimo::test_support::interop
