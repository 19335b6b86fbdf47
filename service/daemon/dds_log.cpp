#include "dds_log.hpp"

#include <fastdds/dds/log/Log.hpp>
#include <memory>
#include <spdlog/spdlog.h>

namespace contimo::service {
namespace {

using eprosima::fastdds::dds::Log;

class SpdlogConsumer : public eprosima::fastdds::dds::LogConsumer {
 public:
  void Consume(const Log::Entry& entry) override {
    spdlog::level::level_enum level = spdlog::level::info;
    if (entry.kind == Log::Kind::Error)
      level = spdlog::level::err;
    else if (entry.kind == Log::Kind::Warning)
      level = spdlog::level::warn;
    const char* category = entry.context.category != nullptr ? entry.context.category : "";
    spdlog::log(level, "fastdds {}: {}", category, entry.message);
  }
};

}  // namespace

void route_fastdds_log_to_spdlog() {
  Log::ClearConsumers();
  Log::RegisterConsumer(std::make_unique<SpdlogConsumer>());
  // Fast DDS filters before its thread: its warnings are worth having, its info (debug builds only) is not.
  Log::SetVerbosity(Log::Kind::Warning);
}

void finish_fastdds_log() {
  Log::Flush();
  Log::ClearConsumers();
}

}  // namespace contimo::service
