#include "contimo_wire/profile.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastrtps/types/TypeObjectFactory.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace contimo::wire {
namespace {

namespace fdds = eprosima::fastdds::dds;

//! The participant profile a file means: the one marked default, else the first one.
std::string participant_profile_of(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  static const std::regex tag(R"(<participant\b[^>]*>)");
  static const std::regex name(R"re(profile_name\s*=\s*"([^"]+)")re");
  static const std::regex is_default(R"re(is_default_profile\s*=\s*"true")re");
  std::string first;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::string t = it->str();
    std::smatch m;
    if (!std::regex_search(t, m, name)) continue;
    if (std::regex_search(t, is_default)) return m[1];
    if (first.empty()) first = m[1];
  }
  return first;
}

const std::string* property(const fdds::DomainParticipantQos& qos, const std::string& name) {
  for (const auto& p : qos.properties().properties())
    if (p.name() == name) return &p.value();
  return nullptr;
}

}  // namespace

std::string default_profile_path() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("CONTIMO_PROFILE"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share/contimo/profiles/loopback.xml";
    if (fs::exists(installed, ec)) return installed.string();
  }
  // A program built on the installed SDK lives elsewhere: the source tree (this build's), then the profiles of
  // the prefixes the SDK can be installed to (cmake --install's, the Debian package's /usr).
  for (const char* dir : {CONTIMO_SOURCE_PROFILE_DIR, CONTIMO_INSTALL_PROFILE_DIR, CONTIMO_PACKAGE_PROFILE_DIR}) {
    const fs::path candidate = fs::path(dir) / "loopback.xml";
    if (fs::exists(candidate, ec)) return candidate.string();
  }
  return std::string(CONTIMO_SOURCE_PROFILE_DIR) + "/loopback.xml";  // named in the "not found" error
}

std::string AppliedProfile::describe() const {
  if (file.empty()) return "none (the factory's default QoS)";
  return file + " (participant profile " + participant_profile + ", DDS Security " + (secure ? "on" : "off") + ")";
}

AppliedProfile load_profile(const std::string& path) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  AppliedProfile applied;
  if (path == "none") {
    applied.qos = factory->get_default_participant_qos();
    applied.secure = property(applied.qos, "dds.sec.auth.plugin") != nullptr;
    return applied;
  }
  applied.file = path.empty() ? default_profile_path() : path;
  if (!std::filesystem::exists(applied.file)) throw std::runtime_error("DDS profile file not found: " + applied.file);
  if (factory->load_XML_profiles_file(applied.file) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("cannot load DDS profile file " + applied.file);
  applied.participant_profile = participant_profile_of(applied.file);
  if (applied.participant_profile.empty())
    throw std::runtime_error("DDS profile file " + applied.file + " has no <participant profile_name=...> profile");
  if (factory->get_participant_qos_from_profile(applied.participant_profile, applied.qos) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("DDS profile file " + applied.file + ": participant profile '" +
                             applied.participant_profile + "' cannot be applied (is the name used by another file?)");
  applied.secure = property(applied.qos, "dds.sec.auth.plugin") != nullptr;
  return applied;
}

void require_security(const fdds::DomainParticipantQos& qos, const std::string& what) {
  for (const char* plugin : {"dds.sec.auth.plugin", "dds.sec.access.plugin", "dds.sec.crypto.plugin"}) {
    const std::string* v = property(qos, plugin);
    if (!v || v->empty())
      throw std::runtime_error(what + ": DDS Security was asked for but the participant has no " + plugin +
                               "; refusing to run unsecured");
  }
}

}  // namespace contimo::wire

// Fast DDS 2.9.1 crashes any participant (daemon, client, a bare participant) that discovers an endpoint announced
// WITH a complete TypeObject whose member types it does not know: PDP::addWriterProxyData/addReaderProxyData call
// PDP::check_and_notify_type_discovery for every remote endpoint (the DDS layer always installs an RTPS participant
// listener), which calls TypeObjectFactory::build_dynamic_type(name, id, object), and that dereferences a null
// TypeIdentifier for a sequence of an unknown type (SIGSEGV in TypeIdentifier::_d() via get_sequence_identifier;
// test Hostile.ATypeAnnouncedWithItsTypeObjectsDoesNotCrashTheDaemon). No QoS turns the call off. contimo uses no
// dynamic types, so every contimo process defines this entry point itself: libfastrtps calls it through its PLT
// (it is exported and not bound -Bsymbolic), so the executable's definition interposes and the discovered type is
// ignored. It lives in this file because every contimo participant is made after load_profile(), so every
// executable that creates one links it. Remove it with a Fast DDS that checks the identifier.
namespace eprosima::fastrtps::types {
DynamicType_ptr TypeObjectFactory::build_dynamic_type(const std::string&, const TypeIdentifier*,
                                                      const TypeObject*) const {
  return DynamicType_ptr(nullptr);
}
}  // namespace eprosima::fastrtps::types
