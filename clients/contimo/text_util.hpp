#pragma once
// Small pieces every contimo command shares: parsing "a,b,c" options and printing numbers and vectors.

#include <string>

#include "contimo/types.hpp"
#include "contimo_cli/json_output.hpp"  // json_vec, json_mat

namespace contimo::cli {

//! "a,b,c" as three finite numbers; throws CLI::ValidationError naming the option.
Vec3 parse_triple(const std::string& option, const std::string& text);
//! printf-style formatting of one number.
std::string fmt(const char* format, double v);
//! Three numbers formatted alike, two spaces apart, each multiplied by `scale` (e.g. rad -> deg).
std::string row(const Vec3& v, const char* format, double scale = 1.0);

}  // namespace contimo::cli
