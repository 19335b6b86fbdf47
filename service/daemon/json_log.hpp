#pragma once
//! spdlog pattern for one JSON object per line, with the message text escaped (quotes, backslashes,
//! control characters), so a robot name or a Fast DDS error with a quote cannot break the line.

#include <memory>
#include <spdlog/pattern_formatter.h>

namespace contimo::service {

//! A formatter giving {"time":...,"level":...,"pid":...,"msg":"<escaped>"} per record.
std::unique_ptr<spdlog::formatter> make_json_formatter();

}  // namespace contimo::service
