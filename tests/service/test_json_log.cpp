// contimod --log-format json: every line is one JSON object, whatever the message holds.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>
#include <sstream>

#include "json_log.hpp"

TEST(JsonLog, MessageTextIsEscaped) {
  std::ostringstream out;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(out);
  spdlog::logger log("t", sink);
  log.set_formatter(contimo::service::make_json_formatter());
  const std::string text = "unknown robot 'a\"b' \\ path\nnext\tline \x01 ü";
  log.error("{}", text);
  const std::string line = out.str();
  ASSERT_FALSE(line.empty());
  EXPECT_EQ(line.find('\n'), line.size() - 1) << "one line per record";
  const auto j = nlohmann::json::parse(line);  // throws (fails the test) if the escaping is wrong
  EXPECT_EQ(j["msg"], text);
  EXPECT_EQ(j["level"], "error");
}
