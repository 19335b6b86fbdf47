// calibrate(): checks the data, runs the planar robot's two steps (or the CDR's fit), selects the Table I family
// and collects the figures. Progress: step 1 is 13 of 15 parts (one per family), step 2 the rest.
#include <algorithm>
#include <cmath>

#include "contimo/actuation_function.hpp"
#include "contimo/calibration.hpp"
#include "fit_report.hpp"
#include "planar_fit.hpp"

namespace contimo {
// Defined in cdr_fit.cpp.
CalibrationResult calibrate_cdr(const RobotDescription& nominal, const Measurements& data,
                                const CalibrationOptions& options, const CalibrationProgress& progress);

namespace {

CalibrationResult finish(CalibrationResult r, Status s, std::string message) {
  r.status = s;
  r.message = std::move(message);
  return r;
}

void split_stats(const std::vector<PoseError>& pairs, const std::vector<Split>& splits, bool planar, ErrorStats& train,
                 ErrorStats& test) {
  std::vector<PoseError> a, b;
  for (std::size_t i = 0; i < pairs.size(); ++i) (splits[i] == Split::train ? a : b).push_back(pairs[i]);
  train = error_stats(a, planar);
  test = error_stats(b, planar);
}

CalibrationResult calibrate_planar(const RobotDescription& nominal, const Measurements& data,
                                   const CalibrationOptions& options, const CalibrationProgress& progress) {
  CalibrationResult r;
  r.robot = RobotType::planar;
  const PlanarParams& p = nominal.planar();
  const auto& rows = data.planar;
  int train = 0, test = 0, with_joints = 0;
  for (const PlanarRow& row : rows) {
    (row.split == Split::train ? train : test) += 1;
    with_joints += row.split == Split::train && (row.m[0] || row.m[1] || row.m[2]);
  }
  if (train == 0) return finish(r, Status::invalid_request, "the measurements have no train rows");
  if (with_joints == 0)
    return finish(r, Status::invalid_request,
                  "step 1 needs the tracked joint positions M_i (columns m1x,m1y,m2x,m2y,m3x,m3y) on train rows; "
                  "no train row has them");
  if (options.function == 0 && test == 0)
    return finish(r, Status::invalid_request,
                  "choosing the Table I function (--function auto) needs test rows; give test rows or a function");
  if (options.function < 0 || options.function > actuation::kFamilies)
    return finish(r, Status::invalid_request, "function must be 0 (auto) or 1..13");

  // Step 1 for every family (Table I's analogue).
  std::vector<std::array<planar_fit::ChainFit, 3>> chains(actuation::kFamilies + 1);
  for (int f = 1; f <= actuation::kFamilies; ++f) {
    if (progress && !progress((f - 1) / 15.0)) return finish(r, Status::cancelled, "cancelled");
    r.functions.push_back(planar_fit::fit_function(p, rows, f, options, chains[static_cast<std::size_t>(f)]));
  }
  int selected = options.function;
  if (selected == 0) {
    double best = 1e300;
    for (const FunctionFit& f : r.functions)
      if (f.usable && f.rms_test < best) {
        best = f.rms_test;
        selected = f.index;
      }
    if (selected == 0) {
      // Nothing usable: say why, naming the unidentifiable parameters of a rank-deficient family if any.
      std::string why;
      for (const FunctionFit& f : r.functions) {
        why += "\n  function " + std::to_string(f.index) + ": " + f.note;
        for (const auto& c : chains[static_cast<std::size_t>(f.index)])
          for (const std::string& w : c.weak)
            if (std::find(r.unidentifiable.begin(), r.unidentifiable.end(), w) == r.unidentifiable.end())
              r.unidentifiable.push_back(w);
      }
      return finish(r, Status::invalid_request, "step 1: no Table I function can be determined from these data:" + why);
    }
  } else {
    const FunctionFit& f = r.functions[static_cast<std::size_t>(selected - 1)];
    const auto& fc = chains[static_cast<std::size_t>(selected)];
    const bool fitted = fc[0].fitted && fc[1].fitted && fc[2].fitted;
    const bool deficient = fc[0].rank_deficient || fc[1].rank_deficient || fc[2].rank_deficient;
    for (const auto& c : fc) r.unidentifiable.insert(r.unidentifiable.end(), c.weak.begin(), c.weak.end());
    if (!fitted || deficient || (!f.usable && f.note.find("increase") != std::string::npos))
      return finish(r, Status::invalid_request, "step 1, function " + std::to_string(selected) + ": " + f.note);
  }
  r.selected_function = selected;
  const FunctionFit& chosen = r.functions[static_cast<std::size_t>(selected - 1)];
  r.parameters = chosen.parameters;

  // Step 2 on the platform poses, with step 1 fixed.
  if (progress && !progress(13.0 / 15.0)) return finish(r, Status::cancelled, "cancelled");
  RobotDescription d = nominal;
  d.params = planar_fit::with_step1(p, selected, chains[static_cast<std::size_t>(selected)]);
  const planar_fit::Step2 s2 = planar_fit::fit_platform(d, rows, options);
  if (!s2.ok) {
    r.unidentifiable = s2.weak;
    return finish(r, Status::invalid_request, s2.message);
  }
  PlanarParams& dp = std::get<PlanarParams>(d.params);
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string t = std::to_string(i + 1);
    dp.chains[i].joint_radius = s2.joint_radius[i];
    dp.chains[i].joint_angle = s2.joint_angle[i];
    r.parameters.push_back({"r_p," + t, s2.joint_radius[i], s2.std_errors[2 * i], p.chains[i].joint_radius});
    r.parameters.push_back({"theta_p," + t, s2.joint_angle[i], s2.std_errors[2 * i + 1], p.chains[i].joint_angle});
  }
  d.title = calibrated_title(nominal.title);
  r.calibrated = d;
  r.iterations = chosen.iterations + s2.iterations;
  r.converged = chosen.converged && s2.converged;

  // Figures before (the input robot) and after, on the platform poses.
  bool ok_before = true, ok_after = true;
  r.before_pairs = planar_fit::predict(nominal, rows, &ok_before);
  r.after_pairs = planar_fit::predict(d, rows, &ok_after);
  for (const PlanarRow& row : rows) r.pair_splits.push_back(row.split);
  split_stats(r.before_pairs, r.pair_splits, true, r.before_train, r.before_test);
  split_stats(r.after_pairs, r.pair_splits, true, r.after_train, r.after_test);
  if (progress) progress(1.0);
  std::string msg;
  if (!chosen.usable) msg = "function " + std::to_string(selected) + " was given although flagged: " + chosen.note;
  if (!ok_after) msg += std::string(msg.empty() ? "" : "; ") + "forward kinematics did not assemble for some rows";
  if (!r.converged)
    return finish(r, Status::not_converged,
                  "the least-squares fits stopped before convergence (" + std::to_string(r.iterations) + " iterations)");
  return finish(r, Status::ok, msg);
}

}  // namespace

CalibrationResult calibrate(const RobotDescription& nominal, const Measurements& data, const CalibrationOptions& options,
                            const CalibrationProgress& progress) {
  fit::quiet_solver_logging();
  CalibrationResult r;
  r.robot = nominal.type;
  if (data.robot != nominal.type)
    return finish(r, Status::invalid_request,
                  std::string("the measurements are for a ") + contimo::to_string(data.robot) + " robot, the robot '" +
                      nominal.name + "' is a " + contimo::to_string(nominal.type));
  CalibrationResult out = nominal.type == RobotType::planar ? calibrate_planar(nominal, data, options, progress)
                                                            : calibrate_cdr(nominal, data, options, progress);
  out.measurements = data.source;
  out.measurements_sha256 = data.sha256;
  return out;
}

}  // namespace contimo
