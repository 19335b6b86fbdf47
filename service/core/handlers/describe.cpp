// describe: a robot's description (the robot file as the solver reads it), or the list of robots. Answered on
// the intake thread from the robot set's prepared texts: nothing to solve, nothing to queue behind.
#include <filesystem>

#include "handlers.hpp"

namespace contimo::service {
namespace {

class DescribeHandler final : public Handler {
 public:
  Where where() const override { return Where::intake; }
  std::optional<Refusal> validate(const Work& work) const override {
    if (work.request.robot().empty()) return std::nullopt;  // the list
    return unknown_robot(work);
  }
  void handle(std::size_t, const Work& work, contimo_msgs::Reply& reply) override {
    const RobotSet& robots = *work.robots;
    reply.status(static_cast<int32_t>(wire::Code::ok));
    const std::string& name = work.request.robot();
    if (name.empty()) {
      reply.description(robots.list_json());
      return;
    }
    reply.description(*robots.description(name));
    // The file's name, not its path: the daemon's directory layout is none of a client's business.
    reply.message(std::filesystem::path(robots.find(name)->description().source).filename().string());
  }
};

}  // namespace

std::unique_ptr<Handler> make_describe_handler() { return std::make_unique<DescribeHandler>(); }

}  // namespace contimo::service
