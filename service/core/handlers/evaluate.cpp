// evaluate on a solver thread: accuracy from measurements (ISO 9283 pose accuracy and repeatability, or path
// accuracy against a plan), as `contimo evaluate --local` computes it. Input: JSON in motion_spec (the CSV text,
// its file name, the motion spec for path rows); answer: {"report": the keys of `contimo evaluate --json`,
// "pairs": the error vectors for plots} in Reply.description. Heavy, like plan: a path row set plans a motion.
#include <algorithm>
#include <stdexcept>

#include "contimo/calibration_report.hpp"
#include "contimo/evaluation.hpp"
#include "contimo/trajectory.hpp"
#include "contimo_wire/calibration_wire.hpp"
#include "handlers.hpp"

namespace contimo::service {
namespace {

class EvaluateHandler final : public Handler {
 public:
  explicit EvaluateHandler(HandlerContext c) : c_(c) {}
  Where where() const override { return Where::solver; }
  bool heavy() const override { return true; }
  std::optional<Refusal> validate(const Work& work) const override {
    if (auto unknown = unknown_robot(work)) return unknown;
    const RobotModel& model = *work.robots->find(work.request.robot());
    if (model.type() != RobotType::planar)
      return Refusal{wire::Code::invalid_request, "evaluate: pose and path rows are planar poses (x, y, phi); robot '" +
                                                      model.name() + "' is a CDR"};
    return std::nullopt;
  }

  void handle(std::size_t, const Work& work, contimo_msgs::Reply& reply) override {
    const auto t0 = Clock::now();
    try {
      reply.description(evaluate(work).dump());
      reply.status(static_cast<int32_t>(wire::Code::ok));
    } catch (const MeasurementError& e) {  // "file:line:column: problem"
      refuse(reply, std::string("evaluate: ") + e.what());
    } catch (const std::exception& e) {  // no rows, a failed plan, a malformed motion spec (the key named)
      refuse(reply, std::string("evaluate: ") + e.what());
    }
    reply.solve_time_us(us_since(t0));
  }

 private:
  static void refuse(contimo_msgs::Reply& reply, std::string message) {
    reply.status(static_cast<int32_t>(wire::Code::invalid_request));
    reply.message(std::move(message));
  }

  nlohmann::json evaluate(const Work& work) const {
    wire::EvaluateInput in;
    if (auto problem = wire::parse_evaluate_input(work.request.motion_spec(), &in)) throw std::invalid_argument(*problem);
    const RobotModel& model = *work.robots->find(work.request.robot());
    const double ref = model.description().planar().mean(&PlanarChain::segment_length);
    const std::string layout = evaluation_layout(in.measurements);
    if (layout == "pose") {
      const std::vector<PoseRow> rows = parse_pose_rows(in.measurements, in.source);
      std::vector<PoseError> pairs;
      for (const PoseRow& r : rows) pairs.push_back({r.commanded, r.measured});
      return {{"report", pose_evaluation_report(evaluate_poses(rows, ref))}, {"pairs", pairs_json(pairs)}};
    }
    if (layout == "path") {
      if (in.plan.empty()) throw std::invalid_argument("path rows (t,x,y,phi) need the motion spec they followed ('plan')");
      MotionSpec spec = parse_motion_spec(in.plan);
      spec.max_samples = std::min(spec.max_samples, c_.config.max_plan_samples);  // bounded work, as plan
      const Trajectory plan = plan_trajectory(model, spec);
      const PathEvaluation e = evaluate_path(parse_path_rows(in.measurements, in.source), plan, ref);
      return {{"report", path_evaluation_report(e, plan)}, {"pairs", pairs_json(e.pairs)}};
    }
    throw MeasurementError(in.source + ":1:1: the header has neither 'target' (pose rows: target,x_cmd,y_cmd,phi_cmd,x,y,phi) "
                           "nor 't' (path rows: t,x,y,phi)");
  }

  HandlerContext c_;
};

}  // namespace

std::unique_ptr<Handler> make_evaluate_handler(HandlerContext c) { return std::make_unique<EvaluateHandler>(c); }

}  // namespace contimo::service
