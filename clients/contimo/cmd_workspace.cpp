#include "cmd_workspace.hpp"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "contimo/workspace.hpp"
#include "contimo_cli/json_output.hpp"
#include "stop_signal.hpp"

namespace contimo::cli {
namespace {

constexpr double kPaperVolumeMm3 = 9.47e7;  // CDR paper §2.2

// Ctrl-C, SIGTERM (kill, a supervisor, a container stop) and SIGHUP (the terminal closed) cancel the analysis
// (the daemon's job, or the local one) instead of killing the process, so a daemon job does not go on computing
// for nobody. (A SIGKILLed client's job is cancelled by the daemon when the client's participant is gone.)
std::atomic<bool> g_interrupted{false};
void on_stop_signal(int) { g_interrupted.store(true); }
void install_sigint() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

void progress_bar(const WorkspaceProgress& p) { progress_line(p.fraction(), p.elapsed_s); }

std::string svg_path(const std::string& csv) {
  const auto dot = csv.rfind('.');
  const auto slash = csv.rfind('/');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_ext ? csv.substr(0, dot) : csv) + ".svg";
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  if (!(f << text)) throw std::runtime_error("cannot write " + path);
}

}  // namespace

CLI::App* add_workspace_command(CLI::App& app, WorkspaceOptions& o) {
  auto* w = app.add_subcommand("workspace", "Workspace analysis (a daemon job, or this process with --local): CDR volume, planar area at --phi");
  w->add_option("--resolution", o.resolution, "Grid spacing [m] (default 0.005 for cdr, 0.001 for planar)")
      ->check(CLI::Range(1e-4, 0.1));
  w->add_option("--phi", o.phi, "Planar: platform orientation [rad]")->capture_default_str();
  w->add_option("--interference", o.interference, "CDR tube interference constraint: on, off or both (compare)")
      ->check(CLI::IsMember({"on", "off", "both"}))->capture_default_str();
  w->add_option("--out", o.out, "Write the points (CDR) or boundary (planar) as CSV here, and an SVG beside it");
  w->add_option("--threads", o.threads, "Threads for the grid")->check(CLI::Range(1, 64))->capture_default_str();
  w->fallthrough();
  return w;
}

int run_workspace(Backend& backend, const std::string& robot, const WorkspaceOptions& o, bool json, bool local) {
  // The model is built here for its type and name even without --local: the daemon serves the same files.
  const std::unique_ptr<RobotModel> model = make_model(backend.describe(robot));
  const bool cdr = model->type() == RobotType::cdr;
  install_sigint();
  WorkspaceRequest req;
  req.resolution = o.resolution.value_or(cdr ? 0.005 : 0.001);
  req.phi = o.phi;
  req.threads = o.threads;
  std::vector<bool> modes{o.interference != "off"};
  if (o.interference == "both") modes = {true, false};
  std::vector<WorkspaceResult> results;
  for (bool inter : modes) {
    req.interference = inter;
    WorkspaceResult w = local ? analyse_workspace(*model, req, &g_interrupted, progress_bar)
                              : backend.workspace(robot, req, progress_bar, &g_interrupted);
    end_progress_line();
    if (g_interrupted.load()) {
      std::fprintf(stderr, "contimo: workspace cancelled (Ctrl-C)\n");
      return 130;
    }
    if (w.status != Status::ok) throw std::runtime_error("workspace: " + w.message);
    results.push_back(std::move(w));
  }
  const WorkspaceResult& w = results.front();
  nlohmann::json report = workspace_object(model->name(), cdr, req.resolution, results);
  if (!o.out.empty()) {
    write_file(o.out, workspace_csv(w));
    write_file(svg_path(o.out), workspace_svg(w));
    report["csv"] = o.out;
    report["svg"] = svg_path(o.out);
  }
  if (json) {
    std::cout << report.dump() << std::endl;
    return 0;
  }
  if (cdr) {
    for (const WorkspaceResult& r : results)
      std::printf("cdr workspace: %.4g mm^3 (%zu cells of %g mm, interference %s, %zu cells excluded by it), "
                  "%.1f%% of the CDR paper's 9.47e7 mm^3, %.2f s\n",
                  r.measure * 1e9, r.count, r.resolution * 1000, r.interference ? "on" : "off",
                  r.rejected_by_interference, 100.0 * r.measure * 1e9 / kPaperVolumeMm3, r.elapsed_s);
    if (results.size() == 2)
      std::printf("interference changes the volume by %.3g mm^3 (%.2f%%)\n",
                  (results[0].measure - results[1].measure) * 1e9,
                  100.0 * (results[0].measure - results[1].measure) / results[1].measure);
  } else {
    std::printf("planar workspace at phi = %g rad: %.6g mm^2 (%zu cells of %g mm, %zu boundary cells), %.2f s\n",
                w.phi, w.measure * 1e6, w.count, w.resolution * 1000, w.boundary().size(), w.elapsed_s);
  }
  if (!o.out.empty()) std::printf("wrote %s and %s\n", o.out.c_str(), svg_path(o.out).c_str());
  return 0;
}

}  // namespace contimo::cli
