// Robot file loading and checking. Every problem is reported as "<file>: <key>: <problem>".
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "contimo/actuation_function.hpp"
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
  //! A number for all three chains, or an array of three (one per chain), each checked by `check`
  //! (which returns an empty string or the problem).
  std::array<double, 3> per_chain(const std::string& k, std::string (*check)(double)) const {
    const json& v = get(k);
    std::array<double, 3> out{};
    if (v.is_array()) {
      out = numbers<3>(k);
    } else if (v.is_number()) {
      out.fill(number(k));
    } else {
      fail(key(k), std::string("expected a number or an array of 3 numbers (one per chain), got ") + type_name(v));
    }
    for (std::size_t i = 0; i < 3; ++i)
      if (const std::string problem = check(out[i]); !problem.empty())
        fail(v.is_array() ? key(k) + "[" + std::to_string(i) + "]" : key(k), problem);
    return out;
  }
  //! An integer in [lo, hi].
  int integer(const std::string& k, int lo, int hi) const {
    const json& v = get(k);
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
      fail(key(k), "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    return static_cast<int>(v.get<long long>());
  }
  //! An array of numbers of any length.
  std::vector<double> number_list(const std::string& k) const {
    const json& v = get(k);
    if (!v.is_array()) fail(key(k), std::string("expected an array of numbers, got ") + type_name(v));
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(as_number(v[i], key(k) + "[" + std::to_string(i) + "]"));
    return out;
  }
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }
  const json& raw() const { return j_; }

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
  p.chain_inclination = g.per_chain("inclination", [](double a) {
    return a > 0.0 && a < kPi / 2 ? std::string() : "must lie in (0, pi/2) rad, got " + Node::fmt(a);
  });
  p.inclination = p.chain_inclination[0] + ((p.chain_inclination[1] - p.chain_inclination[0]) +
                                            (p.chain_inclination[2] - p.chain_inclination[0])) / 3.0;
  p.azimuth = g.numbers<3>("azimuths");
  if (g.has("slider_offsets")) p.slider_offset = g.numbers<3>("slider_offsets");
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
  // Optional (files without it keep the tube clearance alone): solver/constrained/CDR-INTERFERENCE.md.
  p.interference.body_diameter = p.tube_diameter;
  p.interference.guideway_clearance = p.tube_diameter;
  if (root.has("interference")) {
    Node in = root.child("interference");
    auto flag = [&](const std::string& k, bool dflt) {
      if (!in.has(k)) return dflt;
      const json& v = in.get(k);
      if (!v.is_boolean()) in.fail(in.key(k), std::string("expected true or false, got ") + type_name(v));
      return v.get<bool>();
    };
    p.interference.structural = flag("structural", false);
    p.interference.workspace_box = flag("workspace_box", false);
    if (in.has("body_diameter")) p.interference.body_diameter = in.positive("body_diameter");
    if (in.has("guideway_clearance")) p.interference.guideway_clearance = in.non_negative("guideway_clearance");
  }
  return p;
}

std::string positive_value(double v) { return v > 0.0 ? "" : "must be positive, got " + Node::fmt(v); }
std::string non_negative_value(double v) { return v >= 0.0 ? "" : "must not be negative, got " + Node::fmt(v); }

// An actuation map: the file-level block (`top_level`: model, tendon_offset and drum_radius required) or a
// chain's entry of actuation.chains, whose missing keys inherit the file-level map.
ActuationFunction read_function(const Node& a, const ActuationFunction& inherit, bool top_level) {
  ActuationFunction f = inherit;
  if (top_level || a.has("model")) {
    const std::string model = a.string("model");
    if (model == "linear") {
      f.function = 0;
    } else if (model == "regression") {
      f.function = inherit.function != 0 ? inherit.function : 7;  // without "function": Table I function 7
    } else {
      a.fail(a.key("model"), "unknown actuation model '" + model + "' (expected 'linear' or 'regression')");
    }
  }
  if (a.has("function")) {
    if (a.has("model") && f.function == 0) a.fail(a.key("function"), "a Table I function needs \"model\": \"regression\"");
    f.function = a.integer("function", 1, actuation::kFamilies);
  }
  if (top_level || a.has("tendon_offset")) f.tendon_offset = a.positive("tendon_offset");
  if (top_level || a.has("drum_radius")) f.drum_radius = a.positive("drum_radius");
  if (a.has("coefficients")) {
    f.coefficients = a.number_list("coefficients");
  } else if (f.function != inherit.function || (top_level && f.function != 0)) {
    a.fail(a.key("coefficients"), "missing key");
  }
  if (f.function != 0 && static_cast<int>(f.coefficients.size()) != actuation::term_count(f.function))
    a.fail(a.key("coefficients"), "Table I function " + std::to_string(f.function) + " (" +
                                      actuation::formula(f.function) + ") has " +
                                      std::to_string(actuation::term_count(f.function)) + " coefficients, got " +
                                      std::to_string(f.coefficients.size()));
  return f;
}

void check_map(const Node& a, const ActuationFunction& f, double segment_length, double lo, double hi) {
  if (f.function != 0 && actuation::uses_log(f.function) && !(lo > 0.0))
    a.fail(a.key("function"), "Table I function " + std::to_string(f.function) + " uses ln(dl), undefined for dl <= 0; "
                              "its actuation range must be positive, got min " + Node::fmt(lo));
  if (!ActuatorMap(f, segment_length, lo, hi).increasing())
    a.fail(a.key(f.function == 0 ? "tendon_offset" : "coefficients"),
           "the curvature must increase strictly with tendon displacement over the actuation range");
}

PlanarParams read_planar(const Node& root) {
  PlanarParams p;
  auto& c = p.chains;
  Node b = root.child("base");
  const auto orientation = b.numbers<3>("chain_orientations");
  if (b.has("points")) {
    if (b.has("radius") || b.has("angles")) b.fail(b.key("points"), "give either points or radius and angles, not both");
    const json& pts = b.get("points");
    if (!pts.is_array() || pts.size() != 3) b.fail(b.key("points"), "expected 3 points [x, y] (one per chain)");
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string k = b.key("points") + "[" + std::to_string(i) + "]";
      if (!pts[i].is_array() || pts[i].size() != 2 || !pts[i][0].is_number() || !pts[i][1].is_number())
        b.fail(k, "expected [x, y] in metres");
      c[i].base = {pts[i][0].get<double>(), pts[i][1].get<double>()};
      if (!std::isfinite(c[i].base[0]) || !std::isfinite(c[i].base[1])) b.fail(k, "must be finite");
    }
  } else {
    p.base_radius = b.positive("radius");
    p.base_angle = b.numbers<3>("angles");
    // B_i exactly as the model computed it from radius and angle before per-chain files existed.
    for (std::size_t i = 0; i < 3; ++i) {
      const Eigen::Vector2d pt = *p.base_radius * Eigen::Vector2d(std::cos(p.base_angle[i]), std::sin(p.base_angle[i]));
      c[i].base = {pt.x(), pt.y()};
    }
  }
  Node s = root.child("segment");
  const auto length = s.per_chain("length", positive_value);
  const auto tip = s.per_chain("tip_extension", non_negative_value);
  p.max_bending = s.positive("max_bending");
  if (p.max_bending > kPi) s.fail(s.key("max_bending"), "must be at most pi rad");
  const auto link = root.child("link").per_chain("length", positive_value);
  Node pl = root.child("platform");
  const auto joint_radius = pl.per_chain("joint_radius", non_negative_value);
  const auto joint_angle = pl.numbers<3>("joint_angles");
  for (std::size_t i = 0; i < 3; ++i) {
    c[i].orientation = orientation[i];
    c[i].segment_length = length[i];
    c[i].tip_extension = tip[i];
    c[i].link_length = link[i];
    c[i].joint_radius = joint_radius[i];
    c[i].joint_angle = joint_angle[i];
  }
  Node pj = root.child("passive_joints");
  std::tie(p.passive_min, p.passive_max) = pj.range("min", "max", -kPi, kPi);
  Node a = root.child("actuation");
  p.actuator.map = read_function(a, ActuationFunction{}, /*top_level=*/true);
  p.actuator.model = p.actuator.map.function == 0 ? PlanarActuator::Model::linear : PlanarActuator::Model::regression;
  std::tie(p.actuator.min, p.actuator.max) = a.range("min", "max");
  if (a.has("chains")) {
    const json& list = a.get("chains");
    if (!list.is_array() || list.size() != 3) a.fail(a.key("chains"), "expected an array of 3 objects (one per chain)");
    for (std::size_t i = 0; i < 3; ++i) {
      const Node ci(list[i], a.key("chains") + "[" + std::to_string(i) + "]", a.source());
      c[i].actuation = read_function(ci, p.actuator.map, /*top_level=*/false);
      check_map(ci, c[i].actuation, c[i].segment_length, p.actuator.min, p.actuator.max);
    }
  } else {
    for (std::size_t i = 0; i < 3; ++i) {
      c[i].actuation = p.actuator.map;
      check_map(a, c[i].actuation, c[i].segment_length, p.actuator.min, p.actuator.max);
    }
  }
  if (a.has("motor")) {
    Node m = a.child("motor");
    MotorParams motor;
    motor.steps_per_revolution = m.positive_int("steps_per_revolution");
    const json& ns = m.get("min_detectable_steps");
    if (!ns.is_array() || ns.size() != 3) m.fail(m.key("min_detectable_steps"), "expected 3 integers (one per chain)");
    for (std::size_t i = 0; i < 3; ++i) {
      if (!ns[i].is_number_integer() || ns[i].get<long long>() < 0 || ns[i].get<long long>() > 1000000)
        m.fail(m.key("min_detectable_steps") + "[" + std::to_string(i) + "]", "expected a non-negative integer");
      motor.min_detectable_steps[i] = static_cast<int>(ns[i].get<long long>());
    }
    p.motor = motor;
  }
  return p;
}

CalibrationRecord read_calibration(const Node& c) {
  CalibrationRecord r;
  r.measurements = c.string("measurements");
  r.sha256 = c.string("sha256");
  if (r.sha256.size() != 64 || r.sha256.find_first_not_of("0123456789abcdef") != std::string::npos)
    c.fail(c.key("sha256"), "expected 64 lower-case hexadecimal digits");
  r.date = c.string("date");
  r.method = c.has("method") ? c.string("method") : "";
  r.selected_function = c.has("selected_function") ? c.integer("selected_function", 0, actuation::kFamilies) : 0;
  if (c.has("residuals")) {
    const json& res = c.get("residuals");
    if (!res.is_object()) c.fail(c.key("residuals"), std::string("expected an object of numbers, got ") + type_name(res));
    for (auto it = res.begin(); it != res.end(); ++it) r.residuals.emplace_back(it.key(), c.child("residuals").number(it.key()));
  }
  return r;
}

// A chain value as one number when the three are equal (the scalar form), else one per chain.
json per_chain_json(const PlanarParams& p, double PlanarChain::*field) {
  const double a = p.chains[0].*field;
  if (p.chains[1].*field == a && p.chains[2].*field == a) return a;
  return {p.chains[0].*field, p.chains[1].*field, p.chains[2].*field};
}

bool same_function(const ActuationFunction& a, const ActuationFunction& b) {
  return a.function == b.function && a.tendon_offset == b.tendon_offset && a.drum_radius == b.drum_radius &&
         (a.function == 0 || a.coefficients == b.coefficients);
}

json function_json(const ActuationFunction& f) {
  json j = {{"model", f.function == 0 ? "linear" : "regression"}, {"tendon_offset", f.tendon_offset},
            {"drum_radius", f.drum_radius}, {"coefficients", f.coefficients}};
  if (f.function != 0) j["function"] = f.function;
  return j;
}

json planar_json(const PlanarParams& p) {
  json j;
  std::array<double, 3> orientation{};
  for (std::size_t i = 0; i < 3; ++i) orientation[i] = p.chains[i].orientation;
  if (p.base_radius) {
    j["base"] = {{"radius", *p.base_radius}, {"angles", p.base_angle}, {"chain_orientations", orientation}};
  } else {
    json pts = json::array();
    for (const PlanarChain& c : p.chains) pts.push_back(c.base);
    j["base"] = {{"points", pts}, {"chain_orientations", orientation}};
  }
  j["segment"] = {{"length", per_chain_json(p, &PlanarChain::segment_length)},
                  {"tip_extension", per_chain_json(p, &PlanarChain::tip_extension)},
                  {"max_bending", p.max_bending}};
  j["link"] = {{"length", per_chain_json(p, &PlanarChain::link_length)}};
  std::array<double, 3> angles{};
  for (std::size_t i = 0; i < 3; ++i) angles[i] = p.chains[i].joint_angle;
  j["platform"] = {{"joint_radius", per_chain_json(p, &PlanarChain::joint_radius)}, {"joint_angles", angles}};
  j["passive_joints"] = {{"min", p.passive_min}, {"max", p.passive_max}};
  json a = function_json(p.actuator.map);
  a["min"] = p.actuator.min;
  a["max"] = p.actuator.max;
  bool own = false;
  for (const PlanarChain& c : p.chains) own = own || !same_function(c.actuation, p.actuator.map);
  if (own) {
    a["chains"] = json::array();
    for (const PlanarChain& c : p.chains) a["chains"].push_back(function_json(c.actuation));
  }
  if (p.motor)
    a["motor"] = {{"steps_per_revolution", p.motor->steps_per_revolution},
                  {"min_detectable_steps", p.motor->min_detectable_steps}};
  j["actuation"] = a;
  return j;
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
  if (root.has("calibration")) d.calibration = read_calibration(root.child("calibration"));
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
    const auto& a = p.chain_inclination;
    j["guideways"] = {{"inclination", a[1] == a[0] && a[2] == a[0] ? json(a[0]) : json(a)}, {"azimuths", p.azimuth}};
    if (p.slider_offset != std::array<double, 3>{}) j["guideways"]["slider_offsets"] = p.slider_offset;
    j["actuation"] = {{"min", p.q_min}, {"max", p.q_max}};
    j["joints"] = {{"length", p.joint_length}, {"max_bending", p.max_bending}};
    j["tube"] = {{"length", p.tube_length}, {"diameter", p.tube_diameter}};
    j["platform"] = {{"attachment_radius", p.attach_radius}, {"attachment_angles", p.attach_angle}};
    const CdrInterference& in = p.interference;
    // Written only when it says more than the defaults, so descriptions of older files stay as they were.
    if (in.structural || in.workspace_box || in.body_diameter != p.tube_diameter || in.guideway_clearance != p.tube_diameter)
      j["interference"] = {{"structural", in.structural}, {"workspace_box", in.workspace_box},
                         {"body_diameter", in.body_diameter}, {"guideway_clearance", in.guideway_clearance}};
    const CdrMaterial& m = p.material;
    j["material"] = {{"youngs_modulus", m.youngs_modulus},         {"backbone_diameter", m.backbone_diameter},
                     {"backbones", m.backbones},                   {"rod_linear_density", m.rod_linear_density},
                     {"tube_mass", m.tube_mass},                   {"platform_mass", m.platform_mass},
                     {"gravity", {m.gravity.x(), m.gravity.y(), m.gravity.z()}}};
  } else {
    j.update(planar_json(d.planar()));
  }
  j["solver"] = {{"singularity_threshold", d.solver.singularity_threshold},
                 {"max_iterations", d.solver.max_iterations},
                 {"tolerance", d.solver.tolerance}};
  if (d.calibration) {
    const CalibrationRecord& c = *d.calibration;
    json res = json::object();
    for (const auto& [name, value] : c.residuals) res[name] = value;
    j["calibration"] = {{"measurements", c.measurements}, {"sha256", c.sha256}, {"date", c.date},
                        {"method", c.method}, {"selected_function", c.selected_function}, {"residuals", res}};
  }
  return j.dump(indent);
}

}  // namespace contimo
