#pragma once
//! The solver entry point: one RobotModel per robot description.

#include <memory>

#include "contimo/robot_description.hpp"
#include "contimo/types.hpp"

namespace contimo {

//! Kinematics of one robot. Immutable after construction, so one instance may serve many threads.
//! Non-virtual interface: the base validates requests, the robot family solves them.
class RobotModel {
 public:
  virtual ~RobotModel() = default;
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  //! Inverse kinematics. Never throws; the status says what happened.
  Solution ik(const IkRequest& request) const;
  //! Forward kinematics. Never throws; the status says what happened.
  Solution fk(const FkRequest& request) const;

  const RobotDescription& description() const { return description_; }
  const std::string& name() const { return description_.name; }
  RobotType type() const { return description_.type; }

 protected:
  explicit RobotModel(RobotDescription description) : description_(std::move(description)) {}
  virtual void do_ik(const IkRequest& request, Solution& out) const = 0;
  virtual void do_fk(const FkRequest& request, Solution& out) const = 0;
  virtual bool supports(FkInput kind) const = 0;

 private:
  RobotDescription description_;
};

//! Builds the model for a description (CDR or planar).
std::unique_ptr<RobotModel> make_model(RobotDescription description);

}  // namespace contimo
