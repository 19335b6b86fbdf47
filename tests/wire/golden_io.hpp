#pragma once
//! Golden CDR files (tests/wire/golden/*.hex): a sample's whole serialised payload (encapsulation header, then the
//! body) as hex, 32 bytes a line, after comment lines starting with '#'. Hex rather than binary so that a diff
//! shows where a format change moved bytes.

#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace contimo::golden {

inline std::string to_hex(const std::vector<uint8_t>& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    out += digits[bytes[i] >> 4];
    out += digits[bytes[i] & 0xf];
    out += (i % 32 == 31 || i + 1 == bytes.size()) ? '\n' : ' ';
  }
  return out;
}

//! The bytes of a golden file; throws std::runtime_error if it cannot be read or holds anything but hex pairs.
inline std::vector<uint8_t> read_hex(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<uint8_t> bytes;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string pair;
    while (words >> pair) {
      if (pair.size() != 2 || pair.find_first_not_of("0123456789abcdef") != std::string::npos)
        throw std::runtime_error(path + ": not a hex byte: '" + pair + "'");
      bytes.push_back(static_cast<uint8_t>(std::stoul(pair, nullptr, 16)));
    }
  }
  return bytes;
}

//! `sample` serialised by `type` (a TypeSupport of its type), the whole payload.
template <class Sample>
std::vector<uint8_t> serialize(eprosima::fastdds::dds::TypeSupport& type, Sample& sample) {
  eprosima::fastrtps::rtps::SerializedPayload_t p(type.get_serialized_size_provider(&sample)());
  if (!type.serialize(&sample, &p)) throw std::runtime_error("cannot serialise the sample");
  return std::vector<uint8_t>(p.data, p.data + p.length);
}

//! `bytes` deserialised by `type` into `out`; false when the type refuses them.
template <class Sample>
bool deserialize(eprosima::fastdds::dds::TypeSupport& type, const std::vector<uint8_t>& bytes, Sample& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t p(static_cast<uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), p.data);
  p.length = static_cast<uint32_t>(bytes.size());
  return type.deserialize(&p, &out);
}

}  // namespace contimo::golden
