// libcontimo-local-solvers.so: the Ipopt and Ceres solves of `contimo --local` (local_solvers.hpp).
#include "local_solvers.hpp"

namespace {

using namespace contimo;

ConstrainedIkResult constrained_ik(const RobotDescription& robot, const ConstrainedIkRequest& request) {
  const std::unique_ptr<RobotModel> model = make_model(robot);
  return ConstrainedIk(*model).solve(request);
}

CalibrationResult calibrate(const RobotDescription& nominal, const Measurements& data, const CalibrationOptions& options,
                            const CalibrationProgress& progress) {
  return contimo::calibrate(nominal, data, options, progress);
}

const cli::LocalSolverTable table{cli::local_solvers_version, &constrained_ik, &calibrate};

}  // namespace

extern "C" __attribute__((visibility("default"))) const contimo::cli::LocalSolverTable* contimo_local_solvers() {
  return &table;
}
