#pragma once
//! The planar robot's translational workspace by the planar paper's own method (§II-C, Fig. 4): each leg's
//! workspace from its discretised joint space (bending angle and the passive joint at M_i; the joint at P_i
//! follows from the platform orientation), an enclosing area per leg by a 2-D alpha shape, the points of every
//! leg's cloud that lie in all three leg shapes, and the alpha shape of those as the workspace. CGAL's
//! Alpha_shape_2 does the shapes; this library is apart from contimo::workspace so that only its users compile
//! CGAL. Pure C++, no DDS, never throws.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "contimo/design_study.hpp"
#include "contimo/robot_model.hpp"

namespace contimo {

struct AlphaWorkspaceRequest {
  double phi = 0.0;            //!< platform orientation [rad]
  //! Radius of the alpha disk [m]. The paper's "alpha = 5" read as 5 mm (its lengths are in mm; a radius, as
  //! MATLAB's alphaShape takes it); CGAL's parameter is the squared radius.
  double alpha = 0.005;
  double joint_step = 0.0174532925199432958;  //!< joint-space grid step of both joints [rad] (1 deg)
};

struct AlphaWorkspaceResult {
  Status status = Status::invalid_request;
  std::string message;
  double area = 0.0;                   //!< of the workspace's alpha shape [m^2]
  std::array<double, 3> leg_area{};    //!< of each leg's alpha shape [m^2]
  std::array<std::size_t, 3> leg_points{};  //!< joint-space samples within limits, per leg
  std::size_t points = 0;              //!< of the intersection cloud
  std::vector<Eigen::Vector2d> boundary;  //!< end points of the workspace shape's boundary edges (x, y) [m]
  double elapsed_s = 0.0;
};

//! The workspace of a planar robot at orientation request.phi; invalid_request for a CDR or a bad request,
//! cancelled when *cancel turns true.
AlphaWorkspaceResult planar_alpha_workspace(const RobotModel& model, const AlphaWorkspaceRequest& request,
                                            const std::atomic<bool>* cancel = nullptr);

//! The design study's measure by this method (DesignStudyRequest::measure): area and boundary of one design.
DesignMeasureFn alpha_shape_measure(AlphaWorkspaceRequest request);

}  // namespace contimo
