// The CDR's geometric calibration: guideway inclinations alpha_i and azimuths beta_i, slider offsets o_i, joint
// length L, tube length D and platform radius r (one for all attachments) from platform positions through the
// model's FK, by bounded least squares (Ceres, central differences of the FK).
#include <ceres/ceres.h>

#include <cmath>

#include "contimo/calibration.hpp"
#include "contimo/robot_model.hpp"
#include "fit_report.hpp"

namespace contimo {
namespace {

RobotDescription with_geometry(const RobotDescription& nominal, const double* const chains[3], const double* shared) {
  RobotDescription d = nominal;
  CdrParams& p = std::get<CdrParams>(d.params);
  for (std::size_t i = 0; i < 3; ++i) {
    p.chain_inclination[i] = chains[i][0];
    p.azimuth[i] = chains[i][1];
    p.slider_offset[i] = chains[i][2];
    p.attach_radius[i] = shared[2];
  }
  p.inclination = p.chain_inclination[0] + ((p.chain_inclination[1] - p.chain_inclination[0]) +
                                            (p.chain_inclination[2] - p.chain_inclination[0])) / 3.0;
  p.joint_length = shared[0];
  p.tube_length = shared[1];
  return d;
}

struct PositionResiduals {
  const RobotDescription* nominal;
  const std::vector<const CdrRow*>* rows;

  bool operator()(const double* c1, const double* c2, const double* c3, const double* shared, double* r) const {
    const double* chains[3] = {c1, c2, c3};
    const auto model = make_model(with_geometry(*nominal, chains, shared));
    for (std::size_t k = 0; k < rows->size(); ++k) {
      const CdrRow& row = *(*rows)[k];
      const Solution s = model->fk(FkRequest{row.q, FkInput::actuation, row.position});
      if (s.status == Status::not_converged || s.status == Status::invalid_request) return false;
      for (int j = 0; j < 3; ++j) r[3 * k + static_cast<std::size_t>(j)] = s.pose(j) - row.position(j);
    }
    return true;
  }
};

std::vector<PoseError> predict(const RobotDescription& robot, const std::vector<CdrRow>& rows) {
  const auto model = make_model(robot);
  std::vector<PoseError> out;
  for (const CdrRow& row : rows)
    out.push_back({row.position, model->fk(FkRequest{row.q, FkInput::actuation, row.position}).pose});
  return out;
}

void split_stats(const std::vector<PoseError>& pairs, const std::vector<Split>& splits, ErrorStats& train, ErrorStats& test) {
  std::vector<PoseError> a, b;
  for (std::size_t i = 0; i < pairs.size(); ++i) (splits[i] == Split::train ? a : b).push_back(pairs[i]);
  train = error_stats(a, false);
  test = error_stats(b, false);
}

}  // namespace

CalibrationResult calibrate_cdr(const RobotDescription& nominal, const Measurements& data,
                                const CalibrationOptions& options, const CalibrationProgress& progress) {
  CalibrationResult r;
  r.robot = RobotType::cdr;
  r.status = Status::invalid_request;
  std::vector<const CdrRow*> train;
  for (const CdrRow& row : data.cdr)
    if (row.split == Split::train) train.push_back(&row);
  constexpr int kUnknowns = 12;
  if (static_cast<int>(train.size()) < kUnknowns) {
    r.message = "the CDR fit has " + std::to_string(kUnknowns) + " unknowns and needs at least as many train rows, got " +
                std::to_string(train.size());
    return r;
  }
  if (progress && !progress(0.0)) {
    r.status = Status::cancelled;
    r.message = "cancelled";
    return r;
  }
  const CdrParams& p = nominal.cdr();
  double chains[3][3], shared[3] = {p.joint_length, p.tube_length, p.attach_radius[0]};
  for (std::size_t i = 0; i < 3; ++i) {
    chains[i][0] = p.chain_inclination[i];
    chains[i][1] = p.azimuth[i];
    chains[i][2] = p.slider_offset[i];
  }
  ceres::Problem problem;
  auto* cost = new ceres::NumericDiffCostFunction<PositionResiduals, ceres::CENTRAL, ceres::DYNAMIC, 3, 3, 3, 3>(
      new PositionResiduals{&nominal, &train}, ceres::TAKE_OWNERSHIP, static_cast<int>(3 * train.size()));
  problem.AddResidualBlock(cost, nullptr, chains[0], chains[1], chains[2], shared);
  for (std::size_t i = 0; i < 3; ++i) {  // keep the guideways near their design: a fit may not swap chains
    problem.SetParameterLowerBound(chains[i], 0, p.chain_inclination[i] - 0.2);
    problem.SetParameterUpperBound(chains[i], 0, p.chain_inclination[i] + 0.2);
    problem.SetParameterLowerBound(chains[i], 1, p.azimuth[i] - 0.3);
    problem.SetParameterUpperBound(chains[i], 1, p.azimuth[i] + 0.3);
    problem.SetParameterLowerBound(chains[i], 2, -0.05);
    problem.SetParameterUpperBound(chains[i], 2, 0.05);
  }
  for (int k = 0; k < 3; ++k) {
    problem.SetParameterLowerBound(shared, k, 0.5 * shared[k]);
    problem.SetParameterUpperBound(shared, k, 1.5 * shared[k]);
  }
  ceres::Solver::Summary summary;
  ceres::Solve(fit::solver_options(options.max_iterations), &problem, &summary);
  r.iterations = static_cast<int>(summary.iterations.size()) - 1;
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  if (!summary.IsSolutionUsable()) {
    r.message = "the CDR fit failed: " + summary.message;
    return r;
  }
  std::vector<std::string> names;
  for (int i = 1; i <= 3; ++i)
    for (const char* n : {"alpha_", "beta_", "slider_offset_"}) names.push_back(n + std::to_string(i));
  for (const char* n : {"L", "D", "r"}) names.emplace_back(n);
  const fit::Diagnosis d =
      fit::diagnose(problem, {{chains[0], 3}, {chains[1], 3}, {chains[2], 3}, {shared, 3}}, options.rank_tolerance,
                    options.ill_conditioned);
  if (!d.weak.empty() || !d.covariance_ok) {
    for (int w : d.weak) r.unidentifiable.push_back(names[static_cast<std::size_t>(w)]);
    r.message = std::string(d.weak.empty() ? "ill-conditioned" : "rank-deficient") + " Jacobian (1/cond " + fit::sci(d.reciprocal_condition) +
                "): the positions cannot determine " + (r.unidentifiable.empty() ? std::string("the geometry") : fit::weak_names(d, names));
    return r;
  }
  const double* cp[3] = {chains[0], chains[1], chains[2]};
  r.calibrated = with_geometry(nominal, cp, shared);
  r.calibrated.title = calibrated_title(nominal.title);
  const double nominal_values[12] = {p.chain_inclination[0], p.azimuth[0], p.slider_offset[0],
                                     p.chain_inclination[1], p.azimuth[1], p.slider_offset[1],
                                     p.chain_inclination[2], p.azimuth[2], p.slider_offset[2],
                                     p.joint_length,         p.tube_length, p.attach_radius[0]};
  for (std::size_t k = 0; k < 12; ++k) {
    const double v = k < 9 ? chains[k / 3][k % 3] : shared[k - 9];
    r.parameters.push_back({names[k], v, d.std_errors[k], nominal_values[k]});
  }
  r.before_pairs = predict(nominal, data.cdr);
  r.after_pairs = predict(r.calibrated, data.cdr);
  for (const CdrRow& row : data.cdr) r.pair_splits.push_back(row.split);
  split_stats(r.before_pairs, r.pair_splits, r.before_train, r.before_test);
  split_stats(r.after_pairs, r.pair_splits, r.after_train, r.after_test);
  if (progress) progress(1.0);
  r.status = r.converged ? Status::ok : Status::not_converged;
  r.message = r.converged ? "" : "the fit stopped before convergence (" + std::to_string(r.iterations) + " iterations)";
  return r;
}

}  // namespace contimo
