#pragma once
// Checked reads of a peer's JSON goal (calibration_wire.cpp, design_wire.cpp): each returns nullopt when the
// field is absent or valid, else the refusal, prefixed with `what` (the operation, e.g. "job_start (design)").
// Internal to contimo_wire.

#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace contimo::wire::json_fields {

using nlohmann::json;

// Parses an object; nullopt with `error` set otherwise. The JSON library's own message names the position.
inline std::optional<json> object_of(const std::string& text, const char* what, std::string& error) {
  json j = json::parse(text, nullptr, false);  // no exceptions: a malformed text is discarded
  if (j.is_discarded()) {
    error = std::string(what) + ": the goal is not valid JSON";
    return std::nullopt;
  }
  if (!j.is_object()) {
    error = std::string(what) + ": the goal must be a JSON object";
    return std::nullopt;
  }
  return j;
}

inline std::optional<std::string> unknown_keys(const json& j, const char* what, std::initializer_list<const char*> known) {
  for (const auto& [key, value] : j.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) return std::string(what) + ": unknown key '" + key.substr(0, 64) + "'";
  }
  return std::nullopt;
}

inline std::optional<std::string> number(const json& j, const char* key, const char* what, double lo, double hi, double& out) {
  if (!j.contains(key)) return std::nullopt;
  const json& v = j.at(key);
  if (!v.is_number()) return std::string(what) + ": '" + key + "' must be a number";
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi)
    return std::string(what) + ": '" + key + "' = " + std::to_string(x) + " is outside [" + std::to_string(lo) +
           ", " + std::to_string(hi) + "]";
  out = x;
  return std::nullopt;
}

inline std::optional<std::string> text(const json& j, const char* key, const char* what, bool required, std::size_t max,
                                std::string& out) {
  if (!j.contains(key)) {
    if (required) return std::string(what) + ": '" + key + "' is missing";
    return std::nullopt;
  }
  if (!j.at(key).is_string()) return std::string(what) + ": '" + key + "' must be a string";
  out = j.at(key).get<std::string>();
  if (out.size() > max) return std::string(what) + ": '" + key + "' is longer than " + std::to_string(max) + " bytes";
  if (required && out.empty()) return std::string(what) + ": '" + key + "' is empty";
  return std::nullopt;
}

}  // namespace contimo::wire::json_fields
