#include "contimo/design_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace contimo {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;

const std::vector<std::string>& known_names(RobotType t) {
  static const std::vector<std::string> cdr{"alpha", "L"}, planar{"r_base"};
  return t == RobotType::cdr ? cdr : planar;
}

void set_cdr(CdrParams& p, const std::string& name, double v, CdrHold hold) {
  if (name == "alpha") {
    if (!(v > 0.0 && v < kPi / 2)) throw std::invalid_argument("alpha must lie in (0, pi/2) rad");
    // The sliders' lowest horizontal distance from the axis (d_op,min) and their travel stay the file's.
    const double d_op = p.q_min * std::cos(p.inclination), travel = p.q_max - p.q_min;
    p.inclination = v;
    p.chain_inclination = {v, v, v};
    p.q_min = d_op / std::cos(v);
    p.q_max = p.q_min + travel;
  } else {  // "L"
    if (!(v > 0.0)) throw std::invalid_argument("L must be positive");
    if (hold == CdrHold::translator_length) {
      const double tube = p.tube_length + 2 * (p.joint_length - v);
      if (!(tube > 0.0)) throw std::invalid_argument("L leaves no tube within the translator's straight length");
      p.tube_length = tube;
    }
    p.joint_length = v;
  }
}

void set_planar(PlanarParams& p, double r) {
  if (!(r > 0.0)) throw std::invalid_argument("r_base must be positive");
  for (std::size_t i = 0; i < 3; ++i) {
    auto& b = p.chains[i].base;
    const double a = p.base_radius ? p.base_angle[i] : std::atan2(b[1], b[0]);
    b = {r * std::cos(a), r * std::sin(a)};
  }
  if (p.base_radius) p.base_radius = r;
}

}  // namespace

std::vector<double> DesignSweep::values() const {
  std::vector<double> out;
  if (!(std::isfinite(from) && std::isfinite(to) && step > 0.0) || to < from) return out;
  const double n = std::floor((to - from) / step + 1e-9);
  if (n > 100000) return out;
  for (int k = 0; k <= static_cast<int>(n); ++k) {
    // To 15 significant digits, so 0.04 + 20 * 0.001 is 0.06 and not 0.060000000000000005.
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.15g", from + k * step);
    out.push_back(std::strtod(buf, nullptr));
  }
  return out;
}

std::vector<std::vector<double>> design_grid(const RobotDescription& base, const DesignStudyRequest& r,
                                             std::string& problem) {
  const auto& names = known_names(base.type);
  std::vector<std::vector<double>> grid{{}};
  if (r.sweeps.empty() || r.sweeps.size() > names.size()) {
    problem = "give one or two sweeps for cdr (alpha, L) and one for planar (r_base)";
    return {};
  }
  for (std::size_t k = 0; k < r.sweeps.size(); ++k) {
    const DesignSweep& s = r.sweeps[k];
    if (std::find(names.begin(), names.end(), s.name) == names.end()) {
      problem = "unknown design parameter '" + s.name + "' for this robot (known: " + names[0] +
                (names.size() > 1 ? ", " + names[1] : "") + ")";
      return {};
    }
    for (std::size_t j = 0; j < k; ++j)
      if (r.sweeps[j].name == s.name) {
        problem = "design parameter '" + s.name + "' swept twice";
        return {};
      }
    const std::vector<double> v = s.values();
    if (v.empty()) {
      problem = "sweep '" + s.name + "' needs finite from <= to and a positive step (at most 100000 values)";
      return {};
    }
    std::vector<std::vector<double>> next;
    for (const auto& g : grid)
      for (double x : v) {
        next.push_back(g);
        next.back().push_back(x);
      }
    grid = std::move(next);
  }
  if (grid.size() > 100000) {
    problem = "a study has at most 100000 designs";
    return {};
  }
  return grid;
}

RobotDescription design_variant(const RobotDescription& base, const DesignStudyRequest& r,
                                const std::vector<double>& values) {
  RobotDescription d = base;
  if (d.type == RobotType::cdr) {
    CdrInterference& in = std::get<CdrParams>(d.params).interference;
    if (r.structural) in.structural = *r.structural;
    if (r.workspace_box) in.workspace_box = *r.workspace_box;
  }
  for (std::size_t k = 0; k < r.sweeps.size() && k < values.size(); ++k) {
    if (d.type == RobotType::cdr) set_cdr(std::get<CdrParams>(d.params), r.sweeps[k].name, values[k], r.hold);
    else set_planar(std::get<PlanarParams>(d.params), values[k]);
  }
  return d;
}

DesignPoint evaluate_design(const RobotDescription& base, const DesignStudyRequest& r, const std::vector<double>& values,
                            const std::atomic<bool>* cancel) {
  DesignPoint out;
  out.values = values;
  try {
    if (r.measure) {
      out = r.measure(design_variant(base, r, values), cancel);
      out.values = values;
      return out;
    }
    const auto model = make_model(design_variant(base, r, values));
    WorkspaceRequest w;
    w.resolution = r.resolution;
    w.phi = r.phi;
    w.interference = r.interference;
    w.threads = 1;
    if (r.max_cells > 0) {
      const std::uint64_t cells = workspace_cells(*model, w);
      if (cells > r.max_cells) {
        out.status = Status::invalid_request;
        out.message = "the design's grid of " + std::to_string(cells) + " cells is more than the limit of " +
                      std::to_string(r.max_cells) + " cells; use a coarser resolution";
        return out;
      }
    }
    const WorkspaceResult res = analyse_workspace(*model, w, cancel);
    out.status = res.status;
    out.message = res.message;
    out.measure = res.measure;
    out.cells = res.count;
    out.rejected_by_interference = res.rejected_by_interference;
    if (res.status == Status::ok && res.robot == RobotType::planar) out.boundary = res.boundary();
  } catch (const std::exception& e) {
    out.status = Status::invalid_request;
    out.message = e.what();
  }
  return out;
}

int design_optimum(const std::vector<DesignPoint>& designs) {
  int best = -1;
  for (std::size_t i = 0; i < designs.size(); ++i)
    if (designs[i].status == Status::ok && (best < 0 || designs[i].measure > designs[static_cast<std::size_t>(best)].measure))
      best = static_cast<int>(i);
  return best;
}

DesignStudyResult run_design_study(const RobotDescription& base, const DesignStudyRequest& r,
                                   const std::atomic<bool>* cancel, const DesignProgressFn& progress) {
  const auto t0 = Clock::now();
  DesignStudyResult out;
  out.robot = base.type;
  for (const DesignSweep& s : r.sweeps) out.names.push_back(s.name);
  if (!(r.resolution >= 1e-4 && r.resolution <= 0.1) || !std::isfinite(r.phi) || r.threads < 1 || r.threads > 64) {
    out.message = "resolution must be in [0.0001, 0.1] m, phi finite and threads in [1, 64]";
    return out;
  }
  if (r.slice_count < 1 || r.slice_index >= r.slice_count) {
    out.message = "slice " + std::to_string(r.slice_index) + " of " + std::to_string(r.slice_count) + " does not exist";
    return out;
  }
  const auto whole = design_grid(base, r, out.message);
  if (whole.empty()) return out;
  // This slice's designs; with one slice, all of them.
  std::vector<std::size_t> index;
  std::vector<std::vector<double>> grid;
  for (std::size_t i = r.slice_index; i < whole.size(); i += r.slice_count) {
    index.push_back(i);
    grid.push_back(whole[i]);
  }
  out.designs.resize(grid.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  auto work = [&] {
    // Designs are handed out one by one (their costs differ a lot), each written to its own slot.
    for (std::size_t i = next++; i < grid.size() && !stop.load(); i = next++) {
      out.designs[i] = evaluate_design(base, r, grid[i], &stop);
      out.designs[i].index = index[i];
      ++done;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < r.threads; ++t) pool.emplace_back(work);
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto last = Clock::now();
  std::size_t reported = static_cast<std::size_t>(-1);
  while (done.load() < grid.size() && !stop.load()) {  // an empty slice (more slices than designs) skips this
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (cancel && cancel->load()) stop = true;
    if (progress && (done.load() != reported || Clock::now() - last >= std::chrono::milliseconds(250))) {
      reported = done.load();
      progress(reported, grid.size(), elapsed());
      last = Clock::now();
    }
  }
  for (std::thread& t : pool) t.join();
  out.elapsed_s = elapsed();
  if (progress) progress(done.load(), grid.size(), out.elapsed_s);
  if (done.load() < grid.size() || std::any_of(out.designs.begin(), out.designs.end(), [](const DesignPoint& d) {
        return d.status == Status::cancelled;
      })) {
    out.status = Status::cancelled;
    out.message = "cancelled after " + std::to_string(done.load()) + " of " + std::to_string(grid.size()) + " designs";
    out.designs.clear();
    return out;
  }
  out.optimum = design_optimum(out.designs);
  out.status = Status::ok;
  return out;
}

}  // namespace contimo

namespace contimo {

DesignStudyResult merge_design_slices(const std::vector<DesignStudyResult>& slices, std::size_t total) {
  DesignStudyResult out;
  out.status = Status::internal;
  if (slices.empty()) {
    out.message = "no slices to merge";
    return out;
  }
  out.robot = slices.front().robot;
  out.names = slices.front().names;
  std::vector<const DesignPoint*> at(total, nullptr);
  for (const DesignStudyResult& s : slices) {
    if (s.status != Status::ok || s.robot != out.robot || s.names != out.names) {
      out.message = "the slices are not of one completed study";
      return out;
    }
    out.elapsed_s = std::max(out.elapsed_s, s.elapsed_s);
    for (const DesignPoint& d : s.designs) {
      if (d.index >= total || at[d.index] || d.values.size() != out.names.size()) {
        out.message = "design " + std::to_string(d.index) + " is out of range, repeated or malformed";
        return out;
      }
      at[d.index] = &d;
    }
  }
  for (std::size_t i = 0; i < total; ++i) {
    if (!at[i]) {
      out.message = "design " + std::to_string(i) + " of " + std::to_string(total) + " is missing";
      out.designs.clear();
      return out;
    }
    out.designs.push_back(*at[i]);
  }
  out.optimum = design_optimum(out.designs);
  out.status = Status::ok;
  return out;
}

}  // namespace contimo
