// Robot file loading and checking. Every problem is reported as "<file>: <key>: <problem>".
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "contimo/robot_description.hpp"
#include "actuator_map.hpp"

namespace contimo {
namespace {

using nlohmann::json;

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    default: return "a number";
  }
}

//! A view of one JSON object that knows its dotted path, so errors can name the key.
class Node {
 public:
  Node(const json& j, std::string path, const std::string& source) : j_(j), path_(std::move(path)), source_(source) {
    if (!j_.is_object()) fail(path_.empty() ? "(top level)" : path_, std::string("expected an object, got ") + type_name(j_));
  }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw RobotFileError(source_ + ": " + key + ": " + problem);
  }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  const json& get(const std::string& k) const {
    auto it = j_.find(k);
    if (it == j_.end()) fail(key(k), "missing key");
    return *it;
  }
  bool has(const std::string& k) const { return j_.contains(k); }
  Node child(const std::string& k) const { return Node(get(k), key(k), source_); }

  std::string string(const std::string& k) const {
    const json& v = get(k);
    if (!v.is_string()) fail(key(k), std::string("expected a string, got ") + type_name(v));
    return v.get<std::string>();
  }
  double number(const std::string& k) const { return as_number(get(k), key(k)); }
  double positive(const std::string& k) const {
    double v = number(k);
    if (!(v > 0.0)) fail(key(k), "must be positive, got " + fmt(v));
    return v;
  }
  double non_negative(const std::string& k) const {
    double v = number(k);
    if (v < 0.0) fail(key(k), "must not be negative, got " + fmt(v));
    return v;
  }
  int positive_int(const std::string& k) const {
    const json& v = get(k);
    if (!v.is_number_integer() || v.get<long long>() <= 0 || v.get<long long>() > 1000000)
      fail(key(k), "expected a positive integer");
    return static_cast<int>(v.get<long long>());
  }
  template <std::size_t N>
  std::array<double, N> numbers(const std::string& k) const {
    const json& v = get(k);
    if (!v.is_array()) fail(key(k), std::string("expected an array of ") + std::to_string(N) + " numbers, got " + type_name(v));
    if (v.size() != N)
      fail(key(k), "expected " + std::to_string(N) + " numbers, got " + std::to_string(v.size()));
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = as_number(v[i], key(k) + "[" + std::to_string(i) + "]");
    return out;
  }
  //! A {min, max} range with min < max, both within [lo, hi].
  std::pair<double, double> range(const std::string& lo_key, const std::string& hi_key, double lo = -1e300,
                                  double hi = 1e300) const {
    double a = number(lo_key), b = number(hi_key);
    if (!(a < b)) fail(key(lo_key), "range reversed or empty: min " + fmt(a) + " is not below max " + fmt(b));
    if (a < lo) fail(key(lo_key), "must be at least " + fmt(lo) + ", got " + fmt(a));
    if (b > hi) fail(key(hi_key), "must be at most " + fmt(hi) + ", got " + fmt(b));
    return {a, b};
  }

  static std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

 private:
  double as_number(const json& v, const std::string& k) const {
    if (!v.is_number()) fail(k, std::string("expected a number, got ") + type_name(v));
    double d = v.get<double>();
    if (!std::isfinite(d)) fail(k, "must be finite");
    return d;
  }

  const json& j_;
  std::string path_;
  const std::string& source_;
};

constexpr double kPi = 3.14159265358979323846;

CdrParams read_cdr(const Node& root) {
  CdrParams p;
  Node g = root.child("guideways");
  p.inclination = g.number("inclination");
  if (!(p.inclination > 0.0 && p.inclination < kPi / 2))
    g.fail(g.key("inclination"), "must lie in (0, pi/2) rad, got " + Node::fmt(p.inclination));
  p.azimuth = g.numbers<3>("azimuths");
  Node a = root.child("actuation");
  std::tie(p.q_min, p.q_max) = a.range("min", "max", 0.0);
  Node j = root.child("joints");
  p.joint_length = j.positive("length");
  p.max_bending = j.positive("max_bending");
  if (p.max_bending >= kPi) j.fail(j.key("max_bending"), "must be below pi rad");
  Node t = root.child("tube");
  p.tube_length = t.positive("length");
  p.tube_diameter = t.positive("diameter");
  Node pl = root.child("platform");
  p.attach_radius = pl.numbers<3>("attachment_radius");
  for (double r : p.attach_radius)
    if (r < 0.0) pl.fail(pl.key("attachment_radius"), "must not be negative, got " + Node::fmt(r));
  p.attach_angle = pl.numbers<3>("attachment_angles");
  if (root.has("material")) {
    Node m = root.child("material");
    p.material.youngs_modulus = m.positive("youngs_modulus");
    p.material.backbone_diameter = m.positive("backbone_diameter");
    p.material.backbones = m.positive_int("backbones");
    p.material.rod_linear_density = m.non_negative("rod_linear_density");
    p.material.tube_mass = m.non_negative("tube_mass");
    p.material.platform_mass = m.non_negative("platform_mass");
    auto gv = m.numbers<3>("gravity");
    p.material.gravity = Vec3(gv[0], gv[1], gv[2]);
  }
  return p;
}

PlanarParams read_planar(const Node& root) {
  PlanarParams p;
  Node b = root.child("base");
  p.base_radius = b.positive("radius");
  p.base_angle = b.numbers<3>("angles");
  p.chain_orientation = b.numbers<3>("chain_orientations");
  Node s = root.child("segment");
  p.segment_length = s.positive("length");
  p.tip_extension = s.non_negative("tip_extension");
  p.max_bending = s.positive("max_bending");
  if (p.max_bending > kPi) s.fail(s.key("max_bending"), "must be at most pi rad");
  p.link_length = root.child("link").positive("length");
  Node pl = root.child("platform");
  p.platform_radius = pl.non_negative("joint_radius");
  p.platform_angle = pl.numbers<3>("joint_angles");
  Node pj = root.child("passive_joints");
  std::tie(p.passive_min, p.passive_max) = pj.range("min", "max", -kPi, kPi);
  Node a = root.child("actuation");
  std::string model = a.string("model");
  if (model == "linear") {
    p.actuator.model = PlanarActuator::Model::linear;
  } else if (model == "regression") {
    p.actuator.model = PlanarActuator::Model::regression;
  } else {
    a.fail(a.key("model"), "unknown actuation model '" + model + "' (expected 'linear' or 'regression')");
  }
  p.actuator.tendon_offset = a.positive("tendon_offset");
  p.actuator.drum_radius = a.positive("drum_radius");
  if (a.has("coefficients") || p.actuator.model == PlanarActuator::Model::regression)
    p.actuator.coefficients = a.numbers<5>("coefficients");
  std::tie(p.actuator.min, p.actuator.max) = a.range("min", "max");
  if (!ActuatorMap(p.actuator, p.segment_length).increasing())
    a.fail(a.key(p.actuator.model == PlanarActuator::Model::linear ? "tendon_offset" : "coefficients"),
           "the curvature must increase strictly with tendon displacement over the actuation range");
  return p;
}

}  // namespace

RobotDescription parse_robot_description(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    throw RobotFileError(source + ": (file): not valid JSON: " + e.what());
  }
  Node root(j, "", source);
  RobotDescription d;
  d.source = source;
  d.name = root.string("name");
  if (d.name.empty() || d.name.size() > 64) root.fail("name", "must be 1 to 64 characters");
  for (char c : d.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      root.fail("name", "may hold only letters, digits, '_' and '-', got '" + d.name + "'");
  d.title = root.has("title") ? root.string("title") : d.name;
  std::string type = root.string("type");
  if (type == "cdr") {
    d.type = RobotType::cdr;
    d.params = read_cdr(root);
  } else if (type == "planar") {
    d.type = RobotType::planar;
    d.params = read_planar(root);
  } else {
    root.fail("type", "unknown robot type '" + type + "' (expected 'cdr' or 'planar')");
  }
  if (root.has("solver")) {
    Node s = root.child("solver");
    if (s.has("singularity_threshold")) d.solver.singularity_threshold = s.non_negative("singularity_threshold");
    if (s.has("max_iterations")) d.solver.max_iterations = s.positive_int("max_iterations");
    if (s.has("tolerance")) d.solver.tolerance = s.positive("tolerance");
  }
  return d;
}

RobotDescription load_robot_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RobotFileError(path + ": (file): cannot be opened");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_robot_description(buf.str(), path);
}

std::string describe_json(const RobotDescription& d, int indent) {
  json j;
  j["name"] = d.name;
  j["title"] = d.title;
  j["type"] = to_string(d.type);
  j["source"] = d.source;
  j["units"] = "SI (m, rad, kg, N, Pa)";
  if (d.type == RobotType::cdr) {
    const CdrParams& p = d.cdr();
    j["guideways"] = {{"inclination", p.inclination}, {"azimuths", p.azimuth}};
    j["actuation"] = {{"min", p.q_min}, {"max", p.q_max}};
    j["joints"] = {{"length", p.joint_length}, {"max_bending", p.max_bending}};
    j["tube"] = {{"length", p.tube_length}, {"diameter", p.tube_diameter}};
    j["platform"] = {{"attachment_radius", p.attach_radius}, {"attachment_angles", p.attach_angle}};
    const CdrMaterial& m = p.material;
    j["material"] = {{"youngs_modulus", m.youngs_modulus},         {"backbone_diameter", m.backbone_diameter},
                     {"backbones", m.backbones},                   {"rod_linear_density", m.rod_linear_density},
                     {"tube_mass", m.tube_mass},                   {"platform_mass", m.platform_mass},
                     {"gravity", {m.gravity.x(), m.gravity.y(), m.gravity.z()}}};
  } else {
    const PlanarParams& p = d.planar();
    j["base"] = {{"radius", p.base_radius}, {"angles", p.base_angle}, {"chain_orientations", p.chain_orientation}};
    j["segment"] = {{"length", p.segment_length}, {"tip_extension", p.tip_extension}, {"max_bending", p.max_bending}};
    j["link"] = {{"length", p.link_length}};
    j["platform"] = {{"joint_radius", p.platform_radius}, {"joint_angles", p.platform_angle}};
    j["passive_joints"] = {{"min", p.passive_min}, {"max", p.passive_max}};
    const PlanarActuator& a = p.actuator;
    j["actuation"] = {{"model", a.model == PlanarActuator::Model::linear ? "linear" : "regression"},
                      {"tendon_offset", a.tendon_offset},
                      {"drum_radius", a.drum_radius},
                      {"coefficients", a.coefficients},
                      {"min", a.min},
                      {"max", a.max}};
  }
  j["solver"] = {{"singularity_threshold", d.solver.singularity_threshold},
                 {"max_iterations", d.solver.max_iterations},
                 {"tolerance", d.solver.tolerance}};
  return j.dump(indent);
}

}  // namespace contimo
