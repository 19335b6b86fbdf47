#include "text_util.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <sstream>

namespace contimo::cli {

Vec3 parse_triple(const std::string& option, const std::string& text) {
  std::stringstream in(text);
  std::string item;
  Vec3 v;
  int n = 0;
  while (std::getline(in, item, ',')) {
    if (n == 3) throw CLI::ValidationError(option, "expects exactly 3 comma-separated numbers, got '" + text + "'");
    try {
      std::size_t used = 0;
      v(n) = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw CLI::ValidationError(option, "'" + item + "' is not a number (in '" + text + "')");
    }
    ++n;
  }
  if (n != 3) throw CLI::ValidationError(option, "expects exactly 3 comma-separated numbers, got '" + text + "'");
  return v;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string row(const Vec3& v, const char* format, double scale) {
  std::string out;
  for (int i = 0; i < 3; ++i) out += (i ? "  " : "") + fmt(format, v(i) * scale);
  return out;
}

}  // namespace contimo::cli
