// Request validation (shared by both robot families) and model construction.
#include "contimo/robot_model.hpp"

#include "cdr_model.hpp"
#include "planar_model.hpp"

namespace contimo {
namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

Solution rejected(RobotType robot, std::string message) {
  Solution s;
  s.robot = robot;
  s.status = Status::invalid_request;
  s.message = std::move(message);
  return s;
}

}  // namespace

Solution RobotModel::ik(const IkRequest& request) const {
  if (!finite(request.target)) return rejected(type(), "ik: target has a NaN or infinite component");
  if (request.seed && !finite(*request.seed)) return rejected(type(), "ik: seed has a NaN or infinite component");
  Solution out;
  out.robot = type();
  do_ik(request, out);
  return out;
}

Solution RobotModel::fk(const FkRequest& request) const {
  if (!finite(request.input)) return rejected(type(), "fk: input has a NaN or infinite component");
  if (request.seed && !finite(*request.seed)) return rejected(type(), "fk: seed has a NaN or infinite component");
  if (!supports(request.kind))
    return rejected(type(), std::string("fk: curvature input is not defined for robot type '") + to_string(type()) +
                                "'; give the actuation");
  Solution out;
  out.robot = type();
  do_fk(request, out);
  return out;
}

std::unique_ptr<RobotModel> make_model(RobotDescription description) {
  if (description.type == RobotType::cdr) return std::make_unique<CdrModel>(std::move(description));
  return std::make_unique<PlanarModel>(std::move(description));
}

}  // namespace contimo
