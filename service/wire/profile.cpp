#include "contimo_wire/profile.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace contimo::wire {

std::string default_profile_path() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("CONTIMO_PROFILE"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share/contimo/profiles/loopback.xml";
    if (fs::exists(installed, ec)) return installed.string();
  }
  return std::string(CONTIMO_SOURCE_PROFILE_DIR) + "/loopback.xml";
}

void load_profile(const std::string& path) {
  if (path == "none") return;
  const std::string file = path.empty() ? default_profile_path() : path;
  if (!std::filesystem::exists(file)) throw std::runtime_error("DDS profile file not found: " + file);
  auto* factory = eprosima::fastdds::dds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(file) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("cannot load DDS profile file " + file);
  // Fast DDS 2.9 takes the default participant QoS from the XML default profile only in load_profiles()
  // (once, lazily); without this call get_default_participant_qos() keeps the builtin defaults (all
  // interfaces, multicast, no security properties) although the file was loaded.
  factory->load_profiles();
}

}  // namespace contimo::wire
