#include <chrono>
#include <stdexcept>

#include "backend.hpp"
#include "contimo/robot_registry.hpp"
#ifdef CONTIMO_WITH_KINETOSTATIC
#include "contimo/loaded_robot_model.hpp"
#endif

namespace contimo::cli {
namespace {

class LocalBackend final : public Backend {
 public:
  LocalBackend(const std::string& dir, const std::string& file) {
    if (!file.empty()) extra_ = make_model(load_robot_file(file));
    if (!file.empty() && dir.empty()) return;  // an explicit file alone needs no directory
    registry_ = RobotRegistry::load_directory(dir.empty() ? default_robot_dir() : dir);
  }

  Timed ik(const std::string& robot, const IkRequest& r) override {
    const RobotModel& m = model(robot);
    const auto t0 = std::chrono::steady_clock::now();
    Solution s = m.ik(r);
    return {std::move(s), elapsed_us(t0)};
  }
  Timed fk(const std::string& robot, const FkRequest& r) override {
    const RobotModel& m = model(robot);
    const auto t0 = std::chrono::steady_clock::now();
    Solution s = m.fk(r);
    return {std::move(s), elapsed_us(t0)};
  }
  RobotDescription describe(const std::string& robot) override { return model(robot).description(); }
  Trajectory plan(const std::string& robot, const MotionSpec& spec) override {
#ifdef CONTIMO_WITH_KINETOSTATIC
    if (spec.model == MotionModel::kinetostatic) {
      const KinetostaticModel loaded(model(robot).description());
      return plan_loaded_trajectory(loaded, spec);
    }
#endif
    return plan_trajectory(model(robot), spec);  // refuses a kinetostatic spec, saying why
  }

 private:
  static double elapsed_us(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
  const RobotModel& model(const std::string& name) const {
    if (extra_ && (name.empty() || extra_->name() == name)) return *extra_;
    if (const RobotModel* m = registry_.find(name)) return *m;
    std::string known;
    for (const auto& n : registry_.names()) known += (known.empty() ? "" : ", ") + n;
    if (extra_) known += (known.empty() ? "" : ", ") + extra_->name();
    throw std::runtime_error("unknown robot '" + name + "' (known: " + known + ")");
  }

  RobotRegistry registry_;
  std::unique_ptr<RobotModel> extra_;
};

}  // namespace

std::unique_ptr<Backend> make_local_backend(const std::string& dir, const std::string& file) {
  return std::make_unique<LocalBackend>(dir, file);
}

}  // namespace contimo::cli
