// Writes the golden CDR files (golden_messages.hpp) into a folder: run once, from the types the wire format is
// pinned to, and commit the output to tests/wire/golden/. Running it again on a later tree and diffing against
// the committed files shows what a change did to the format (test_wire_golden fails on any difference).
//   contimo_make_wire_golden OUT_DIR
#include <filesystem>
#include <fstream>
#include <iostream>

#include "contimo_idl/guarded_types.hpp"
#include "golden_io.hpp"
#include "golden_messages.hpp"

namespace {

namespace fs = std::filesystem;

template <class T>
void write_all(const fs::path& dir, eprosima::fastdds::dds::TypeSupport type, const char* type_name,
               std::vector<contimo::golden::Named<T>> samples) {
  for (auto& s : samples) {
    std::ofstream f(dir / (s.name + ".hex"), std::ios::trunc);
    f << "# " << s.name << ": " << type_name << ", the whole CDR payload (encapsulation first), written by\n"
      << "# contimo_make_wire_golden from tests/wire/golden_messages.cpp. Never edit by hand.\n"
      << contimo::golden::to_hex(contimo::golden::serialize(type, s.msg));
    if (!f) throw std::runtime_error("cannot write " + (dir / (s.name + ".hex")).string());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: contimo_make_wire_golden OUT_DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir);
  write_all(dir, contimo::idl::request_type(), "contimo_msgs::Request", contimo::golden::requests());
  write_all(dir, contimo::idl::reply_type(), "contimo_msgs::Reply", contimo::golden::replies());
  write_all(dir, contimo::idl::status_type(), "contimo_msgs::ServiceStatus", contimo::golden::statuses());
  return 0;
}
