// `contimo calibrate` and `contimo calibrate-sample`.
#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "backend.hpp"
#include "calib_svg.hpp"
#include "cmd_calibration.hpp"
#include "cmd_plan.hpp"
#include "contimo/calibration.hpp"
#include "contimo/calibration_report.hpp"
#include "contimo/calibration_sample.hpp"
#include "local_solvers.hpp"
#include "stop_signal.hpp"
#include "text_util.hpp"

namespace contimo::cli {
namespace {

using nlohmann::json;
constexpr double kDeg = 180.0 / 3.14159265358979323846;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// Unit of a parameter by its name, for people.
const char* unit(const std::string& name) {
  if (name.rfind("psi", 0) == 0 || name.rfind("theta", 0) == 0 || name.rfind("alpha", 0) == 0 || name.rfind("beta", 0) == 0)
    return "rad";
  if (name[0] == 'k') return "";
  return "m";
}

// From the report (calibration_report.hpp), so a daemon's answer prints as this process's.
void print_text(const std::string& robot, const json& r, const std::string& out) {
  const std::string status = r.at("status");
  std::cout << robot << " calibrate: " << status << "\n";
  if (!r.at("message").get<std::string>().empty()) std::cout << "  " << r.at("message").get<std::string>() << "\n";
  std::cout << "  measurements " << r.at("measurements").get<std::string>() << " (" << r.at("rows").at("train").get<int>()
            << " train, " << r.at("rows").at("test").get<int>() << " test rows; sha256 "
            << r.at("sha256").get<std::string>().substr(0, 16) << "...)\n";
  const int selected = r.at("selected_function");
  if (!r.at("functions").empty()) {
    std::cout << "  step 1: Table I functions, RMS of the joints M_i on the test rows\n";
    for (const json& f : r.at("functions")) {
      std::cout << "   " << (f.at("index").get<int>() == selected ? "*" : " ") << fmt("%2.0f", f.at("index").get<double>()) << "  ";
      std::string formula = f.at("formula");
      formula.resize(std::max<std::size_t>(formula.size(), 58), ' ');
      std::cout << formula << " ";
      const double rms = f.at("rms_test");
      if (rms > 0.0) std::cout << fmt("%7.3f mm", rms * 1e3);
      else std::cout << "      -   ";
      if (!f.at("note").get<std::string>().empty()) std::cout << "  " << f.at("note").get<std::string>();
      std::cout << "\n";
    }
  }
  if (!r.at("unidentifiable").empty()) {
    std::cout << "  unidentifiable:";
    for (const auto& n : r.at("unidentifiable")) std::cout << " " << n.get<std::string>();
    std::cout << "\n";
  }
  if (status != "ok" && status != "not_converged") return;
  std::cout << "  parameters: value +- standard error (nominal)\n";
  for (const json& p : r.at("parameters")) {
    const std::string name = p.at("name");
    std::cout << "    " << name << std::string(std::max(1, 12 - static_cast<int>(name.size())), ' ')
              << fmt("%14.8g", p.at("value").get<double>()) << " +- " << fmt("%-10.3g", p.at("std_error").get<double>())
              << " " << unit(name) << (name[0] != 'k' ? "  (" + fmt("%.6g", p.at("nominal").get<double>()) + ")" : "") << "\n";
  }
  std::cout << "  platform errors          train: before     after     test: before     after\n";
  auto line = [&](const char* name, const char* key, double scale, const char* u) {
    const auto v = [&](const char* when, const char* split) { return r.at(when).at(split).at(key).get<double>() * scale; };
    std::cout << "    " << name << fmt("%14.3f", v("before", "train")) << fmt("%10.3f", v("after", "train"))
              << fmt("%16.3f", v("before", "test")) << fmt("%10.3f", v("after", "test")) << "  " << u << "\n";
  };
  line("position mean ", "position_mean", 1e3, "mm");
  line("position max  ", "position_max", 1e3, "mm");
  line("position sigma", "position_sigma", 1e3, "mm");
  line("position RMS  ", "position_rms", 1e3, "mm");
  if (r.at("planar").get<bool>()) {
    line("orient. mean  ", "orientation_mean", kDeg, "deg");
    line("orient. max   ", "orientation_max", kDeg, "deg");
    line("orient. sigma ", "orientation_sigma", kDeg, "deg");
    line("orient. RMS   ", "orientation_rms", kDeg, "deg");
  }
  std::cout << "  " << r.at("iterations").get<int>() << " iterations, "
            << (r.at("converged").get<bool>() ? "converged" : "NOT converged") << "\n";
  if (status == "ok") std::cout << "  calibrated robot written to " << out << "\n";
}

// The fit in this process, as the daemon's calibrate job answers it (service/core/jobs/calibrate_job.cpp).
json calibrate_here(const RobotDescription& nominal, const Measurements& data, const CalibrationOptions& options) {
  std::atomic<bool>& stop = stop_requested();
  const auto t0 = std::chrono::steady_clock::now();
  const CalibrationResult r = local_calibrate(nominal, data, options, [&](double f) {
    progress_line(f, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return !stop.load();
  });
  if (r.status == Status::cancelled) return nullptr;
  json out = {{"report", calibration_report(r, data)}, {"before_pairs", pairs_json(r.before_pairs)},
              {"after_pairs", pairs_json(r.after_pairs)}};
  if (r.status == Status::ok) out["robot_file"] = calibrated_robot_json(r, utc_now());
  return out;
}

}  // namespace

int run_calibrate(const CalibrationCommands& c, const RobotChoice& choice) {
  CalibrationOptions options;
  if (c.function != "auto") {
    try {
      std::size_t used = 0;
      options.function = std::stoi(c.function, &used);
      if (used != c.function.size() || options.function < 1 || options.function > 13) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw CLI::ValidationError("--function", "expects auto or a Table I index 1..13, got '" + c.function + "'");
    }
  }
  options.orientation_weight = c.orientation_weight;
  std::string robot;
  json result;
  if (choice.local) {
    const RobotDescription nominal = chosen_robot(choice);
    robot = nominal.name;
    result = calibrate_here(nominal, read_measurements(c.measurements, nominal.type), options);
  } else {
    robot = remote_robot(choice);
    result = choice.remote()->calibrate(robot, read_text_file(c.measurements), c.measurements, options.function,
                                        options.orientation_weight, progress_line, &stop_requested());
  }
  if (result.is_null()) {
    std::cerr << "\ncontimo: calibrate cancelled\n";
    return 130;
  }
  end_progress_line();
  const json& report = result.at("report");
  const bool ok = report.at("status") == "ok";
  if (ok) {
    std::string file = result.at("robot_file").get<std::string>();
    if (!c.name.empty()) {  // the file as calibrated_robot_json writes it, under another name
      json f = json::parse(file);
      f["name"] = c.name;
      file = f.dump(2) + "\n";
    }
    write_text(c.out, file);
  }
  const std::vector<PoseError> after = pairs_of(result.value("after_pairs", json::array()));
  if (!c.plot.empty() && !after.empty()) {
    write_text(c.plot, error_vectors_svg(robot + " calibration: platform errors (" + report.at("measurements").get<std::string>() + ")",
                                         {{"before (" + robot + " as given)", pairs_of(result.at("before_pairs"))},
                                          {"after (function " + std::to_string(report.at("selected_function").get<int>()) + ")", after}}));
  }
  if (choice.json) {
    json j = {{"robot", robot}, {"command", "calibrate"}};
    j.update(report);
    j["out"] = ok ? c.out : "";
    std::cout << j.dump() << std::endl;
  } else {
    print_text(robot, report, c.out);
  }
  if (!c.plot.empty() && !choice.json && !after.empty()) std::cout << "  plot written to " << c.plot << "\n";
  return ok ? 0 : 1;  // 1: refused (invalid_request: the message says why), not converged
}

int run_calibrate_sample(const CalibrationCommands& c, const RobotChoice& choice) {
  const RobotDescription nominal = chosen_robot(choice);
  SampleOptions o;
  o.seed = c.seed;
  o.position_noise = c.noise;
  o.orientation_noise = c.orientation_noise;
  o.true_function = c.true_function;
  const RobotDescription commanding = c.commanded_by.empty() ? nominal : load_robot_file(c.commanded_by);
  std::string text;
  std::size_t rows = 0;
  if (c.kind == "calibration") {
    const Measurements m = calibration_sample(nominal, o);
    text = measurements_csv(m);
    rows = m.planar.size() + m.cdr.size();
  } else if (c.kind == "poses") {
    const auto p = pose_sample(nominal, commanding, c.repeats, o);
    text = pose_rows_csv(p);
    rows = p.size();
  } else {
    PlanOptions plan;
    plan.spec_file = c.plan;
    if (c.plan.empty()) plan.circle = "0,0,0.05";  // the paper's 50 mm circle at 50 mm/s
    if (c.plan.empty()) {
      plan.v_max = 0.05;
      plan.a_max = 0.25;
    }
    const auto p = path_sample(nominal, commanding, plan_spec(plan), o);
    text = path_rows_csv(p);
    rows = p.size();
  }
  write_text(c.out, text);
  if (!c.truth_out.empty()) {
    nlohmann::json t = nlohmann::json::parse(describe_json(sample_truth(nominal, o), -1));
    t.erase("source");
    write_text(c.truth_out, t.dump(2) + "\n");
  }
  if (choice.json) {
    std::cout << json{{"robot", nominal.name}, {"command", "calibrate-sample"}, {"kind", c.kind}, {"rows", rows},
                      {"seed", c.seed}, {"out", c.out}, {"sha256", sha256_hex(text)}}
                     .dump()
              << std::endl;
  } else {
    std::cout << nominal.name << " calibrate-sample: " << rows << " " << (c.kind == "poses" ? "pose" : c.kind) << " rows (seed " << c.seed
              << ") written to " << c.out << "\n";
    if (!c.truth_out.empty()) std::cout << "  the true robot written to " << c.truth_out << "\n";
  }
  return 0;
}

}  // namespace contimo::cli
